"""One walk per view (shaders/gi/hemisphere_view.comp): the walk records the cut and the depth, id
and shade passes draw the record. Against the kernel that walks in every pass (its path for a cut
too large to record) it draws the same triangles and gives the same irradiance (the area sums
gathered per pixel instead of per triangle: equal to float rounding); a view whose cut overflows
the record is rendered again on that path, bit for bit, also among a workgroup's other views; and
the views a workgroup loops over give the same bits whatever the dispatch's size."""
import numpy as np
import pytest

from nusselt_harness import HemisphereKernel
from nusselt_harness.flat_scene import flatten_with_engine
from nusselt_harness.layout import CONSTANTS
from nusselt_harness.scene import Scene
import nusselt_harness.scene as sc

UP = (0.0, 1.0, 0.0)
DOWN = (0.0, -1.0, 0.0)
RECORD_CAPACITY = CONSTANTS["NU_VIEW_THREADS"] * CONSTANTS["NU_CUT_SLOTS_PER_THREAD"]


@pytest.fixture(scope="module")
def valley(gl_session, nusselt_bin, tmp_path_factory):
    """Terrain levels, cards, clouds and the atmosphere (see-through), the sun: every path."""
    return flatten_with_engine(nusselt_bin, "valley", tmp_path_factory.mktemp("valley"))


def relative_gap(a, b, views):
    ea, eb = a.irradiance[views], b.irradiance[views]
    return np.abs(ea - eb).max() / max(float(np.abs(eb).max()), 1e-30)


@pytest.mark.parametrize("res, coverage", [(16, "area"), (32, "area"), (16, "point")])
def test_the_recorded_cut_gives_what_walking_every_pass_gives(gl_session, valley, res, coverage):
    """Every point sends out radiance between 1 and 2 (a bounce pass: every pixel path, the
    see-through glow and the cards' backs show). Not the sun's 1.6e7: its limb triangles' projected solid angles are a
    few float ulps of the view's disk (1e-9 sr), and the code each path compiles to rounds them
    differently, by up to 2 % of the sun's irradiance at R = 16 (see BENCHMARKS.md)."""
    views = np.arange(0, len(valley.points), 3000, dtype=np.uint32)
    radiance = np.repeat(1.0 + (np.arange(len(valley.points)) % 7)[:, None] / 7.0, 3, axis=1).astype(np.float32)
    recorded = HemisphereKernel(gl_session, res, coverage).run_flat(valley, radiance, views)
    walked = HemisphereKernel(gl_session, res, coverage, record_cut=False).run_flat(valley, radiance, views)
    assert walked.irradiance[views].max() > 0
    assert relative_gap(recorded, walked, views) <= 1e-5
    for counter in ("triangles_visited", "triangles_rasterized", "triangles_culled", "queue_overflows"):
        assert (recorded.stats[counter] == walked.stats[counter]).all(), counter
    assert (walked.stats["triangles_recorded"] == 0).all()
    # Every view's cut fits: what the depth and optical-depth passes rasterized, and the
    # see-through triangles that turned out not to show.
    assert (recorded.stats["triangles_recorded"] >= recorded.stats["triangles_rasterized"]).all()
    assert (recorded.stats["triangles_rasterized"] > 0).all()
    assert (recorded.stats["triangles_recorded"] <= RECORD_CAPACITY).all()


def lamp_under_a_large_ceiling():
    """Points 0-8: a small floor whose views see more triangles than the record holds; 9-137: a disk
    lamp facing it; 138-2538: the ceiling above both (4,608 triangles), whose views see the floor and
    the lamp's back (136 triangles)."""
    s = Scene()
    s.add_mesh(*sc.grid((0, 0, 0), UP, 0.1, 2), s.material(albedo=0.5))
    s.add_mesh(*sc.disk((0, 1, 0), DOWN, 1.0, 128), s.material(emission=1.0))
    s.add_mesh(*sc.grid((0, 2, 0), DOWN, 6.0, 48), s.material(albedo=0.5, emission=0.25))
    return s


def test_a_cut_too_large_to_record_walks_every_pass_bit_for_bit(gl_session):
    """A receiver under a disk lamp, over a floor of more triangles than the record holds."""
    s = lamp_under_a_large_ceiling()
    views = [4]
    recorded = HemisphereKernel(gl_session, 16, "area").run(s, s.emission(), views=views)
    walked = HemisphereKernel(gl_session, 16, "area", record_cut=False).run(s, s.emission(), views=views)
    assert recorded.stats["triangles_rasterized"][0] > RECORD_CAPACITY
    assert recorded.stats["triangles_recorded"][0] == 0
    assert recorded.irradiance[4].tobytes() == walked.irradiance[4].tobytes()
    assert recorded.irradiance[4, 0] > 0


