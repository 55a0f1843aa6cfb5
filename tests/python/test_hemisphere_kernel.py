"""shaders/gi/hemisphere_view.comp against closed forms (docs/reference.md), float64
numpy emulations of the same views, and the invariants the kernel promises: watertight exact
coverage, bit-identical determinism, no NaN or Inf from degenerate input, a small sun that moves
smoothly. Both coverage modes are tested (NU_COVERAGE in shaders/gpu_layout.h).

Tolerances, point-sampled. The kernel samples the cosine-weighted hemisphere at the N_disk
pixel centres inside the unit disk, each of weight pi/N_disk. A uniform environment is exact,
and so is a furnace (every pixel sees the same radiance). Against a closed form with a sharp
emitter silhouette the only error is which pixel centres fall inside the silhouette: every wrong
pixel is one whose cell the silhouette's boundary crosses, so |E - E_exact| <= pi L * crossed /
N_disk is a rigorous bound (`silhouette_bound`). The emulation casts the same rays in float64
and must agree to within a pixel's weight, the width of a rounding tie.

Tolerances, area-weighted (the default). A triangle that nothing hides weighs its exact
projected solid angle, so an unoccluded emitter is exact at every resolution up to float32
rounding: the areas of ~1000 triangles, each good to a few ulps (and to span^2 < 4e-4 relative
for the sub-pixel ones, whose cosine is taken at the centroid), sum to within AREA_RTOL. The
emulation computes the same weights in float64; a rounding tie there moves one pixel between
two triangles, shifting each one's visible share by at most one pixel's weight.
"""
import numpy as np
import pytest

from nusselt_harness import HemisphereKernel, Scene
from nusselt_harness import scene as sc
from nusselt_harness.hemisphere import DEFAULT_ORIGIN_OFFSET
from nusselt_harness.layout import VIEW_RESOLUTIONS, disk_pixel_count
from nusselt_harness.reference import emulate_view, emulate_view_area, polygon_irradiance, projected_solid_angle, view_basis

UP = np.array([0.0, 1.0, 0.0])
AREA_RTOL = 1e-4  # float32 sums of exact triangle areas (see the module docstring)


@pytest.fixture(scope="module")
def all_kernels(gl_session):
    made = {(res, mode): HemisphereKernel(gl_session, res, mode) for res in VIEW_RESOLUTIONS for mode in ("area", "point")}
    yield made
    for k in made.values():
        k.release()


@pytest.fixture(scope="module")
def kernels(all_kernels):
    """The default, area-weighted kernels by resolution."""
    return {res: all_kernels[res, "area"] for res in VIEW_RESOLUTIONS}


@pytest.fixture(scope="module")
def point_kernels(all_kernels):
    return {res: all_kernels[res, "point"] for res in VIEW_RESOLUTIONS}


def disk_scene(radius, height, segments=128, transform=None):
    """Receiver grid at the origin facing +Y under a coaxial emitting disk facing down."""
    s = Scene()
    receiver = s.material(albedo=0.5)
    emitter = s.material(emission=1.0)
    parts = [(sc.grid((0, 0, 0), UP, 0.5, 2), receiver), (sc.disk((0, height, 0), -UP, radius, segments), emitter)]
    for (p, n, t), m in parts:
        if transform is not None:
            p, n = transform(p, n)
        s.add_mesh(p, n, t, m)
    return s, 4  # the grid's centre point


def silhouette_bound(res, sin_theta):
    """pi/N_disk times the number of pixel cells a circle of radius sin_theta (in disk units)
    crosses: at most its perimeter over the cell size, times sqrt(2), plus 4 (rigorous)."""
    cell = 2.0 / res
    crossed = np.sqrt(2.0) * 2 * np.pi * sin_theta / cell + 4
    return np.pi * crossed / disk_pixel_count(res)


# ---- exact cases ------------------------------------------------------------------------------
@pytest.mark.parametrize("mode", ["area", "point"])
@pytest.mark.parametrize("res", VIEW_RESOLUTIONS)
def test_uniform_environment_gives_exactly_pi_l(all_kernels, res, mode):
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), UP, 1.0, 3), s.material(albedo=0.3))
    result = all_kernels[res, mode].run(s, s.emission(), background=(1.0, 2.0, 0.25))
    expected = np.float32(np.pi) * np.array([1.0, 2.0, 0.25], dtype=np.float32)
    np.testing.assert_array_equal(result.irradiance, np.tile(expected, (len(result.irradiance), 1)))


