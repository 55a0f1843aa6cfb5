"""The view hierarchy (engine/scene/cluster_tree.h) through the GLSL kernel: walking the tree of
clusters, with whole nodes culled below the horizon or facing away, gives what walking one root
range per instance gives (the same triangles that can show, summed in another order: equal to
float rounding), while it visits fewer triangles; the nodes the harness loads are the engine's."""
import json

import numpy as np
import pytest

from nusselt_harness import HemisphereKernel
from nusselt_harness.flat_scene import flatten_with_engine
from nusselt_harness.layout import CONSTANTS

# An emitting sphere (closed, opaque: its clusters, about 1/60 of it each, carry normal cones)
# over a ground quad and under a black open sheet seen from below (its back faces are occluders
# and must stay).
SPHERE_SCENE = {
    "format": "nusselt-scene", "version": 1, "name": "sphere_over_ground", "background": [0.0, 0.0, 0.0],
    "materials": [{"id": "ground", "albedo": [0.5, 0.5, 0.5]}, {"id": "lamp", "albedo": [0, 0, 0], "emission": [4, 4, 4]},
                  {"id": "black", "albedo": [0, 0, 0]}],
    "meshes": [
        {"name": "ground", "generator": "quad",
         "params": {"p0": [-4, 0, 4], "p1": [4, 0, 4], "p2": [4, 0, -4], "p3": [-4, 0, -4], "subdivisions": 12,
                    "material": "ground"}},
        {"name": "lamp", "generator": "sphere",
         "params": {"centre": [0.5, 2.5, 0], "radius": 0.8, "segments": 64, "rings": 32, "material": "lamp"}},
        {"name": "sheet", "generator": "quad",
         "params": {"p0": [-3, 1.5, 3], "p1": [-3, 1.5, -3], "p2": [-1, 1.5, -3], "p3": [-1, 1.5, 3], "material": "black"}},
    ],
    "nodes": [{"name": "ground", "mesh": "ground"}, {"name": "lamp", "mesh": "lamp"}, {"name": "sheet", "mesh": "sheet"}],
}


def tree_and_instances(kernel, flat, views):
    emission = flat.emission()
    with_tree = kernel.run_flat(flat, emission, views)
    # The kernel's walk from every instance's coarsest level (the sun pass's from the tree either way).
    per_instance = kernel.run_flat(flat, emission, views, roots=flat.instance_roots(True))
    return with_tree, per_instance


def expect_same_irradiance(a, b, views):
    ea, eb = a.irradiance[views].sum(axis=1), b.irradiance[views].sum(axis=1)
    assert np.abs(ea - eb).max() <= 1e-5 * max(ea.max(), 1e-30), np.abs(ea - eb).max()


@pytest.mark.parametrize("res", [16, 32])
def test_sphere_nodes_facing_away_are_culled_and_change_nothing(gl_session, nusselt_bin, tmp_path, res):
    scene = tmp_path / "sphere.json"
    scene.write_text(json.dumps(SPHERE_SCENE))
    flat = flatten_with_engine(nusselt_bin, str(scene), tmp_path / "flat")
    assert len(flat.nodes) and (flat.nodes["cone_cos"] > 0).any(), "the closed sphere's clusters carry cones"
    ground = flat.instances[0]
    views = np.arange(ground["first_point"], ground["first_point"] + ground["point_count"], dtype=np.uint32)
    kernel = HemisphereKernel(gl_session, res, "area")
    with_tree, per_instance = tree_and_instances(kernel, flat, views)
    expect_same_irradiance(with_tree, per_instance, views)
    assert with_tree.irradiance[views].max() > 0
    # The lamp's upper half faces away from every ground point: culled whole, never visited.
    assert (with_tree.stats["triangles_culled"] > 0).all()
    assert with_tree.stats["triangles_visited"].mean() < per_instance.stats["triangles_visited"].mean()
    assert (per_instance.stats["triangles_culled"] == 0).all()
    kernel.release()


def test_valley_tree_walk_equals_per_instance_walk(gl_session, nusselt_bin, tmp_path):
    """Terrain levels, cards, clouds and the atmosphere (see-through: their own root), the sun (its
    light from the sun pass)."""
    flat = flatten_with_engine(nusselt_bin, "valley", tmp_path / "flat")
    assert len(flat.tree_roots) == 2 and flat.see_through_tree_roots == 1
    assert (flat.tree_roots[:, 1] & 0xFFFF == CONSTANTS["NU_NODE_LEVEL"]).all()
    views = np.arange(0, len(flat.points), 4000, dtype=np.uint32)
    kernel = HemisphereKernel(gl_session, 16, "area")
    with_tree, per_instance = tree_and_instances(kernel, flat, views)
    expect_same_irradiance(with_tree, per_instance, views)
    assert with_tree.stats["triangles_culled"].mean() > 0
    assert (with_tree.stats["queue_overflows"] == 0).all()
    kernel.release()


def test_neighbouring_child_ranges_share_a_list_entry(gl_session, nusselt_bin, tmp_path):
    """The walk joins a child range to the entry of the item before it when they are neighbours
    in the triangle table (the children of neighbouring triangles are). The Cornell box's walls,
    with five levels, refine near the view into hundreds of 4-triangle ranges: with one entry per
    range an R = 64 view's lists (192 entries) overflowed in every view and drew coarser cells;
    joined, R = 64 takes the same cut as R = 32 (the refinement distances are scaled alike) with
    no overflow. The walls refine by their cells' size here (`--static-patches`): by radiance their
    black walls would stay coarse."""
    cornell = flatten_with_engine(nusselt_bin, "cornell", tmp_path)
    views = np.arange(0, len(cornell.points), 40, dtype=np.uint32)
    fine = HemisphereKernel(gl_session, 64, "area").run_flat(cornell, cornell.emission(), views, radiance_refinement=False)
    coarse = HemisphereKernel(gl_session, 32, "area").run_flat(cornell, cornell.emission(), views,
                                                               radiance_refinement=False)
    assert (fine.stats["queue_overflows"] == 0).all()
    assert (fine.stats["triangles_visited"] == coarse.stats["triangles_visited"]).all()
    # More triangles than 192 entries of four could hold (hemisphere_view.comp's R = 64 lists).
    assert fine.stats["triangles_rasterized"].mean() > 192 * 4