def test_views_rendered_again_among_a_workgroups_views_keep_their_bits(gl_session):
    """Two workgroups, four views each (g renders views g, g + 2, ...): the floor's views (turns 1
    and 3 of the first, 0 and 2 of the second) are rendered again walking after the others of their
    workgroup, and every view gives the bits it gives in a workgroup of its own. Every point sends
    out radiance (1 + its emission), so that every view sees some."""
    s = lamp_under_a_large_ceiling()
    views = np.array([9, 4, 0, 200, 10, 8, 2, 300], dtype=np.uint32)
    floor = views < 9
    radiance = (1.0 + s.emission()).astype(np.float32)
    two = HemisphereKernel(gl_session, 16, "area", max_groups=2).run(s, radiance, views=views)
    wide = HemisphereKernel(gl_session, 16, "area").run(s, radiance, views=views)
    assert (two.stats["triangles_recorded"][floor] == 0).all()
    assert (two.stats["triangles_recorded"][~floor] > 0).all()
    assert (two.irradiance[views] > 0).all()
    assert two.irradiance.tobytes() == wide.irradiance.tobytes()
    assert (two.stats == wide.stats).all()


def test_views_per_workgroup_do_not_change_a_bit(gl_session, valley):
    """chunk 7: seven views per dispatch, one workgroup each; 4096: at most NU_KERNEL_GROUPS
    workgroups, each looping over several views of the dispatch, one scratch record each."""
    views = np.arange(0, len(valley.points), 150, dtype=np.uint32)
    assert len(views) > CONSTANTS["NU_KERNEL_GROUPS"]
    kernel = HemisphereKernel(gl_session, 8, "area")
    emission = valley.emission()
    small = kernel.run_flat(valley, emission, views, chunk=7)
    large = kernel.run_flat(valley, emission, views, chunk=4096)
    assert small.irradiance.tobytes() == large.irradiance.tobytes()
    assert (small.stats == large.stats).all()


def test_a_workgroup_renders_a_bounded_number_of_views_per_dispatch(gl_session, nusselt_bin, tmp_path):
    """llvmpipe leaves every loop of an invocation once it has run 65,535 iterations in all, so a
    workgroup looping over a dispatch's views stopped rendering them after 30 to 45 Cornell views
    (the rest kept E = 0 and empty stats; measured with one workgroup). A dispatch gives each
    workgroup at most NU_MAX_VIEWS_PER_GROUP views and takes more dispatches for more: one
    workgroup then renders 200 views as 200 workgroups do, bit for bit. (The walls refine by their
    cells' size, as with `--static-patches`: the views must be long enough to reach the limit.)"""
    cornell = flatten_with_engine(nusselt_bin, "cornell", tmp_path)
    views = np.arange(0, len(cornell.points), 8, dtype=np.uint32)[:200]
    assert len(views) == 200
    emission = cornell.emission()
    wide = HemisphereKernel(gl_session, 32, "area").run_flat(cornell, emission, views, radiance_refinement=False)
    one = HemisphereKernel(gl_session, 32, "area", max_groups=1).run_flat(cornell, emission, views,
                                                                          radiance_refinement=False)
    assert (wide.stats["triangles_visited"] > 0).all()
    assert one.irradiance.tobytes() == wide.irradiance.tobytes()
    assert (one.stats == wide.stats).all()


def test_views_past_the_drivers_loop_limit_raise(gl_session, valley):
    """One view of the valley with LOD off draws about 300,000 triangles, past llvmpipe's loop limit
    (NU_LOOP_PROBE_TRIPS): its probe loop runs short and the harness raises instead of returning
    the cut view's numbers; the same view with LOD is whole (loops_cut 0). A driver without the
    limit renders both."""
    kernel = HemisphereKernel(gl_session, 8, "area")
    view = np.array([4000], dtype=np.uint32)
    whole = kernel.run_flat(valley, valley.emission(), view)
    assert (whole.stats["loops_cut"] == 0).all()
    if "llvmpipe" not in gl_session.info["GL_RENDERER"]:
        assert np.isfinite(kernel.run_flat(valley, valley.emission(), view, lod=False).irradiance).all()
        return
    with pytest.raises(RuntimeError, match="ended the loops of 1 of 1 views early or skipped them"):
        kernel.run_flat(valley, valley.emission(), view, lod=False)


def test_views_a_spent_loop_limit_skipped_are_refused_too(gl_session, valley):
    """One workgroup, three views with LOD off: the first spends llvmpipe's loop limit, and the loop
    over the workgroup's views then ends, so the other two are never rendered. The stats table
    starts as NU_VIEW_UNRENDERED, so all three are refused, not only the one whose probe ran short."""
    kernel = HemisphereKernel(gl_session, 8, "area", max_groups=1)
    views = np.array([4000, 8000, 12000], dtype=np.uint32)
    if "llvmpipe" not in gl_session.info["GL_RENDERER"]:  # no limit: all three whole
        assert (kernel.run_flat(valley, valley.emission(), views, lod=False).stats["loops_cut"] == 0).all()
        return
    with pytest.raises(RuntimeError, match="ended the loops of 3 of 3 views early or skipped them"):
        kernel.run_flat(valley, valley.emission(), views, lod=False)