@pytest.mark.parametrize("mode", ["area", "point"])
@pytest.mark.parametrize("res", VIEW_RESOLUTIONS)
@pytest.mark.parametrize("shape", ["box", "sphere"])
def test_furnace_is_watertight(all_kernels, res, shape, mode):
    """Inside a closed emitter every pixel sees Le: any hole (a pixel that sees the black
    background) or, point-sampled, any double count would show."""
    s = Scene()
    mesh = sc.inward_box(2.0, 4) if shape == "box" else sc.uv_sphere((0, 0, 0), 1.5, 12, 24, inward=True)
    if shape == "sphere":
        mesh = sc.weld([mesh])
    s.add_mesh(*mesh, s.material(emission=(1.0, 0.5, 2.0)))
    result = all_kernels[res, mode].run(s, s.emission())
    expected = np.pi * np.array([1.0, 0.5, 2.0])
    np.testing.assert_allclose(result.irradiance, np.tile(expected, (len(result.irradiance), 1)), rtol=2e-6)


@pytest.mark.parametrize("bounces", [0, 1, 2, 5])
def test_furnace_bounces_follow_the_geometric_series(kernels, bounces):
    rho, le = 0.6, 1.0
    s = Scene()
    s.add_mesh(*sc.inward_box(2.0, 3), s.material(albedo=rho, emission=le))
    result, changes = kernels[32].bounce(s, bounces)
    expected = np.pi * le * sum(rho ** k for k in range(bounces + 1))
    np.testing.assert_allclose(result.irradiance, expected, rtol=1e-5)
    # Relative change per pass shrinks like the series' terms.
    assert all(b < a for a, b in zip(changes, changes[1:]))


# ---- closed forms with a silhouette -------------------------------------------------------------
DISKS = [(1.0, 1.0), (1.0, 0.5), (0.5, 1.0), (2.0, 0.7)]


def disk_exact(radius, height):
    polygon = sc.disk((0, height, 0), -UP, radius, 128)[0][1:]
    exact = polygon_irradiance(np.zeros(3), UP, polygon, 1.0)
    assert abs(exact - np.pi * radius**2 / (radius**2 + height**2)) < 1e-3  # the 128-gon is a disk
    return exact


@pytest.mark.parametrize("res", VIEW_RESOLUTIONS)
@pytest.mark.parametrize("radius, height", DISKS)
def test_coaxial_disk_is_exact_area_weighted(kernels, res, radius, height):
    s, point = disk_scene(radius, height)
    value = kernels[res].run(s, s.emission(), views=[point]).irradiance[point, 0]
    assert value == pytest.approx(disk_exact(radius, height), rel=AREA_RTOL)
    assert value == pytest.approx(emulate_view_area(s, s.emission(), point, res, DEFAULT_ORIGIN_OFFSET)[0], rel=AREA_RTOL)


@pytest.mark.parametrize("res", VIEW_RESOLUTIONS)
@pytest.mark.parametrize("radius, height", DISKS)
def test_coaxial_disk_point_sampled(point_kernels, res, radius, height):
    s, point = disk_scene(radius, height)
    result = point_kernels[res].run(s, s.emission(), views=[point])
    sin_theta = radius / np.hypot(radius, height)
    assert abs(result.irradiance[point, 0] - disk_exact(radius, height)) <= silhouette_bound(res, sin_theta)
    emulated, _ = emulate_view(s, s.emission(), point, res, DEFAULT_ORIGIN_OFFSET)
    assert abs(result.irradiance[point, 0] - emulated[0]) <= np.pi / disk_pixel_count(res) + 1e-6


def test_point_sampled_disk_error_shrinks_with_resolution(point_kernels):
    s, point = disk_scene(1.0, 1.0)
    errors = [abs(point_kernels[res].run(s, s.emission(), views=[point]).irradiance[point, 0] - np.pi / 2)
              for res in VIEW_RESOLUTIONS]
    assert errors[-1] < errors[0] / 4, errors


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


