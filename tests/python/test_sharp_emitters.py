"""Emitters seen below the pixel lattice (shaders/gi/sharp_emitters.glsl) against closed forms
with partial occlusion.

An emitting rectangle above the receiver with a black rectangle between them, both parallel to the
receiver's plane: seen from the view origin the blocker's shadow on the emitter's plane is the
blocker scaled about the origin, so the visible part is the emitter minus one rectangle, and
Lambert's formula on rectangles gives E exactly. A small sun setting behind a straight edge: its
visible part is what the plane through the view origin and the edge leaves of its faces.

Tolerances. The kernel's visible share of an emitter triangle comes from one point in each of its
n x n sub-triangles (n = 32 for these large ones, whatever R: the pixel lattice does not enter),
placed by a hash. Only the sub-triangles a shadow edge crosses can be misjudged, each a
Bernoulli trial of variance at most 1/4 of its weight squared: about 100 of the 1,024 for a
rectangular shadow (three or four edges of about 32 sub-triangles each), a standard deviation of
about 0.5 % of the triangle's share, 0.6 % of E here. 1.5 % is 2.5 of them. An emitter that one
blocker hides whole, or that no blocker can reach, takes no tests at all: E is then exact.

The sun is a 12 x 6 UV sphere whose outline is a polygon, not a circle, so its exact value is
Lambert's formula on each of its front faces clipped by the plane through the view origin and the
edge (sun_clipped_exactly). Each of its small triangles takes 8 x 8 samples once an occluder may
hide it: the step-to-step change of the visible share measured within 0.55 % of the sun's light of
the exact change at R = 8, 16 and 32, within the issue's 1 %; the share itself within 0.4 %, held
to 1 %. The circle's closed form checks the geometry: the polygon's share is within 1.4 % of it.
"""
import numpy as np
import pytest

from nusselt_harness import HemisphereKernel, Scene
from nusselt_harness import scene as sc
from nusselt_harness.hemisphere import DEFAULT_ORIGIN_OFFSET, SHARP_EMITTER_RESOLUTIONS
from nusselt_harness.reference import polygon_irradiance

UP = np.array([0.0, 1.0, 0.0])


@pytest.fixture(scope="module")
def kernels(gl_session):
    made = {res: HemisphereKernel(gl_session, res, "area", sharp_emitters=True) for res in SHARP_EMITTER_RESOLUTIONS}
    yield made
    for k in made.values():
        k.release()


def rectangle(x0, x1, z0, z1, height):
    """An axis-aligned rectangle at `height` facing down (towards the receiver), two triangles."""
    p = np.array([[x0, height, z0], [x0, height, z1], [x1, height, z1], [x1, height, z0]], dtype=float)
    return p, np.tile(-UP, (4, 1)), np.array([[0, 2, 1], [0, 3, 2]])


def receiver():
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), UP, 0.5, 2), s.material(albedo=0.5))
    return s, 4  # the centre point of the 2 x 2 grid, at the origin


def rect_irradiance(origin, x0, x1, z0, z1, height):
    corners = np.array([[x0, height, z0], [x0, height, z1], [x1, height, z1], [x1, height, z0]])
    return polygon_irradiance(origin, UP, corners, 1.0)


# Emitter [-0.5, 0.5]^2 at height 2; blockers at height 1, each its own case: partly covering the
# emitter from one side, from a corner, through the middle, not at all, and wholly.
BLOCKERS = [(0.1, 0.6, -0.6, 0.6), (0.05, 0.5, 0.1, 0.5), (-0.1, 0.1, -0.6, 0.6), (-0.2, 0.15, -0.1, 0.2),
            (0.7, 0.9, -0.1, 0.1), (-0.3, 0.3, -0.3, 0.3)]


