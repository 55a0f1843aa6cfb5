"""shaders/gi/hemisphere_view.comp against closed forms (DESIGN-NOTES section 7), a float64
numpy emulation of the same views, and the invariants the kernel promises: watertight exact
coverage, bit-identical determinism, no NaN or Inf from degenerate input.

Tolerances. The kernel point-samples the cosine-weighted hemisphere at the N_disk pixel centres
inside the unit disk, each of weight pi/N_disk. A uniform environment is therefore exact, and so
is a furnace (every pixel sees the same radiance). Against a closed form with a sharp emitter
silhouette the only error is which pixel centres fall inside the silhouette: every wrong pixel
is one whose cell the silhouette's boundary crosses, so |E - E_exact| <= pi L * crossed / N_disk
is a rigorous bound (`silhouette_bound`). The numpy emulation casts the same rays in float64
and must agree to within a pixel's weight, the width of a rounding tie.
"""
import numpy as np
import pytest

from nusselt_harness import HemisphereKernel, Scene
from nusselt_harness import scene as sc
from nusselt_harness.hemisphere import DEFAULT_ORIGIN_OFFSET
from nusselt_harness.layout import VIEW_RESOLUTIONS, disk_pixel_count
from nusselt_harness.reference import emulate_view, polygon_irradiance

UP = np.array([0.0, 1.0, 0.0])


@pytest.fixture(scope="module")
def kernels(gl_session):
    made = {res: HemisphereKernel(gl_session, res) for res in VIEW_RESOLUTIONS}
    yield made
    for k in made.values():
        k.release()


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
@pytest.mark.parametrize("res", VIEW_RESOLUTIONS)
def test_uniform_environment_gives_exactly_pi_l(kernels, res):
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), UP, 1.0, 3), s.material(albedo=0.3))
    result = kernels[res].run(s, s.emission(), background=(1.0, 2.0, 0.25))
    expected = np.float32(np.pi) * np.array([1.0, 2.0, 0.25], dtype=np.float32)
    np.testing.assert_array_equal(result.irradiance, np.tile(expected, (len(result.irradiance), 1)))


@pytest.mark.parametrize("res", VIEW_RESOLUTIONS)
@pytest.mark.parametrize("shape", ["box", "sphere"])
def test_furnace_is_watertight(kernels, res, shape):
    """Inside a closed emitter every pixel sees Le: any hole or double count would show."""
    s = Scene()
    mesh = sc.inward_box(2.0, 4) if shape == "box" else sc.uv_sphere((0, 0, 0), 1.5, 12, 24, inward=True)
    if shape == "sphere":
        mesh = sc.weld([mesh])
    s.add_mesh(*mesh, s.material(emission=(1.0, 0.5, 2.0)))
    result = kernels[res].run(s, s.emission())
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
@pytest.mark.parametrize("res", VIEW_RESOLUTIONS)
@pytest.mark.parametrize("radius, height", [(1.0, 1.0), (1.0, 0.5), (0.5, 1.0), (2.0, 0.7)])
def test_coaxial_disk(kernels, res, radius, height):
    s, point = disk_scene(radius, height)
    result = kernels[res].run(s, s.emission(), views=[point])
    polygon = sc.disk((0, height, 0), -UP, radius, 128)[0][1:]
    exact = polygon_irradiance(np.zeros(3), UP, polygon, 1.0)
    assert abs(exact - np.pi * radius**2 / (radius**2 + height**2)) < 1e-3  # the 128-gon is a disk
    sin_theta = radius / np.hypot(radius, height)
    assert abs(result.irradiance[point, 0] - exact) <= silhouette_bound(res, sin_theta)
    emulated, _ = emulate_view(s, s.emission(), point, res, DEFAULT_ORIGIN_OFFSET)
    assert abs(result.irradiance[point, 0] - emulated[0]) <= np.pi / disk_pixel_count(res) + 1e-6


def test_coaxial_disk_error_shrinks_with_resolution(kernels):
    s, point = disk_scene(1.0, 1.0)
    errors = [abs(kernels[res].run(s, s.emission(), views=[point]).irradiance[point, 0] - np.pi / 2)
              for res in VIEW_RESOLUTIONS]
    assert errors[-1] < errors[0] / 4, errors


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def test_disk_is_rotation_invariant(kernels, rng):
    s, point = disk_scene(1.0, 1.0)
    reference = kernels[32].run(s, s.emission(), views=[point]).irradiance[point, 0]
    for _ in range(6):
        rot = random_rotation(rng)
        rotated, _ = disk_scene(1.0, 1.0, transform=lambda p, n: (p @ rot.T, n @ rot.T))
        value = kernels[32].run(rotated, rotated.emission(), views=[point]).irradiance[point, 0]
        # The image is symmetric about the view axis, so only rounding ties may move a pixel.
        assert abs(value - reference) <= 2 * np.pi / disk_pixel_count(32)


@pytest.mark.parametrize("res", VIEW_RESOLUTIONS)
def test_half_occluded_disk_halves_the_irradiance(kernels, res):
    """A blocker whose edge passes over the view axis along a view-frame axis covers exactly
    the pixels on one side of it: the image is mirror-symmetric, so exactly half."""
    s, point = disk_scene(1.0, 1.0)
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


def test_chaos_matches_the_numpy_emulation(kernels, rng):
    for trial in range(3):
        s = random_scene(rng)
        radiance = s.emission() + rng.uniform(0, 0.5, size=s.emission().shape)  # varied vertex radiance
        views = rng.choice(25, size=4, replace=False)
        result = kernels[16].run(s, radiance, views=views)
        for v in views:
            emulated, ids = emulate_view(s, radiance, v, 16, DEFAULT_ORIGIN_OFFSET)
            # Up to two tie pixels may go either way; each weighs at most pi max(L) / N_disk.
            slack = 2 * np.pi * radiance.max() / disk_pixel_count(16)
            np.testing.assert_allclose(result.irradiance[v], emulated, atol=slack, err_msg=f"trial {trial} view {v}")


def test_same_input_gives_bit_identical_output(kernels, rng):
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
    for res in (8, 16, 32, 64):
        assert f"\n| {res} | " in done.stdout
    assert "nan" not in done.stdout.lower()
