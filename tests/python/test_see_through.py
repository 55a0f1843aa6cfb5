"""See-through materials in shaders/gi/hemisphere_view.comp (the NU_TRANSMITTANCE variant):
transparent sheets, cloud and atmosphere volumes, and two-sided cards, against closed forms.

Tolerances. The optical depth is summed in steps of 1/NU_OPTICAL_DEPTH_STEPS (4096), so a
pixel's transmittance T is good to half a step: relative 1.2e-4 (`TAU_RTOL`), and its
absorbed share 1 - T to 1.2e-4 * T / (1 - T). Area-weighted, an emitter that nothing hides is
exact to AREA_RTOL; the transmittance in front of it is sampled at the pixel centres it wins,
which is exact where T is constant over the emitter (a sheet). Where T varies (a slab seen at varying
angles) each triangle's share samples T at the few centres it wins, which for the long thin
wedges of a disk's fan is a first-order sampling of T along them: `SLAB_RTOL` = 1 %, measured
0.1 to 0.8 % at R = 16 and 32 (0.3 % at R = 64) for the slabs below. Point-sampled, the kernel's answer is a known sum over the
pixel centres, which the tests recompute in float64 from the same directions.
"""
import numpy as np
import pytest

from nusselt_harness import HemisphereKernel, Scene
from nusselt_harness import scene as sc
from nusselt_harness.hemisphere import uses_transmittance
from nusselt_harness.layout import disk_directions, disk_pixel_count
from nusselt_harness.reference import polygon_irradiance

UP = np.array([0.0, 1.0, 0.0])
AREA_RTOL = 1e-4
TAU_RTOL = 0.5 / 4096 * 1.01
SLAB_RTOL = 1e-2
SHEET_TAU_LIMIT = 16.0  # NU_MAX_SHEET_OPTICAL_DEPTH: a sheet of opacity 1 lets exp(-16) through


@pytest.fixture(scope="module")
def kernels(gl_session):
    made = {(res, mode): HemisphereKernel(gl_session, res, mode) for res in (16, 32) for mode in ("area", "point")}
    yield made
    for k in made.values():
        k.release()


def receiver_under_disk(radius=1.0, height=1.0, emission=1.0):
    """A receiver grid at the origin facing +Y (its centre is point 4) under a coaxial emitting
    disk facing down."""
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), UP, 0.1, 2), s.material(albedo=0.5))
    s.add_mesh(*sc.disk((0, height, 0), -UP, radius, 128), s.material(emission=emission))
    return s, 4


def disk_irradiance(radius, height, radiance=1.0):
    """The 128-gon's exact irradiance (its area is what the kernel integrates)."""
    n = 128
    r2 = radius**2 * n * np.sin(2 * np.pi / n) / (2 * np.pi)  # disk of the polygon's area
    return np.pi * radiance * r2 / (r2 + height**2)


def slab_irradiance(radius, height, extinction, thickness, radiance=1.0):
    """A coaxial disk of radius r at height h seen through a slab of `thickness` and extinction
    s: E = 2 pi L int_0^atan(r/h) exp(-s thickness / cos t) cos t sin t dt."""
    t = np.linspace(0.0, np.arctan(radius / height), 20001)
    f = np.exp(-extinction * thickness / np.cos(t)) * np.cos(t) * np.sin(t)
    return 2 * np.pi * radiance * np.trapezoid(f, t)


def point_sampled_slab(res, radius, height, extinction, thickness):
    """What the point-sampled kernel computes for slab_irradiance: the same sum over its pixel
    centres (those inside the disk's cone), in float64."""
    d = disk_directions(res)
    inside = np.hypot(d[:, 0], d[:, 1]) / d[:, 2] < radius / height  # tan(theta) < r / h
    return np.pi / disk_pixel_count(res) * np.exp(-extinction * thickness / d[inside, 2]).sum()


