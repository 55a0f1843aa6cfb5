"""`nusselt irradiance` on every kind of SCENE (built-in name, scene JSON, binary mesh set, mesh
file), read back with numpy: the table's shape and columns, the closed forms it must reproduce,
and the C++ path agreeing with the harness running the same kernel."""
import json
import re
import subprocess

import numpy as np
import pytest

from nusselt_harness import HemisphereKernel, Scene
from nusselt_harness import scene as sc

COLUMNS = "x y z nx ny nz Er Eg Eb Lr Lg Lb"


def centre_row(table):
    """The receiver's centre point (origin, normal +y)."""
    hits = np.nonzero((np.abs(table[:, :3]).sum(axis=1) < 1e-6) & (table[:, 4] > 0.999))[0]
    assert len(hits) == 1
    return table[hits[0]]


def test_builtin_scene_to_npy(run_nusselt, tmp_path):
    out = tmp_path / "disk.npy"
    printed = run_nusselt("irradiance", "coaxial_disk", "--res", "32", "--out", str(out)).decode()
    table = np.load(out)
    assert table.dtype == np.float32 and table.shape[1] == 12
    assert "| pass | relative change | GPU ms |" in printed and COLUMNS in printed
    # Unit disk of radiance 1 at height 1: pi/2 for a disk, 0.9996 of it for the 128-gon.
    assert centre_row(table)[6] == pytest.approx(np.pi / 2 * 0.9996, rel=2e-4)


def test_csv_and_float64_and_bounces(run_nusselt, tmp_path):
    csv, npy = tmp_path / "f.csv", tmp_path / "f.npy"
    run_nusselt("irradiance", "furnace", "--bounces", "3", "--out", str(csv))
    run_nusselt("irradiance", "furnace", "--bounces", "3", "--float64", "--out", str(npy))
    assert csv.read_text().splitlines()[0] == COLUMNS
    from_csv, from_npy = np.loadtxt(csv, skiprows=1), np.load(npy)
    assert from_npy.dtype == np.float64
    # The CSV holds the shortest decimals of the same float32 values.
    np.testing.assert_array_equal(from_csv.astype(np.float32), from_npy.astype(np.float32))
    expected = np.pi * (1 + 0.5 + 0.25 + 0.125)
    np.testing.assert_allclose(from_npy[:, 6:9], expected, rtol=1e-5)
    np.testing.assert_allclose(from_npy[:, 9:12], 1 + 0.5 * expected / np.pi, rtol=1e-5)  # L = Le + rho E / pi


def test_scene_file_mesh_set_and_mesh_file(run_nusselt, tmp_path):
    run_nusselt("scene", "export", "coaxial_disk", str(tmp_path / "disk.json"), "--mesh-sets")
    run_nusselt("irradiance", str(tmp_path / "disk.json"), "--out", str(tmp_path / "a.npy"))
    reference = np.load(tmp_path / "a.npy")
    assert centre_row(reference)[6] == pytest.approx(np.pi / 2 * 0.9996, rel=2e-4)
    # A mesh set alone is one instance at the origin: the receiver by itself sees nothing.
    run_nusselt("irradiance", str(tmp_path / "disk_meshes" / "receiver.numeta"), "--out", str(tmp_path / "r.npy"))
    assert (np.load(tmp_path / "r.npy")[:, 6:] == 0).all()
    # An OBJ file: an emitting quad needs a material, so use a plain one and check the geometry.
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    run_nusselt("irradiance", str(tmp_path / "tri.obj"), "--out", str(tmp_path / "t.csv"))
    tri = np.loadtxt(tmp_path / "t.csv", skiprows=1)
    assert tri.shape == (3, 12)
    np.testing.assert_allclose(tri[:, 3:6], [[0, 0, 1]] * 3)