@pytest.mark.parametrize("mode", ["area", "point"])
def test_disk_is_rotation_invariant(all_kernels, rng, mode):
    s, point = disk_scene(1.0, 1.0)
    kernel = all_kernels[32, mode]
    reference = kernel.run(s, s.emission(), views=[point]).irradiance[point, 0]
    for _ in range(6):
        rot = random_rotation(rng)
        rotated, _ = disk_scene(1.0, 1.0, transform=lambda p, n: (p @ rot.T, n @ rot.T))
        value = kernel.run(rotated, rotated.emission(), views=[point]).irradiance[point, 0]
        if mode == "area":  # exact areas do not depend on the frame
            assert value == pytest.approx(reference, rel=AREA_RTOL)
        else:  # the image is symmetric about the view axis, so only rounding ties may move a pixel
            assert abs(value - reference) <= 2 * np.pi / disk_pixel_count(32)


@pytest.mark.parametrize("mode", ["area", "point"])
@pytest.mark.parametrize("res", VIEW_RESOLUTIONS)
def test_half_occluded_disk_halves_the_irradiance(all_kernels, res, mode):
    """A blocker whose edge passes over the view axis along a view-frame axis covers exactly
    the pixels on one side of it: the image is mirror-symmetric, so exactly half. Area-weighted,
    the edge runs along the disk's triangle edges, so every disk triangle is wholly hidden or
    wholly seen and the half is exact too (the disk's sub-pixel centre triangles are judged at
    their centroids, which lie clearly on one side)."""
    s, point = disk_scene(1.0, 1.0)
    kernels = {res: all_kernels[res, mode]}
    full = kernels[res].run(s, s.emission(), views=[point]).irradiance[point, 0]
    blocker = s.material(albedo=0.0)
    # A large black square at half height covering x < 0 (its edge lies along world z, which is
    # the view frame's second axis for the normal +Y).
    p, n, t = sc.grid((0, 0.5, 0), -UP, 4.0, 1)
    p[:, 0] = np.where(p[:, 0] > 0, 0.0, p[:, 0])
    s.add_mesh(p, n, t, blocker)
    half = kernels[res].run(s, s.emission(), views=[point]).irradiance[point, 0]
    assert half == pytest.approx(full / 2, rel=1e-6)


# ---- emulation and invariants -------------------------------------------------------------------
def random_scene(rng, triangles=60, emitters=3):
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), UP, 2.0, 4), s.material(albedo=0.5))
    for _ in range(emitters):
        m = s.material(emission=rng.uniform(0.2, 3.0, size=3))
        c = rng.uniform(-1.5, 1.5, size=3) * [1, 0, 1] + [0, rng.uniform(0.3, 2.0), 0]
        s.add_mesh(*sc.disk(c, rng.normal(size=3), rng.uniform(0.1, 0.6), 12), m)
    soup = rng.uniform(-2, 2, size=(triangles, 3, 3)) * [1, 0.5, 1] + [0, 1.2, 0]
    soup += rng.normal(scale=0.3, size=(triangles, 3, 3))
    normals = np.repeat(np.cross(soup[:, 1] - soup[:, 0], soup[:, 2] - soup[:, 0]), 3, axis=0)
    s.add_mesh(soup.reshape(-1, 3), normals / np.linalg.norm(normals, axis=1, keepdims=True),
               np.arange(3 * triangles).reshape(-1, 3), s.material(albedo=0.4))
    return s


def test_chaos_matches_the_numpy_emulation_point_sampled(point_kernels, rng):
    for trial in range(3):
        s = random_scene(rng)
        radiance = s.emission() + rng.uniform(0, 0.5, size=s.emission().shape)  # varied vertex radiance
        views = rng.choice(25, size=4, replace=False)
        result = point_kernels[16].run(s, radiance, views=views)
        for v in views:
            emulated, ids = emulate_view(s, radiance, v, 16, DEFAULT_ORIGIN_OFFSET)
            # Up to two tie pixels may go either way; each weighs at most pi max(L) / N_disk.
            slack = 2 * np.pi * radiance.max() / disk_pixel_count(16)
            np.testing.assert_allclose(result.irradiance[v], emulated, atol=slack, err_msg=f"trial {trial} view {v}")