def test_only_see_through_scenes_get_the_variant():
    s, _ = receiver_under_disk()
    assert not uses_transmittance(s.gpu_materials())
    s.material(kind="card", param=0.5)
    assert not uses_transmittance(s.gpu_materials())  # cards are opaque
    for kind in ("transparent", "cloud", "atmosphere"):
        t = Scene()
        t.material(kind=kind, param=0.5)
        assert uses_transmittance(t.gpu_materials())


@pytest.mark.parametrize("res", [16, 32])
@pytest.mark.parametrize("opacity", [0.0, 0.3, 0.9, 1.0])
def test_a_black_sheet_lets_one_minus_its_opacity_through(kernels, res, opacity):
    s, point = receiver_under_disk()
    s.add_mesh(*sc.grid((0, 0.5, 0), -UP, 40.0, 2), s.material(kind="transparent", param=opacity))
    value = kernels[res, "area"].run(s, s.emission(), views=[point]).irradiance[point, 0]
    through = max(1.0 - opacity, np.exp(-SHEET_TAU_LIMIT))
    assert value == pytest.approx(through * disk_irradiance(1.0, 1.0), rel=AREA_RTOL + TAU_RTOL, abs=1e-9)


@pytest.mark.parametrize("mode", ["area", "point"])
@pytest.mark.parametrize("opacity", [0.3, 0.8])
def test_an_emissive_sheet_glows_with_its_opacity(kernels, mode, opacity):
    """An emissive transparent disk with the black sky behind gives opacity * pi L r^2/(r^2+h^2);
    point-sampled, exactly the opaque disk's pixel count times the opacity."""
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), UP, 0.1, 2), s.material(albedo=0.5))
    s.add_mesh(*sc.disk((0, 1.0, 0), -UP, 1.0, 128), s.material(emission=2.0, kind="transparent", param=opacity))
    value = kernels[32, mode].run(s, s.emission(), views=[4]).irradiance[4, 0]
    opaque, _ = receiver_under_disk(emission=2.0)
    solid = kernels[32, mode].run(opaque, opaque.emission(), views=[4]).irradiance[4, 0]
    rtol = AREA_RTOL + TAU_RTOL * (1 - opacity) / opacity
    assert value == pytest.approx(opacity * solid, rel=rtol)
    if mode == "area":
        assert value == pytest.approx(opacity * disk_irradiance(1.0, 1.0, 2.0), rel=rtol)


@pytest.mark.parametrize("mode", ["area", "point"])
def test_a_sheet_behind_an_opaque_surface_does_nothing(kernels, mode):
    """A glowing sheet inside the emitter's cone but behind it neither attenuates nor glows."""
    s, point = receiver_under_disk()
    plain = kernels[32, mode].run(s, s.emission(), views=[point]).irradiance[point, 0]
    s.add_mesh(*sc.grid((0, 1.5, 0), -UP, 1.0, 2), s.material(emission=5.0, kind="transparent", param=0.5))
    value = kernels[32, mode].run(s, s.emission(), views=[point]).irradiance[point, 0]
    assert value == pytest.approx(plain, rel=1e-6)


@pytest.mark.parametrize("res", [16, 32])
@pytest.mark.parametrize("kind", ["cloud", "atmosphere"])
@pytest.mark.parametrize("radius", [0.6, 1.0])
def test_a_slab_of_volume_attenuates_by_its_path_length(kernels, res, kind, radius):
    height, extinction, thickness = 1.0, 2.0, 0.4
    s, point = receiver_under_disk(radius, height)
    s.add_mesh(*sc.box((-5, 0.3, -5), (5, 0.3 + thickness, 5), 8), s.material(kind=kind, param=extinction))
    area = kernels[res, "area"].run(s, s.emission(), views=[point]).irradiance[point, 0]
    point_sampled = kernels[res, "point"].run(s, s.emission(), views=[point]).irradiance[point, 0]
    # The 128-gon has a disk's area, not its shape; the slab integral is for the disk.
    exact = slab_irradiance(radius, height, extinction, thickness) * disk_irradiance(radius, height) / (
        np.pi * radius**2 / (radius**2 + height**2))
    assert area == pytest.approx(exact, rel=SLAB_RTOL)
    # Point-sampled: the pixel centres' own sum (a centre exactly on the rim could go either
    # way: one pixel's weight).
    expected = point_sampled_slab(res, radius, height, extinction, thickness)
    assert point_sampled == pytest.approx(expected, rel=TAU_RTOL * extinction * 2, abs=np.pi / disk_pixel_count(res))