def test_agrees_with_the_harness(run_nusselt, tmp_path, gl_session):
    """The C++ path and the harness run the same kernel on the same geometry: the receiver's
    centre gets the same irradiance from the scene the engine built and from its own copy."""
    run_nusselt("irradiance", "coaxial_disk", "--res", "16", "--coverage", "point", "--out", str(tmp_path / "d.npy"))
    engine = centre_row(np.load(tmp_path / "d.npy"))[6]
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), np.array([0, 1.0, 0]), 2.0, 8), s.material(albedo=0.0))
    s.add_mesh(*sc.disk((0, 1, 0), np.array([0, -1.0, 0]), 1.0, 128), s.material(emission=1.0))
    kernel = HemisphereKernel(gl_session, 16, "point")
    centre = int(np.argmin(np.linalg.norm(s.point_positions, axis=1)))
    harness = kernel.run(s, s.emission(), views=[centre]).irradiance[centre, 0]
    kernel.release()
    assert engine == pytest.approx(harness, abs=2 * np.pi / 208)  # a tie pixel or two (disk orientations differ)


def test_bad_arguments_fail_cleanly(nusselt_bin, tmp_path):
    for args, message in [(["irradiance", "nowhere.json", "--out", str(tmp_path / "x.npy")], "cannot open"),
                          (["irradiance", "furnace", "--out", str(tmp_path / "x.txt")], "must end in .npy or .csv"),
                          (["irradiance", "furnace", "--res", "24", "--out", str(tmp_path / "x.npy")], "24")]:
        done = subprocess.run([str(nusselt_bin), *args], capture_output=True, text=True, timeout=60)
        assert done.returncode != 0 and message in done.stderr + done.stdout, (args, done.stderr)
        assert not (tmp_path / "x.npy").exists() and not (tmp_path / "x.txt").exists()


SEE_THROUGH = (''', {"id": "haze", "kind": "cloud", "extinction": 0.2, "albedo": [0.8, 0.8, 0.8]},
                  {"id": "glass", "kind": "transparent", "opacity": 0.4, "albedo": [0.2, 0.3, 0.4]}''',
               ''', {"name": "haze", "generator": "sphere", "params": {"centre": [3, 5, 0], "radius": 2, "segments": 12,
                   "rings": 6, "material": "haze"}},
                 {"name": "glass", "generator": "quad", "params": {"p0": [-6, 4, -3], "p1": [0, 4, -3], "p2": [0, 4, 3],
                   "p3": [-6, 4, 3], "material": "glass"}}''',
               ''', {"mesh": "haze"}, {"mesh": "glass"}''')


# A low sun over the hills (the sun pass, sun_light.comp, and the kernel leaving the sun out of its views).
LOW_SUN = ', "suns": [{"name": "sun", "direction": [0.3, 0.2, -0.93], "axis": [0, 1, 0], "period_s": 0, ' \
          '"angular_diameter_deg": 1.0, "distance": 500, "radiance": [2e6, 2e6, 2e6]}]'


@pytest.mark.parametrize("see_through,sun", [(False, False), (True, False), (False, True), (True, True)])
def test_engine_and_harness_are_bit_identical(run_nusselt, nusselt_bin, tmp_path, gl_session, see_through, sun):
    """The harness runs the very same kernel on the tables the engine flattened: the C++ path
    (`nusselt irradiance`) and the Python path (`HemisphereKernel.run_flat`) agree bit for bit,
    on a scene with LOD levels, view-origin nudges and several instances; with `see_through`,
    also a cloud and a glass pane (both pick the NU_TRANSMITTANCE variant); with `sun`, a low sun
    whose light the sun pass gives both (the harness's sun_light.py)."""
    from nusselt_harness.flat_scene import flatten_with_engine
    materials, meshes, nodes = SEE_THROUGH if see_through else ("", "", "")
    suns = LOW_SUN if sun else ""
    scene = tmp_path / "hills.json"
    scene.write_text(f'''{{"format": "nusselt-scene", "version": 1,
      "materials": [{{"id": "ground", "albedo": [0.3, 0.3, 0.3]}},
                    {{"id": "lamp", "emission": [5, 4, 3], "albedo": [0, 0, 0]}}{materials}],
      "meshes": [{{"name": "terrain", "generator": "heightfield", "params": {{"size": 40, "amplitude": 3, "valley_depth": 2,
                   "feature_size": 10, "base_cells": 3, "levels": 3, "material": "ground"}}}},
                 {{"name": "lamp", "generator": "box", "params": {{"min": [-2, 8, -2], "max": [2, 9, 2], "material": "lamp"}}}}{meshes}],
      "nodes": [{{"mesh": "terrain"}}, {{"mesh": "lamp"}}{nodes}]{suns}}}''')
    run_nusselt("irradiance", str(scene), "--res", "16", "--bounces", "1", "--out", str(tmp_path / "e.npy"))
    engine = np.load(tmp_path / "e.npy")
    flat = flatten_with_engine(nusselt_bin, str(scene), tmp_path / "flat")
    kernel = HemisphereKernel(gl_session, 16, "area")
    first = kernel.run_flat(flat, flat.emission())
    harness = kernel.run_flat(flat, first.radiance)  # one bounce, as the engine's Jacobi pass 1
    kernel.release()
    assert len(flat.levels) == (6 if see_through else 4) + sun  # three terrain levels, one per other mesh
    if sun:  # the sun lights most of the terrain, and hides behind its hills from some of it
        terrain = next(i for i in flat.instances if i["name"] == "terrain")
        lit = harness.irradiance[terrain["first_point"]:terrain["first_point"] + terrain["point_count"], 1] > 20
        assert 0.5 < lit.mean() < 1.0, lit.mean()
    np.testing.assert_array_equal(engine[:, 6:9], harness.irradiance)
    np.testing.assert_array_equal(engine[:, 9:12], harness.radiance)


