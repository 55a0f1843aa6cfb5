"""`nusselt trace`, the CPU Whitted tracer: known-answer images (a mirror facing a uniform
emitter, a glass pane in front of one, a checker texture), a golden image of the Cornell box with
the actual and difference images written on failure, bit-identical renders, and the progressive
view in a real window under Xvfb, which must converge to exactly the offline image."""
import json
import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image

from nusselt_harness.paths import REPO_ROOT

GOLDEN = REPO_ROOT / "tests" / "data" / "golden"
FAILED = REPO_ROOT / "build" / "test-output"  # actual and diff images of failed golden tests


def srgb8(linear):
    c = np.clip(linear, 0.0, 1.0)
    return np.round(np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055) * 255)


def read(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.int32)


def trace(nusselt_bin, scene, out, *args):
    done = subprocess.run([str(nusselt_bin), "trace", str(scene), "--out", str(out), *args], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


def quad(name, p0, p1, p2, p3, material):
    return {"name": name, "generator": "quad", "params": {"p0": p0, "p1": p1, "p2": p2, "p3": p3, "material": material}}


def write_scene(path, materials, meshes, camera):
    path.write_text(json.dumps({"format": "nusselt-scene", "version": 1, "materials": materials, "meshes": meshes,
                                "nodes": [{"mesh": m["name"]} for m in meshes], "cameras": [camera]}))
    return path


# An emitter of radiance 0.5 facing -z at z = 5; the camera at z = -1 looks along +z.
EMITTER = quad("lamp", [-50, -50, 5], [-50, 50, 5], [50, 50, 5], [50, -50, 5], "lamp")
LAMP = {"id": "lamp", "albedo": [0, 0, 0], "emission": [0.5, 0.5, 0.5]}
LOOK = {"name": "eye", "position": [0, 0, -1], "target": [0, 0, 0], "vertical_fov_deg": 20}


def test_mirror_facing_a_uniform_emitter(nusselt_bin, tmp_path):
    """A mirror of reflectance 0.6 between camera and emitter, its back to the emitter, facing a
    second emitter behind the camera: every pixel sees 0.6 * 0.5 = 0.3."""
    behind = quad("behind", [-50, -50, -5], [50, -50, -5], [50, 50, -5], [-50, 50, -5], "lamp")
    mirror = quad("mirror", [-5, -5, 0], [-5, 5, 0], [5, 5, 0], [5, -5, 0], "mirror")  # facing -z
    scene = write_scene(tmp_path / "mirror.json",
                        [LAMP, {"id": "mirror", "albedo": [0, 0, 0], "reflectance": [0.6, 0.6, 0.6]}],
                        [EMITTER, behind, mirror], {**LOOK, "position": [0, 0, -1]})
    trace(nusselt_bin, scene, tmp_path / "m.ppm", "--width", "32", "--height", "32", "--exposure", "1", "--spp", "1")
    image = read(tmp_path / "m.ppm")
    assert (image == srgb8(0.3)).all(), np.unique(image)


def test_a_camera_whose_up_is_its_view_direction_still_renders(nusselt_bin, tmp_path):
    """The scene reader takes a camera whose `up` is along its view (the game ignores `up`); the
    tracer then takes the world axis least along the view as up, instead of aborting in Embree on
    rays of NaN directions: the uniform emitter fills every pixel."""
    scene = write_scene(tmp_path / "up.json", [LAMP], [EMITTER], {**LOOK, "up": [0, 0, 1]})
    trace(nusselt_bin, scene, tmp_path / "up.ppm", "--width", "16", "--height", "16", "--exposure", "1", "--spp", "1")
    assert (read(tmp_path / "up.ppm") == srgb8(0.5)).all()


def test_automatic_exposure_leaves_out_what_sees_no_light(nusselt_bin, tmp_path):
    """The mirror again, with the emitter behind the camera over x < 0 only: half the pixels see
    0.3, half see nothing. The automatic exposure (engine/render/exposure.h) maps the lit pixels'
    geometric mean to 18 % grey, 0.18 / 0.3 = 0.6, and the black half does not pull it up."""
    half = quad("behind", [-50, -50, -5], [0, -50, -5], [0, 50, -5], [-50, 50, -5], "lamp")
    mirror = quad("mirror", [-5, -5, 0], [-5, 5, 0], [5, 5, 0], [5, -5, 0], "mirror")
    scene = write_scene(tmp_path / "half.json",
                        [LAMP, {"id": "mirror", "albedo": [0, 0, 0], "reflectance": [0.6, 0.6, 0.6]}],
                        [EMITTER, half, mirror], LOOK)
    out = trace(nusselt_bin, scene, tmp_path / "h.ppm", "--width", "32", "--height", "32", "--spp", "1")
    assert "exposure 0.6\n" in out, out
    image = read(tmp_path / "h.ppm")
    lit = image == srgb8(0.18)
    assert lit.all(axis=2).sum() == 32 * 16 and (image[~lit.all(axis=2)] == 0).all(), np.unique(image)


def test_glass_pane_in_front_of_an_emitter(nusselt_bin, tmp_path):
    """A clear pane (opacity 0, ior 1.5) seen head-on transmits (1 - F)^2 of the emitter plus the
    inter-reflections, F = 0.04 at normal incidence: 0.5 * 0.9216 / (1 - F^2) = 0.4612 at the centre."""
    pane = quad("pane", [-5, -5, 0], [5, -5, 0], [5, 5, 0], [-5, 5, 0], "glass")
    back = quad("pane_back", [-5, -5, 0.01], [-5, 5, 0.01], [5, 5, 0.01], [5, -5, 0.01], "glass")
    scene = write_scene(tmp_path / "glass.json",
                        [LAMP, {"id": "glass", "kind": "transparent", "albedo": [0, 0, 0], "opacity": 0, "ior": 1.5}],
                        [EMITTER, pane, back], LOOK)
    trace(nusselt_bin, scene, tmp_path / "g.ppm", "--width", "9", "--height", "9", "--exposure", "1", "--spp", "1",
          "--depth", "16")
    centre = read(tmp_path / "g.ppm")[4, 4]
    f = 0.04
    assert np.abs(centre - srgb8(0.5 * (1 - f) ** 2 / (1 - f * f))).max() <= 1, centre


def test_checker_texture_and_lighting(nusselt_bin, tmp_path):
    """A floor lit by a small emitter straight above, with a checker of white and black cells:
    black cells are black, white cells are brighter in the middle than at the edges."""
    floor = quad("floor", [-2, 0, -2], [-2, 0, 2], [2, 0, 2], [2, 0, -2], "floor")
    lamp = quad("lamp", [-0.1, 3, -0.1], [0.1, 3, -0.1], [0.1, 3, 0.1], [-0.1, 3, 0.1], "lamp")
    checker = {"type": "checker", "size": 1, "even": {"type": "constant", "colour": [1, 1, 1]},
               "odd": {"type": "constant", "colour": [0, 0, 0]}}
    scene = write_scene(tmp_path / "floor.json",
                        [{"id": "lamp", "albedo": [0, 0, 0], "emission": [100, 100, 100]},
                         {"id": "floor", "albedo": [0.8, 0.8, 0.8], "texture": checker}],
                        [floor, lamp], {"name": "top", "position": [0, 6, 0], "target": [0, 0, 0], "up": [0, 0, -1], "vertical_fov_deg": 40})
    trace(nusselt_bin, scene, tmp_path / "f.png", "--width", "64", "--height", "64", "--exposure", "2")
    image = read(tmp_path / "f.png").sum(axis=2)
    # Cell (0.5, 0.5) is even (white), (-0.5, 0.5) odd (black): look at pixels inside each cell.
    def at(x, z):  # world (x, 0, z) -> pixel: looking down, +x to the right, -z up in the image
        scale = 32 / (6 * np.tan(np.radians(20)))
        return image[int(32 + z * scale), int(32 + x * scale)]
    assert at(0.5, 0.5) > 100 and at(-0.5, 0.5) == 0 and at(0.5, -0.5) == 0 and at(-0.5, -0.5) > 100
    assert at(0.5, 0.5) > at(1.5, 1.5) > 0


def test_cornell_matches_the_golden_image(nusselt_bin, tmp_path):
    args = ["--width", "96", "--height", "96", "--spp", "4", "--light-samples", "16", "--exposure", "30"]
    trace(nusselt_bin, "cornell", tmp_path / "cornell.png", *args)
    actual, golden_path = read(tmp_path / "cornell.png"), GOLDEN / "cornell_96.png"
    golden = read(golden_path)
    diff = np.abs(actual - golden)
    # Rounding in Embree's or libm's code paths may move a few pixels by a level or two.
    ok = actual.shape == golden.shape and diff.mean() < 0.25 and (diff > 2).mean() < 0.002
    if not ok:
        FAILED.mkdir(parents=True, exist_ok=True)
        shutil.copy(tmp_path / "cornell.png", FAILED / "cornell_96.actual.png")
        Image.fromarray(np.clip(diff * 16, 0, 255).astype(np.uint8)).save(FAILED / "cornell_96.diff.png")
    assert ok, f"mean difference {diff.mean():.3f}, {(diff > 2).mean():.2%} pixels off by more than 2; see {FAILED}"


def test_renders_are_bit_identical(nusselt_bin, tmp_path):
    for name in ("a", "b"):
        trace(nusselt_bin, "cornell", tmp_path / f"{name}.ppm", "--width", "48", "--height", "48", "--exposure", "30")
    assert (tmp_path / "a.ppm").read_bytes() == (tmp_path / "b.ppm").read_bytes()


def test_progressive_view_under_xvfb_converges_to_the_offline_image(nusselt_bin, tmp_path):
    args = ["--width", "64", "--height", "48", "--spp", "4", "--exposure", "30"]
    trace(nusselt_bin, "cornell", tmp_path / "offline.png", *args)
    done = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x720x24", str(nusselt_bin), "trace", "cornell",
                           "--out", str(tmp_path / "window.png"), "--interactive", "--frames", "2000", *args],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "converged" in done.stdout and "closed before" not in done.stdout
    assert (read(tmp_path / "window.png") == read(tmp_path / "offline.png")).all()


def test_without_a_display_the_view_falls_back_to_the_file(nusselt_bin, tmp_path):
    env = {k: v for k, v in __import__("os").environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    done = subprocess.run([str(nusselt_bin), "trace", "cornell", "--out", str(tmp_path / "x.png"), "--interactive",
                           "--width", "16", "--height", "16"], capture_output=True, text=True, timeout=120, env=env)
    assert done.returncode == 0, done.stderr
    assert "rendering to the file instead" in done.stderr + done.stdout
    assert read(tmp_path / "x.png").shape == (16, 16, 3)


def test_bad_arguments_fail_cleanly(nusselt_bin, tmp_path):
    for args, message in [(["cornell", "--out", str(tmp_path / "x.jpg")], "must end in .png or .ppm"),
                          (["cornell", "--out", str(tmp_path / "x.png"), "--camera", "nobody"], "no camera 'nobody'"),
                          (["cornell", "--out", str(tmp_path / "x.png"), "--exposure", "-2"], "exposure")]:
        done = subprocess.run([str(nusselt_bin), "trace", *args], capture_output=True, text=True, timeout=60)
        assert done.returncode != 0 and message in done.stderr + done.stdout, (args, done.stderr)
    assert not list(tmp_path.iterdir())