@pytest.mark.parametrize("res", SHARP_EMITTER_RESOLUTIONS)
@pytest.mark.parametrize("blocker", BLOCKERS)
def test_an_emitter_behind_a_blocker_shows_exactly_its_visible_part(kernels, res, blocker):
    origin = np.array([0.0, DEFAULT_ORIGIN_OFFSET, 0.0])
    s, point = receiver()
    s.add_mesh(*rectangle(-0.5, 0.5, -0.5, 0.5, 2.0), s.material(emission=1.0))
    s.add_mesh(*rectangle(*blocker, 1.0), s.material(albedo=0.0))
    # The blocker's shadow on the emitter's plane: scaled about the view origin.
    scale = (2.0 - origin[1]) / (1.0 - origin[1])
    x0, x1, z0, z1 = (np.array(blocker) * scale).tolist()
    hidden = (max(x0, -0.5), min(x1, 0.5), max(z0, -0.5), min(z1, 0.5))
    exact = rect_irradiance(origin, -0.5, 0.5, -0.5, 0.5, 2.0)
    if hidden[0] < hidden[1] and hidden[2] < hidden[3]:
        exact -= rect_irradiance(origin, *hidden, 2.0)
    got = kernels[res].run(s, s.emission(), views=[point]).irradiance[point, 0]
    assert got == pytest.approx(exact, rel=0.015), (res, blocker)


SUN_DISTANCE = 50.0
EDGE_NORMAL = np.array([1.0, -1.0, 0.0]) / np.sqrt(2.0)  # the plane through the origin and x = 1, y = 1


def sun(elevation, angular_radius):
    """A small sun (a 12 x 6 UV sphere, as the valley's) at `elevation` (radians, in the x-y plane)."""
    direction = np.array([np.cos(elevation), np.sin(elevation), 0.0])
    return sc.uv_sphere(direction * SUN_DISTANCE, SUN_DISTANCE * np.sin(angular_radius), 6, 12)


def sun_behind_edge(kernel, elevations, angular_radius, blocked):
    """The kernel's E from the sun at each of `elevations`, behind a black roof at height 1 that
    covers x < 1 (its edge along z) when `blocked`."""
    got = []
    for elevation in elevations:
        s, point = receiver()
        s.add_mesh(*sun(elevation, angular_radius), s.material(emission=1000.0))
        if blocked:
            s.add_mesh(*rectangle(-20.0, 1.0, -20.0, 20.0, 1.0), s.material(albedo=0.0))
        got.append(kernel.run(s, s.emission(), views=[point]).irradiance[point, 0])
    return np.array(got)


def clip_by_plane(polygon, normal, origin):
    """The part of a planar polygon on the positive side of the plane through `origin` with `normal`."""
    kept = []
    for p, q in zip(polygon, np.roll(polygon, -1, axis=0)):
        sp, sq = np.dot(normal, p - origin), np.dot(normal, q - origin)
        if sp >= 0:
            kept.append(p)
        if (sp >= 0) != (sq >= 0):
            kept.append(p + (q - p) * (sp / (sp - sq)))
    return np.array(kept)


def sun_clipped_exactly(elevation, angular_radius, blocked):
    """E at the view origin from the tessellated sun, exactly: Lambert's formula on each face
    turned to the origin, clipped by the plane through the origin and the roof's edge (the roof
    hides what lies above that plane; its far edges are out of the sun's way)."""
    origin = np.array([0.0, DEFAULT_ORIGIN_OFFSET, 0.0])
    edge_normal = np.array([1.0 - origin[1], -1.0, 0.0])  # through the origin and x = 1, y = 1
    positions, _, faces = sun(elevation, angular_radius)
    total = 0.0
    for face in positions[faces]:
        if np.dot(np.cross(face[1] - face[0], face[2] - face[0]), origin - face.mean(axis=0)) <= 0:
            continue
        visible = clip_by_plane(face, edge_normal, origin) if blocked else face
        if len(visible) >= 3:
            total += polygon_irradiance(origin, UP, visible, 1000.0)
    return total


def circle_share(elevation, angular_radius):
    """The visible share of a round sun of the same size: its disk cut by the edge's plane."""
    direction = np.array([np.cos(elevation), np.sin(elevation), 0.0])
    t = np.clip(np.arcsin(np.dot(EDGE_NORMAL, direction)) / angular_radius, -1.0, 1.0)
    return 1.0 - (np.arccos(t) - t * np.sqrt(1.0 - t * t)) / np.pi