def test_flat_patches_refine_by_radiance_in_engine_and_harness(run_nusselt, nusselt_bin, tmp_path, gl_session):
    """The Cornell box's walls refine by the radiance each pass reads (gi/radiance_refinement.h),
    mirrored by the harness (nusselt_harness/radiance_refinement.py): with and without it
    (`--static-patches`) the two paths agree bit for bit, and the rule changes what the views see."""
    from nusselt_harness.flat_scene import flatten_with_engine
    flat = flatten_with_engine(nusselt_bin, "cornell", tmp_path / "flat")
    assert len(flat.shaded) > 900 and flat.radiance_tolerance > 0
    kernel = HemisphereKernel(gl_session, 16, "area")
    results = []
    for static in (False, True):
        out = tmp_path / f"e{static}.npy"
        run_nusselt("irradiance", "cornell", "--res", "16", "--bounces", "1", "--out", str(out),
                    *(["--static-patches"] if static else []))
        engine = np.load(out)
        first = kernel.run_flat(flat, flat.emission(), radiance_refinement=not static)
        harness = kernel.run_flat(flat, first.radiance, radiance_refinement=not static)
        np.testing.assert_array_equal(engine[:, 6:9], harness.irradiance)
        results.append((engine, first.stats["triangles_rasterized"].mean()))
    kernel.release()
    (by_radiance, drawn), (static, drawn_static) = results
    assert not np.array_equal(by_radiance[:, 6:9], static[:, 6:9])
    # Pass 0 reads the emission only: the walls are black, drawn at their coarsest level.
    assert drawn < 0.1 * drawn_static


def test_scene_benchmark_runs(nusselt_bin, tmp_path):
    """The benchmark BENCHMARKS.md records on the engine's scenes keeps working (numbers not
    asserted), and its saved measurement reports again to the same text without measuring."""
    import sys
    from nusselt_harness.paths import REPO_ROOT

    def bench(*args):
        done = subprocess.run([sys.executable, "-m", "nusselt_harness.bench_scenes", *args], capture_output=True,
                              text=True, timeout=300, cwd=REPO_ROOT / "harness")
        assert done.returncode == 0, done.stderr
        return done.stdout

    measured = bench("--scenes", "cornell", "--views", "8", "--repeats", "1", "--bin", str(nusselt_bin),
                     "--save", str(tmp_path / "scenes.json"))
    for res in (8, 16, 32, 64):
        assert f"\n| {res} | " in measured
    assert "nan" not in measured.lower()
    assert bench("--report", str(tmp_path / "scenes.json"), "--bin", str(tmp_path / "no-such-binary")) == measured