def test_view_point_and_emitter_inside_the_volume(kernels):
    """Both inside one closed volume: no crossing in front of the emitter, only the exit beyond
    it, which counts s * t_o: the attenuation is exp(-s h / cos theta) as in a slab of height h."""
    radius, height, extinction = 0.6, 1.0, 0.5
    s, point = receiver_under_disk(radius, height)
    s.add_mesh(*sc.box((-3, -3, -3), (3, 3, 3), 4), s.material(kind="atmosphere", param=extinction))
    value = kernels[32, "area"].run(s, s.emission(), views=[point]).irradiance[point, 0]
    exact = slab_irradiance(radius, height, extinction, height) * disk_irradiance(radius, height) / (
        np.pi * radius**2 / (radius**2 + height**2))
    assert value == pytest.approx(exact, rel=SLAB_RTOL)


def test_volume_behind_the_emitter_changes_nothing(kernels):
    s, point = receiver_under_disk()
    plain = kernels[32, "area"].run(s, s.emission(), views=[point]).irradiance[point, 0]
    s.add_mesh(*sc.box((-0.2, 2.0, -0.2), (0.2, 2.4, 0.2), 2), s.material(kind="cloud", param=3.0))
    assert kernels[32, "area"].run(s, s.emission(), views=[point]).irradiance[point, 0] == pytest.approx(plain, rel=1e-6)


@pytest.mark.parametrize("res", [16, 32])
def test_a_thick_glowing_cloud_looks_like_an_opaque_emitter(kernels, res):
    """Glow: each crossing in front shows its radiance times its share of 1 - T. A cloud thick
    enough to be opaque (T ~ 0 but for rays that graze its edges) must give what an opaque
    emissive box of the same shape gives; sub-pixel facets glow through their centroid pixel."""
    def scene(kind, param):
        s = Scene()
        s.add_mesh(*sc.grid((0, 0, 0), UP, 0.1, 2), s.material(albedo=0.5))
        s.add_mesh(*sc.box((-0.5, 0.3, -0.5), (0.5, 1.3, 0.5), 4), s.material(emission=1.0, kind=kind, param=param))
        return s
    cloud, solid = scene("cloud", 1000.0), scene("diffuse", 0.0)
    value = kernels[res, "area"].run(cloud, cloud.emission(), views=[4]).irradiance[4, 0]
    expected = kernels[res, "area"].run(solid, solid.emission(), views=[4]).irradiance[4, 0]
    assert value == pytest.approx(expected, rel=1e-3)


@pytest.mark.parametrize("mode", ["area", "point"])
def test_furnace_with_see_through_layers_stays_pi_le(kernels, mode):
    """Inside a closed emitter, sheets and clouds of the same radiance change nothing."""
    s = Scene()
    le = 1.5
    s.add_mesh(*sc.inward_box(4.0, 4), s.material(emission=le))
    s.add_mesh(*sc.grid((0, 0.5, 0), -UP, 3.0, 3), s.material(emission=le, kind="transparent", param=0.4))
    s.add_mesh(*sc.box((-0.5, 1.0, -0.5), (0.5, 1.5, 0.5), 2), s.material(emission=le, kind="cloud", param=1.0))
    probe = s.add_mesh(*sc.grid((0, -1.0, 0), UP, 0.5, 2), s.material(albedo=0.0))
    result = kernels[32, mode].run(s, s.emission(), views=probe)
    np.testing.assert_allclose(result.irradiance[probe, 0], np.pi * le, rtol=2e-3 if mode == "area" else 1e-5)