@pytest.fixture(scope="module")
def sun_setting():
    """The sun's path, about a pixel across at R = 32 (a quarter at R = 8), crossing the edge at 45
    degrees elevation in 0.05 degree steps, and its exact visible share at each step."""
    angular_radius = np.arcsin(1.0 / 32.0)
    elevations = np.radians(45.0 + np.arange(-2.5, 2.5001, 0.05))
    exact = np.array([sun_clipped_exactly(e, angular_radius, True) / sun_clipped_exactly(e, angular_radius, False)
                      for e in elevations])
    circle = np.array([circle_share(e, angular_radius) for e in elevations])
    assert exact[0] == pytest.approx(1.0) and exact[-1] == 0.0  # from wholly seen to wholly hidden
    assert np.abs(exact - circle).max() < 0.015  # the polygon is close to the disk
    return elevations, angular_radius, exact


@pytest.mark.parametrize("res", SHARP_EMITTER_RESOLUTIONS)
def test_a_sub_pixel_sun_sets_behind_an_edge_continuously(kernels, res, sun_setting):
    elevations, angular_radius, exact = sun_setting
    free = sun_behind_edge(kernels[res], elevations, angular_radius, blocked=False)
    got = sun_behind_edge(kernels[res], elevations, angular_radius, blocked=True)
    ratio = got / free
    assert np.abs(ratio - exact).max() < 0.01, res
    assert np.abs(np.diff(ratio) - np.diff(exact)).max() < 0.01, res  # each step's change, of the sun's light
    assert got[-1] == 0.0 and ratio[0] == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize("res", SHARP_EMITTER_RESOLUTIONS)
def test_a_baffle_hanging_from_the_lamps_ceiling_still_hides_it(kernels, res):
    """A flat lamp's occluder list leaves out what lies on or behind its plane (the ceiling round
    it), and must keep what merely touches it: a black wall from the ceiling down to height 1 at
    x = 0.2 hides the lamp from x = 0.2, where it meets the ceiling, to 0.2 (2 - o) / (1 - o),
    its lower edge seen from the view origin at height o."""
    origin = np.array([0.0, DEFAULT_ORIGIN_OFFSET, 0.0])
    s, point = receiver()
    s.add_mesh(*rectangle(-0.5, 0.5, -0.5, 0.5, 2.0), s.material(emission=1.0))
    ceiling = s.material(albedo=0.0)
    s.add_mesh(*rectangle(-2.0, -0.5, -2.0, 2.0, 2.0), ceiling)  # the ceiling round the lamp, in its plane
    wall = np.array([[0.2, 1.0, -1.0], [0.2, 2.0, -1.0], [0.2, 2.0, 1.0], [0.2, 1.0, 1.0]])
    s.add_mesh(wall, np.tile([-1.0, 0.0, 0.0], (4, 1)), np.array([[0, 2, 1], [0, 3, 2]]), ceiling)
    cut = 0.2 * (2.0 - origin[1]) / (1.0 - origin[1])
    exact = rect_irradiance(origin, -0.5, 0.2, -0.5, 0.5, 2.0) + rect_irradiance(origin, cut, 0.5, -0.5, 0.5, 2.0)
    got = kernels[res].run(s, s.emission(), views=[point]).irradiance[point, 0]
    assert got == pytest.approx(exact, rel=0.015), res


def test_sharp_views_are_bit_identical_whatever_the_dispatch(gl_session):
    """Integer sums of the samples, whichever invocation takes which: the same bits on a second
    run and with every view of the dispatch in one workgroup (NU_MAX_VIEWS_PER_GROUP at a time)."""
    rng = np.random.default_rng(7)
    s, _ = receiver()
    s.add_mesh(*rectangle(-0.5, 0.5, -0.5, 0.5, 2.0), s.material(emission=1.0))
    for _ in range(6):
        x, z = rng.uniform(-0.6, 0.4, 2)
        s.add_mesh(*rectangle(x, x + 0.3, z, z + 0.2, rng.uniform(0.5, 1.5)), s.material(albedo=0.0))
    views = list(range(9))  # the receiver's points
    for res in SHARP_EMITTER_RESOLUTIONS:
        wide = HemisphereKernel(gl_session, res, "area", sharp_emitters=True)
        narrow = HemisphereKernel(gl_session, res, "area", sharp_emitters=True, max_groups=1)
        first = wide.run(s, s.emission(), views=views).irradiance
        assert np.array_equal(first, wide.run(s, s.emission(), views=views).irradiance)
        assert np.array_equal(first, narrow.run(s, s.emission(), views=views).irradiance)
        assert (first[views, 0] > 0).all()
        wide.release()
        narrow.release()