def test_lod_on_against_lod_off_in_the_harness(nusselt_bin, tmp_path, gl_session):
    """The kernel's LOD walk on the engine's terrain, run from the harness: the cut visits far
    fewer triangles than the finest levels hold, never overflows here, and the irradiance stays
    within the levels' geometric error of LOD off (see tests/cpp/gi/lod_selection_test.cpp)."""
    from nusselt_harness.flat_scene import flatten_with_engine
    scene = tmp_path / "hills.json"
    scene.write_text('''{"format": "nusselt-scene", "version": 1,
      "materials": [{"id": "ground", "albedo": [0.3, 0.3, 0.3]}, {"id": "sky", "emission": [1, 1, 1], "albedo": [0, 0, 0]}],
      "meshes": [{"name": "terrain", "generator": "heightfield", "params": {"size": 400, "amplitude": 30, "valley_depth": 20,
                   "feature_size": 100, "base_cells": 8, "levels": 4, "material": "ground"}},
                 {"name": "dome", "generator": "sphere", "params": {"radius": 1000, "segments": 32, "rings": 16,
                   "inward": true, "material": "sky"}}],
      "nodes": [{"mesh": "terrain"}, {"mesh": "dome"}]}''')
    flat = flatten_with_engine(nusselt_bin, str(scene), tmp_path / "flat")
    views = np.arange(0, flat.instances[0]["point_count"], 9)
    kernel = HemisphereKernel(gl_session, 16, "area")
    on = kernel.run_flat(flat, flat.emission(), views=views, lod=True)
    off = kernel.run_flat(flat, flat.emission(), views=views, lod=False)
    kernel.release()
    assert on.stats["triangles_visited"].mean() < 0.5 * off.stats["triangles_visited"].mean()
    assert (on.stats["queue_overflows"] == 0).all()
    rel = np.abs(on.irradiance[views, 0] - off.irradiance[views, 0]) / off.irradiance[views, 0]
    assert rel.mean() < 0.01 and np.percentile(rel, 99) < 0.03


def test_stride_renders_every_kth_point_only(run_nusselt, tmp_path):
    printed = run_nusselt("irradiance", "furnace", "--stride", "7", "--out", str(tmp_path / "s.npy")).decode()
    table = np.load(tmp_path / "s.npy")
    rendered = np.arange(len(table)) % 7 == 0
    assert f"({rendered.sum()} rendered)" in printed
    np.testing.assert_allclose(table[rendered, 6], np.pi, rtol=1e-5)
    assert (table[~rendered, 6:9] == 0).all()
    np.testing.assert_allclose(table[~rendered, 9], 1.0)  # not rendered: they keep sending out their emission


def test_stride_with_bounces_gives_the_probes_what_the_full_run_gives(run_nusselt, tmp_path):
    """A probe's bounce light comes from every point: the bounce passes render them all and only the
    last pass the probes, so the probes' irradiance is bit for bit that of the full run (Jacobi)
    where it used to miss the light of every point not probed (up to 9x too dark)."""
    run_nusselt("irradiance", "cornell", "--res", "8", "--bounces", "2", "--out", str(tmp_path / "full.npy"))
    printed = run_nusselt("irradiance", "cornell", "--res", "8", "--bounces", "2", "--stride", "50",
                          "--out", str(tmp_path / "probe.npy")).decode()
    full, probe = np.load(tmp_path / "full.npy"), np.load(tmp_path / "probe.npy")
    probed = np.arange(len(full)) % 50 == 0
    np.testing.assert_array_equal(probe[probed, 6:12], full[probed, 6:12])
    assert (probe[probed, 7] > 0).any()
    assert (probe[~probed, 6:9] == 0).all()
    rows = [line for line in printed.splitlines() if line.startswith("| ") and line.split("|")[1].strip() in "012"]
    assert [int(r.split("|")[1]) for r in rows] == [0, 1, 2], printed


