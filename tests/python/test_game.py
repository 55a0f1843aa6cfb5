"""`nusselt game`: headless frames with a moving sun (PNG frames and the stats CSV), temporal
stability against the consistent reference (flicker), nothing relit when nothing moves, and the
game in a real window under Xvfb, whose screenshot must be lit."""
import csv
import json
import os
import subprocess

import numpy as np
import pytest
from PIL import Image

from nusselt_harness.paths import REPO_ROOT

HILLSIDE = REPO_ROOT / "tests" / "data" / "scenes" / "hillside.json"


def game(nusselt_bin, out, *args, scene=HILLSIDE, timeout=600):
    done = subprocess.run([str(nusselt_bin), "game", str(scene), "--headless", "--out", str(out), *args],
                          capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, done.stderr
    return done.stdout


def stats(out):
    with open(out / "stats.csv", newline="") as f:
        return list(csv.DictReader(f))


def image(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.float64) / 255.0


def test_headless_frames_with_a_moving_sun(nusselt_bin, tmp_path):
    out = tmp_path / "run"
    stdout = game(nusselt_bin, out, "--frames", "6", "--res", "8", "--budget", "120", "--time", "15", "--time-speed", "10",
                  "--width", "320", "--height", "180")
    assert "wrote 6 frames" in stdout
    rows = stats(out)
    assert len(rows) == 6
    assert list(rows[0]) == ("frame,game_time_s,scene_time_s,sun_elevation_deg,views,needed,waiting,overdue,visible,"
                             "visible_pending,changed,schedule_ms,kernel_ms,resolve_ms,display_ms,cpu_ms,exposure,budget,"
                             "regions_changed,display_triangles,display_cut_ms"
                             ).split(",")
    elevations = [float(r["sun_elevation_deg"]) for r in rows]
    assert all(b > a for a, b in zip(elevations, elevations[1:])), "the sun rises in the morning of this scene"
    assert 40 < elevations[0] < elevations[-1] < 70
    assert int(rows[0]["views"]) == int(rows[0]["needed"]), "the warm start lights every needed point"
    for r in rows:
        # The valley's finest opaque levels hold 300,912 triangles; within a pixel of a 320 x 180
        # frame the display's levels of detail draw far fewer (render/display_lod.h).
        assert 0 < int(r["display_triangles"]) < 300_912 // 4
    for r in rows[1:]:
        assert int(r["views"]) <= max(120, int(r["overdue"])), "the budget holds"
        assert int(r["changed"]) == 1
    for f in range(6):
        frame = image(out / f"frame_{f:04d}.png")
        assert frame.shape == (180, 320, 3)
        ground = frame[120:, :, :].mean()  # the lower third: terrain in sunlight
        assert 0.25 < ground < 0.95, f"frame {f}: the ground is lit, not black and not blown out ({ground:.3f})"


def test_bad_arguments_are_refused_with_the_reason(nusselt_bin, tmp_path):
    done = subprocess.run([str(nusselt_bin), "game", str(HILLSIDE), "--headless", "--frames", "2"],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode != 0 and "--out" in done.stdout + done.stderr
    done = subprocess.run([str(nusselt_bin), "game", str(tmp_path / "missing.json"), "--headless", "--frames", "1",
                           "--out", str(tmp_path / "o")], capture_output=True, text=True, timeout=60)
    assert done.returncode != 0 and "missing.json" in done.stdout + done.stderr
    assert not (tmp_path / "o" / "stats.csv").exists()


def test_display_error_chooses_the_cut_and_zero_draws_the_finest_levels(nusselt_bin, tmp_path):
    args = ["--frames", "2", "--no-warm-start", "--budget", "0", "--width", "96", "--height", "54"]
    game(nusselt_bin, tmp_path / "finest", *args, "--display-error", "0")
    game(nusselt_bin, tmp_path / "cut", *args, "--display-error", "4")
    finest, cut = stats(tmp_path / "finest")[-1], stats(tmp_path / "cut")[-1]
    assert int(finest["display_triangles"]) == 1504, "the hillside's finest levels, whole"
    assert float(finest["display_cut_ms"]) == 0
    assert 0 < int(cut["display_triangles"]) < 1504
    done = subprocess.run([str(nusselt_bin), "game", str(HILLSIDE), "--headless", "--frames", "1", "--display-error",
                           "-1", "--out", str(tmp_path / "bad")], capture_output=True, text=True, timeout=60)
    assert done.returncode != 0 and "--display-error" in done.stdout + done.stderr
    assert not (tmp_path / "bad" / "stats.csv").exists()


def test_without_a_display_the_window_says_to_run_headless(nusselt_bin):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    done = subprocess.run([str(nusselt_bin), "game", str(HILLSIDE), "--frames", "1"], capture_output=True, text=True,
                          timeout=60, env=env)
    assert done.returncode != 0
    assert "--headless" in done.stdout + done.stderr


def test_headless_runs_are_bit_identical(nusselt_bin, tmp_path):
    args = ["--frames", "3", "--res", "8", "--budget", "60", "--time", "15", "--width", "96", "--height", "54"]
    game(nusselt_bin, tmp_path / "a", *args)
    game(nusselt_bin, tmp_path / "b", *args)
    for f in range(3):
        assert (tmp_path / "a" / f"frame_{f:04d}.png").read_bytes() == (tmp_path / "b" / f"frame_{f:04d}.png").read_bytes()
    views = lambda out: [r["views"] for r in stats(out)]  # noqa: E731
    assert views(tmp_path / "a") == views(tmp_path / "b")


def dim_hillside(path, albedo_scale):
    """The hillside with every albedo scaled: bounces small enough that the direct light, which
    the B = 0 reference computes, is what changes between frames."""
    scene = json.loads(HILLSIDE.read_text())
    for m in scene["materials"]:
        m["albedo"] = [a * albedo_scale for a in m["albedo"]]
    path.write_text(json.dumps(scene))
    return path


def flicker(kernel, reference, weight):
    """Per-point frame-to-frame change of E beyond the change of the reference, summed over points
    and frames, relative to the summed E: sum |dE_kernel - dE_ref| / sum E_ref."""
    d_kernel = np.diff(kernel, axis=0)
    d_reference = np.diff(reference, axis=0)
    return float((np.abs(d_kernel - d_reference) * weight).sum() / (reference[1:] * weight).sum())


def run_flicker(nusselt_bin, tmp_path, scene, coverage, frames, reference_spp, *options):
    out = tmp_path / coverage
    # Every point relit every frame at its finest level, shown at once: the kernel's own stability
    # (no warm start: it would light only what the first frame shows, and the rest in the second).
    game(nusselt_bin, out, "--frames", str(frames), "--res", "16", "--coverage", coverage, "--budget", "100000",
         "--no-warm-start", "--blend", "0", "--lod-scale", "0.001", "--time", "10", "--time-speed", "4",
         "--frame-time", "0.04", "--points", "--width", "64", "--height", "36", *options, scene=scene)
    rows = stats(out)
    kernel = np.stack([np.load(out / f"points_{f:04d}.npy")[:, 7] for f in range(frames)])  # Eg
    return kernel, [float(r["scene_time_s"]) for r in rows]


def reference_frames(nusselt_bin, tmp_path, scene, times, spp):
    e, se = [], []
    for k, t in enumerate(times):
        path = tmp_path / f"ref_{k}.npy"
        done = subprocess.run([str(nusselt_bin), "reference", str(scene), "--out", str(path), "--bounces", "0",
                               "--spp", str(spp), "--time", repr(t), "--seed", "1"],
                              capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stderr
        table = np.load(path)
        e.append(table[:, 7])
        se.append(table[:, 13])
    return np.stack(e), np.stack(se)


def test_a_moving_sun_does_not_flicker(nusselt_bin, tmp_path):
    scene = dim_hillside(tmp_path / "dim.json", 0.02)
    frames = 8
    area, times = run_flicker(nusselt_bin, tmp_path, scene, "area", frames, 256)
    # The sun drawn in the point-sampled views (the way before the sun pass), for a run that does flicker.
    point, point_times = run_flicker(nusselt_bin, tmp_path, scene, "point", frames, 256, "--suns-in-views")
    assert times == point_times
    # The same seed in every frame: the reference's error is nearly the same in consecutive frames
    # (the same directions, a sun moved by 0.5 degrees), so its change is far more accurate than its
    # standard error.
    reference, _ = reference_frames(nusselt_bin, tmp_path, scene, times, 256)
    positions = np.load(tmp_path / "area" / "points_0000.npy")[:, :3]
    scene_points = (np.linalg.norm(positions, axis=1) < 500).astype(np.float64)  # not the sun's own
    area_flicker = flicker(area, reference, scene_points)
    point_flicker = flicker(point, reference, scene_points)
    print(f"flicker: area {area_flicker:.5f}, point {point_flicker:.5f}")
    # The sun pass is exact for the sun, shadow edges included (measured 0.004 here, the
    # reference's own step-to-step noise; area-weighted views drawing the sun gave the same).
    assert area_flicker < 0.01
    # The metric sees flicker where there is some: point-sampled views drawing the sun pop by a
    # whole pixel's share of it (pi L / 208 at R = 16) as it crosses pixel centres (measured 0.6).
    assert point_flicker > 20 * area_flicker


def test_nothing_is_relit_when_nothing_moves(nusselt_bin, tmp_path):
    out = tmp_path / "still"
    game(nusselt_bin, out, "--frames", "40", "--res", "8", "--budget", "100000", "--time-speed", "0", "--blend", "0.05",
         "--width", "96", "--height", "54", "--exposure", "0.02")
    rows = stats(out)
    views = [int(r["views"]) for r in rows]
    settled = next(i for i, v in enumerate(views) if v == 0)
    assert 1 < settled < 30, f"the bounces settle (views per frame: {views})"
    assert all(v == 0 for v in views[settled:]), views
    assert all(int(r["waiting"]) == 0 for r in rows[settled:])
    # And the picture holds still once the blend has settled too.
    last = (out / f"frame_{len(rows) - 1:04d}.png").read_bytes()
    assert (out / f"frame_{len(rows) - 2:04d}.png").read_bytes() == last


def test_the_game_window_under_xvfb_is_lit(nusselt_bin, tmp_path):
    # The window's frames are as long as the wall clock says, and the lighting's blend and the
    # automatic exposure's adaptation follow them: with the sun held and the lighting shown at
    # once, the picture does not depend on how fast this machine draws eight frames (a fast one
    # otherwise caught the lighting blending in faster than the exposure followed: white ground).
    shot = tmp_path / "shot.png"
    done = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x720x24", str(nusselt_bin), "game", str(HILLSIDE),
                           "--frames", "8", "--res", "8", "--time", "15", "--time-speed", "0", "--blend", "0",
                           "--width", "640", "--height", "360", "--screenshot", str(shot)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    frame = image(shot)
    assert frame.shape == (360, 640, 3)
    ground = frame[290:, 500:, :].mean()  # below and right of the overlay: sunlit terrain
    assert 0.25 < ground < 0.95, f"the window shows lit terrain ({ground:.3f})"
    assert frame[:20, 560:, :].mean() < 0.1, "the sky of this scene is black (right of the overlay)"


def window_shot(nusselt_bin, shot, screen, *flags):
    """The game window under Xvfb (a screen of `screen`, no window manager: its work area), at its
    default size, the sun held and the lighting shown at once at a fixed exposure: two runs differ
    only where the overlay is."""
    done = subprocess.run(["xvfb-run", "-a", "-s", f"-screen 0 {screen}x24", str(nusselt_bin), "game", str(HILLSIDE),
                           "--frames", "6", "--res", "8", "--time", "15", "--time-speed", "0", "--blend", "0",
                           "--exposure", "0.3", "--screenshot", str(shot), *flags],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return image(shot)


def test_the_game_window_opens_at_1280x720_and_its_overlay_stays_small(nusselt_bin, tmp_path):
    with_overlay = window_shot(nusselt_bin, tmp_path / "a.png", "1920x1080")
    without = window_shot(nusselt_bin, tmp_path / "b.png", "1920x1080", "--no-overlay")
    assert with_overlay.shape == without.shape == (720, 1280, 3)
    covered = (np.abs(with_overlay - without).sum(axis=2) > 0)
    rows, cols = np.nonzero(covered)
    assert 0 < covered.mean() < 0.08, f"the overlay covers {covered.mean():.1%} of the window"
    assert rows.max() < 360 and cols.max() < 640, "the overlay stays in the top-left corner"


def test_the_game_window_fits_a_smaller_screen(nusselt_bin, tmp_path):
    shot = window_shot(nusselt_bin, tmp_path / "s.png", "800x600", "--no-overlay")
    assert shot.shape == (450, 800, 3)  # 1280 x 720 shrunk into the screen, 16:9 kept