def test_chaos_matches_the_numpy_emulation_area_weighted(kernels, rng):
    for trial in range(3):
        s = random_scene(rng)
        radiance = s.emission() + rng.uniform(0, 0.5, size=s.emission().shape)
        views = rng.choice(25, size=4, replace=False)
        result = kernels[16].run(s, radiance, views=views)
        for v in views:
            emulated = emulate_view_area(s, radiance, v, 16, DEFAULT_ORIGIN_OFFSET)
            # Two tie pixels, each moving at most one pixel's weight between two triangles, plus
            # the float32 areas.
            slack = 2 * 2 * np.pi * radiance.max() / disk_pixel_count(16) + AREA_RTOL * np.abs(emulated)
            assert (np.abs(result.irradiance[v] - emulated) <= slack).all(), (trial, v, result.irradiance[v], emulated)


@pytest.mark.parametrize("mode", ["area", "point"])
def test_same_input_gives_bit_identical_output(all_kernels, rng, mode):
    kernels = {32: all_kernels[32, mode]}
    s = random_scene(rng, triangles=200, emitters=5)
    first = kernels[32].run(s, s.emission())
    for chunk in (4096, 7):
        again = kernels[32].run(s, s.emission(), chunk=chunk)
        assert first.irradiance.tobytes() == again.irradiance.tobytes()
        assert first.radiance.tobytes() == again.radiance.tobytes()
        assert first.stats.tobytes() == again.stats.tobytes()


def test_degenerate_input_never_writes_nan_or_inf(kernels):
    s = Scene()
    m = s.material(albedo=0.5, emission=1.0)
    s.add_mesh(*sc.grid((0, 0, 0), UP, 1.0, 2), m)
    degenerate = np.array([[0, 1, 0], [0, 1, 0], [0, 1, 0],      # one point three times
                           [0, 2, 0], [1, 2, 0], [2, 2, 0],      # collinear
                           [0, 1, 1], [0, 1, 1], [1, 1, 1]], float)
    zero_normals = np.zeros((9, 3))
    s.add_mesh(degenerate, zero_normals, np.arange(9).reshape(-1, 3), m)
    s.add_mesh(np.zeros((3, 3)), np.tile(UP, (3, 1)), [[0, 1, 2]], m)  # a zero-area mesh
    result = kernels[32].run(s, s.emission())
    assert np.isfinite(result.irradiance).all() and np.isfinite(result.radiance).all()
    # Points with a zero normal still get a finite (if meaningless) view; the real points are
    # unaffected by the degenerate triangles.
    clean = Scene()
    clean.add_mesh(*sc.grid((0, 0, 0), UP, 1.0, 2), clean.material(albedo=0.5, emission=1.0))
    reference = kernels[32].run(clean, clean.emission())
    np.testing.assert_array_equal(result.irradiance[:9], reference.irradiance)


def test_ten_kilometres_from_the_origin(kernels):
    far = np.array([10_000.0, 250.0, -10_000.0])
    s, point = disk_scene(1.0, 1.0)
    shifted, _ = disk_scene(1.0, 1.0, transform=lambda p, n: (p + far, n))
    near = kernels[32].run(s, s.emission(), views=[point]).irradiance[point, 0]
    result = kernels[32].run(shifted, shifted.emission(), views=[point])
    assert np.isfinite(result.irradiance).all()
    # float32 positions at 10 km are quantized to ~1 mm, which moves the rim by < 1e-3 relative.
    assert abs(result.irradiance[point, 0] - near) <= 2 * np.pi / disk_pixel_count(32)


def test_stats_count_the_rasterized_triangles(kernels):
    s, point = disk_scene(1.0, 1.0, segments=32)
    result = kernels[32].run(s, s.emission(), views=[point])
    visited, rasterized = result.stats[0]["triangles_visited"], result.stats[0]["triangles_rasterized"]
    assert visited == 8 + 32
    assert rasterized == 32  # the receiver's own coplanar grid lies below the horizon


def test_benchmark_quick_mode_runs():
    """The benchmark that BENCHMARKS.md records keeps working (its numbers are not asserted)."""
    import subprocess, sys
    from nusselt_harness.paths import REPO_ROOT
    done = subprocess.run([sys.executable, "-m", "nusselt_harness.bench_kernel", "--quick"], capture_output=True,
                          text=True, timeout=300, cwd=REPO_ROOT / "harness")
    assert done.returncode == 0, done.stderr
    for mode in ("raster", "point", "area"):
        for res in (8, 16, 32, 64):
            assert f"\n| {mode} | {res} | " in done.stdout
    assert "nan" not in done.stdout.lower()