def test_the_largest_emission_accepted_stays_finite_and_a_larger_one_is_refused(run_nusselt, nusselt_bin, tmp_path):
    """Emission is bounded where no sum of the kernel can overflow (kMaxEmission, 1e20): the furnace
    at that emission and an albedo just below 1 gives finite E = pi L through its bounces; 1e21 is
    refused by name before any work (1e36 used to overflow into inf after the whole computation)."""
    run_nusselt("scene", "export", "furnace", str(tmp_path / "f.json"))
    scene = json.loads((tmp_path / "f.json").read_text())
    scene["materials"][0]["emission"] = [1e20, 1e20, 1e20]
    scene["materials"][0]["albedo"] = [0.999, 0.999, 0.999]
    (tmp_path / "hot.json").write_text(json.dumps(scene))
    run_nusselt("irradiance", str(tmp_path / "hot.json"), "--res", "8", "--bounces", "30", "--out", str(tmp_path / "e.npy"))
    table = np.load(tmp_path / "e.npy")
    assert np.isfinite(table).all()
    # pass k sees L_k = Le (1 + a + ... + a^k): E = pi L after 30 bounces, to the furnace's rounding
    expected = np.pi * 1e20 * sum(0.999 ** k for k in range(31))
    np.testing.assert_allclose(table[:, 6:9], expected, rtol=1e-4)

    def refused(content, message):
        (tmp_path / "bad.json").write_text(json.dumps(content))
        done = subprocess.run([str(nusselt_bin), "irradiance", str(tmp_path / "bad.json"), "--out", str(tmp_path / "x.npy")],
                              capture_output=True, text=True, timeout=60)
        said = done.stderr + done.stdout
        assert done.returncode != 0 and message in said, said
        assert not (tmp_path / "x.npy").exists()
    scene["materials"][0]["emission"] = [1e21, 0, 0]
    refused(scene, "/materials/0: emission must lie in [0, 1e+20] per channel")
    from nusselt_harness.paths import REPO_ROOT  # a sun's radiance has the same bound
    hillside = json.loads((REPO_ROOT / "tests" / "data" / "scenes" / "hillside.json").read_text())
    hillside["suns"][0]["radiance"] = [1e21, 1, 1]
    refused(hillside, "radiance must lie in [0, 1e+20] per channel")


def test_scene_list_and_info(run_nusselt):
    listed = run_nusselt("scene", "list").decode()
    for name in ("cornell", "coaxial_disk", "half_occluded_disk", "furnace", "valley", "valley_two_suns", "heightfield", "foliage"):
        assert name in listed
    info = run_nusselt("scene", "info", "valley").decode()
    assert "triangles per level 72 / 288 / 1152 / 4608 / 18432 / 73728 / 294912" in info
    assert "scene 'valley': 5 materials" in info


def test_profile_times_each_pass_and_keeps_the_output(run_nusselt, tmp_path):
    """--profile adds a table of the kernel's stages (their times add up to the whole kernel's) and
    leaves the written irradiance that of the whole kernel."""
    out = tmp_path / "disk.npy"
    printed = run_nusselt("irradiance", "coaxial_disk", "--res", "16", "--profile", "--out", str(out)).decode()
    rows = [line.split("|") for line in printed.splitlines() if line.startswith("| ") and "walk" in printed
            and line.split("|")[1].strip() in "01234" and len(line.split("|")) == 7]
    assert [int(r[1]) for r in rows] == [0, 1, 2, 3, 4], printed
    assert sum(float(r[5].strip().rstrip("%")) for r in rows) == pytest.approx(100, abs=3)
    assert centre_row(np.load(out))[6] == pytest.approx(np.pi / 2 * 0.9996, rel=2e-4)