@pytest.mark.parametrize("mode", ["area", "point"])
def test_card_back_face_shows_its_backs_radiance(kernels, mode):
    """A card facing away from the receiver shows the radiance of its points' backs (two-sided
    points, the next index), not its fronts'; a diffuse surface's back face is black."""
    def seen(kind, back_share):
        s = Scene()
        s.add_mesh(*sc.grid((0, 0, 0), UP, 0.1, 2), s.material(albedo=0.5))
        card = s.add_mesh(*sc.disk((0, 1.0, 0), UP, 1.0, 128), s.material(emission=1.0, kind=kind, param=0.4))
        radiance = s.emission()
        if kind == "card":
            radiance[card + 1] *= back_share  # the backs; the fronts keep 1
        return kernels[32, mode].run(s, radiance, views=[4]).irradiance[4, 0]
    front, _ = receiver_under_disk()
    facing = kernels[32, mode].run(front, front.emission(), views=[4]).irradiance[4, 0]
    assert seen("diffuse", 1.0) == 0.0
    assert seen("card", 1.0) == pytest.approx(facing, rel=1e-5)
    assert seen("card", 0.3) == pytest.approx(0.3 * facing, rel=1e-5)


def test_card_lit_from_behind_glows_on_its_front(kernels):
    """Seed 000's two-sided cards: a card with a lamp below it and nothing above. Its backs' E is
    Lambert's closed form for the lamp (exact for an unoccluded emitter), its fronts see nothing,
    and each side sends out albedo / pi * (E_this_side + transmission * E_other_side): the front
    glows with albedo / pi * transmission * E_back."""
    albedo, transmission, le = 0.6, 0.5, 2.0
    s = Scene()
    card = s.add_mesh(*sc.grid((0, 0, 0), UP, 0.2, 2), s.material(albedo=albedo, kind="card", param=transmission))
    lamp_positions, lamp_normals, lamp_triangles = sc.disk((0, -0.5, 0), UP, 0.5, 128)
    s.add_mesh(lamp_positions, lamp_normals, lamp_triangles, s.material(emission=le))
    centre = card[4]
    result = kernels[32, "area"].run(s, s.emission(), views=[centre])  # its back is rendered too
    e_back = polygon_irradiance(np.zeros(3), -UP, lamp_positions[1:], le)
    assert result.irradiance[centre, 0] == 0.0
    assert result.irradiance[centre + 1, 0] == pytest.approx(e_back, rel=1e-3)
    glow = np.float32(albedo) * np.float32(1 / np.pi) * (np.float32(transmission) * result.irradiance[centre + 1, 0])
    assert result.radiance[centre, 0] == pytest.approx(glow, rel=1e-6)
    assert result.radiance[centre + 1, 0] == pytest.approx(albedo / np.pi * result.irradiance[centre + 1, 0], rel=1e-6)


@pytest.mark.parametrize("mode", ["area", "point"])
def test_see_through_views_are_bit_identical(kernels, mode):
    rng = np.random.default_rng(7)
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), UP, 2.0, 4), s.material(albedo=0.5))
    for k in range(6):
        centre = rng.uniform(-1, 1, 3) + (0, 1.5, 0)
        kind = ("transparent", "cloud", "atmosphere")[k % 3]
        mesh = sc.grid(centre, rng.normal(size=3), 1.0, 2) if kind == "transparent" else sc.box(centre - 0.3, centre + 0.3, 2)
        s.add_mesh(*mesh, s.material(emission=rng.uniform(0, 2, 3), kind=kind, param=rng.uniform(0.2, 2.0)))
    s.add_mesh(*sc.disk((0, 3, 0), -UP, 1.0, 32), s.material(emission=3.0))
    first = kernels[32, mode].run(s, s.emission())
    again = kernels[32, mode].run(s, s.emission(), chunk=5)
    assert first.irradiance.tobytes() == again.irradiance.tobytes()
    assert np.isfinite(first.irradiance).all() and (first.irradiance >= 0).all()