# ---- a small sun: energy-conserving and smooth (docs/coverage.md) ---------------------------
def sun_scene(theta, radius, distance, blocker=False):
    """Receiver at the origin facing +Y; an emissive sphere (radiance 1000) at `distance`, at
    angle theta from the zenith; optionally a large black quad at a third of the way hiding it."""
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), UP, 0.5, 2), s.material(albedo=0.5))
    centre = distance * np.array([np.sin(theta), np.cos(theta), 0.0])
    s.add_mesh(*sc.weld([sc.uv_sphere(centre, radius, 12, 24)]), s.material(emission=1000.0))
    if blocker:
        axis = centre / distance
        p, n, t = sc.grid(centre / 3, -axis, 0.3 * distance, 2)
        s.add_mesh(p, n, t, s.material(albedo=0.0))
    return s, 4


def mesh_sun_irradiance(s, point):
    """Exact E of the tessellated sun (float64): radiance times the projected solid angle of its
    front faces, all above the horizon and unoccluded."""
    basis = view_basis(UP)
    origin = s.point_positions[point] + UP * DEFAULT_ORIGIN_OFFSET
    total = 0.0
    sun = s.triangle_indices[s.triangle_indices.min(axis=1) >= 9]  # the grid has points 0..8
    for tri in sun:
        v = (s.point_positions[tri] - origin) @ basis.T
        if np.dot(np.cross(v[1] - v[0], v[2] - v[0]), v[0]) < 0:
            total += projected_solid_angle(*v)
    return 1000.0 * total


@pytest.mark.parametrize("radius", [1.0, 5.0])  # a third of a pixel at R = 32, and about two pixels
def test_moving_sun_is_exact_and_smooth(kernels, radius):
    distance, previous = 100.0, None
    for theta in np.radians(np.arange(0.0, 75.0, 0.5)):
        s, point = sun_scene(theta, radius, distance)
        value = kernels[32].run(s, s.emission(), views=[point]).irradiance[point, 0]
        exact = mesh_sun_irradiance(s, point)
        sphere = np.pi * 1000.0 * (radius / distance) ** 2 * np.cos(theta)
        assert value == pytest.approx(exact, rel=1e-3), np.degrees(theta)
        assert value == pytest.approx(sphere, rel=0.03)  # the 24 x 12 tessellation is a sphere to 3 %
        if previous is not None:  # no popping: it changes as the exact value does
            assert abs((value - previous[0]) - (exact - previous[1])) <= 2e-3 * exact
        previous = (value, exact)


@pytest.mark.parametrize("radius", [1.0, 5.0])
def test_hidden_sun_gives_nothing(kernels, radius):
    for theta in np.radians([0.0, 30.0, 60.0]):
        s, point = sun_scene(theta, radius, 100.0, blocker=True)
        assert kernels[32].run(s, s.emission(), views=[point]).irradiance[point, 0] == 0.0


def test_raster_baseline_renders_the_disk(gl_session):
    """The benchmark's baseline (the ordinary GL pipeline, one draw per view) sees the coaxial
    disk like a point-sampled view: within the silhouette bound at R = 64."""
    from nusselt_harness.raster_baseline import RasterBaseline
    s, point = disk_scene(1.0, 1.0)
    baseline = RasterBaseline(gl_session, 64)
    value = baseline.run(s, s.emission(), [point])[0, 0]
    baseline.release()
    assert abs(value - disk_exact(1.0, 1.0)) <= silhouette_bound(64, np.sqrt(0.5))


def test_layout_is_read_from_the_shared_header():
    """nusselt_harness.layout parses shaders/gpu_layout.h: its structs (sizes checked against
    the header's static_asserts on import) and constants agree with the disk-pixel rule."""
    from nusselt_harness.layout import CONSTANTS, STRUCTS
    assert {"GPU_POINT", "GPU_MATERIAL", "GPU_TRIANGLE", "GPU_LOD_LEVEL", "GPU_CHILD_RANGE", "GPU_VIEW_STATS"} <= set(STRUCTS)
    for res in VIEW_RESOLUTIONS:
        assert disk_pixel_count(res) == CONSTANTS[f"NU_DISK_PIXELS_{res}"]
    assert STRUCTS["GPU_POINT"].names == ("position", "material", "normal", "flags")