def test_lod_pixels_sets_how_coarse_the_cut_is(run_nusselt, nusselt_bin, tmp_path):
    """A larger refinement tolerance (in view pixels) takes a coarser cut: fewer triangles per view;
    a tolerance that is not positive is refused with the option's name."""
    from nusselt_harness.paths import REPO_ROOT
    hillside = str(REPO_ROOT / "tests" / "data" / "scenes" / "hillside.json")

    def visited(pixels):
        printed = run_nusselt("irradiance", hillside, "--res", "16", "--stride", "97", "--lod-pixels", str(pixels),
                              "--out", str(tmp_path / "e.npy")).decode()
        row = next(line for line in printed.splitlines() if line.startswith("| 0 |"))
        return float(row.split("|")[5])
    fine, default, coarse = visited(0.25), visited(1), visited(4)
    assert fine > default > coarse, (fine, default, coarse)
    done = subprocess.run([str(nusselt_bin), "irradiance", hillside, "--lod-pixels", "0", "--out", str(tmp_path / "x.npy")],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode != 0 and "--lod-pixels" in done.stderr + done.stdout
    assert not (tmp_path / "x.npy").exists()


def test_the_pass_table_counts_recorded_cuts_and_views_that_walked_again(run_nusselt, tmp_path):
    """Per pass: triangles of the recorded cut per view, and the views whose cut was too large to
    record (they walk again in every pass): none on the Cornell box, some on the valley without
    LOD (300,000 triangles a view)."""
    def row(*args):
        printed = run_nusselt("irradiance", *args, "--res", "8", "--out", str(tmp_path / "e.npy")).decode()
        header = next(line for line in printed.splitlines() if line.startswith("| pass |"))
        names = [c.strip() for c in header.split("|")[1:-1]]
        values = next(line for line in printed.splitlines() if line.startswith("| 0 |")).split("|")[1:-1]
        return dict(zip(names, (float(v) for v in values)))
    cornell = row("cornell", "--stride", "200")
    assert cornell["recorded per view"] >= cornell["rasterized per view"] > 0
    assert cornell["walked again"] == 0
    # A cut at a tenth of a pixel of error outgrows the record in most views, and stays inside the
    # driver's loop limit (test_views_past_the_drivers_loop_limit_are_refused).
    valley = row("valley", "--lod-pixels", "0.1", "--stride", "20000")
    assert valley["walked again"] >= 1
    assert valley["recorded per view"] < valley["rasterized per view"]


def test_views_past_the_drivers_loop_limit_are_refused(nusselt_bin, gl_session, tmp_path):
    """llvmpipe ends a shader's loops once they have run 65,535 iterations in all (NU_LOOP_PROBE_TRIPS
    in gpu_layout.h): the valley with LOD off draws about 300,000 triangles a view, past it, and
    such views came out short without a word (15 of 54 at --stride 4000, one of them NaN). The
    pass is refused with the reason and no table is written; a driver without the limit renders
    them whole."""
    out = tmp_path / "e.npy"
    done = subprocess.run([str(nusselt_bin), "irradiance", "valley", "--no-lod", "--stride", "40000", "--res", "8",
                           "--out", str(out)], capture_output=True, text=True, timeout=300)
    said = done.stdout + done.stderr
    if "llvmpipe" in gl_session.info["GL_RENDERER"]:
        assert done.returncode != 0
        assert re.search(r"pass 0: the GL driver ended the loops of [1-6] of 6 views early", said), said
        assert "render them with LOD on" in said
        assert not out.exists()
    else:
        assert done.returncode == 0, done.stderr
        assert np.isfinite(np.load(out)).all()


CARD_OVER_LAMP = {
    "format": "nusselt-scene", "version": 1, "name": "card_over_lamp",
    "materials": [{"id": "leaf", "kind": "card", "albedo": [0.6, 0.6, 0.6], "transmission": 0.5},
                  {"id": "lamp", "emission": [2, 2, 2], "albedo": [0, 0, 0]}],
    "meshes": [{"name": "card", "generator": "quad", "params": {"subdivisions": 2, "material": "leaf"}},
               {"name": "lamp", "generator": "quad", "params": {"subdivisions": 1, "material": "lamp"}}],
    "nodes": [{"name": "card", "mesh": "card", "scale": [0.2, 1, 0.2]},
              {"name": "lamp", "mesh": "lamp", "translation": [0, -0.5, 0]}],
}


def test_a_card_writes_a_row_per_side(run_nusselt, tmp_path):
    """A card vertex is two rows, its front and right after it its back (the same position, the
    opposite normal), each with its own E and L = Le + albedo / pi * (E_this + transmission *
    E_other): lit from below only, the fronts see nothing and glow with the light let through."""
    (tmp_path / "card.json").write_text(json.dumps(CARD_OVER_LAMP))
    run_nusselt("irradiance", str(tmp_path / "card.json"), "--out", str(tmp_path / "card.npy"))
    table = np.load(tmp_path / "card.npy")
    assert table.shape == (2 * 9 + 4, 12)  # the card's 9 vertices twice, the lamp's 4 once
    front, back = table[0:18:2], table[1:18:2]
    np.testing.assert_array_equal(back[:, :3], front[:, :3])
    np.testing.assert_array_equal(back[:, 3:6], -front[:, 3:6])
    np.testing.assert_allclose(front[:, 4], 1.0)
    assert (front[:, 6:9] == 0).all() and (back[:, 6:9] > 0).all()
    np.testing.assert_allclose(front[:, 9:12], 0.6 / np.pi * 0.5 * back[:, 6:9], rtol=1e-6)
    np.testing.assert_allclose(back[:, 9:12], 0.6 / np.pi * back[:, 6:9], rtol=1e-6)
