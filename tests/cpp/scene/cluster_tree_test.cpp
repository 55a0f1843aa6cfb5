// The view hierarchy (scene/cluster_tree.h): every coarsest triangle in exactly one cluster, the
// reorder keeps every level's triangles and links, bounds and cones hold for everything below
// each node, cones only where back faces never show, and refitting follows moved points.
#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "engine/scene/builtin_scenes.h"
#include "engine/scene/cluster_tree.h"
#include "engine/scene/flatten.h"

namespace nusselt::scene {
namespace {

// The triangles below `first .. first + count` of one level, every level down.
std::vector<std::uint32_t> below(const FlatScene& flat, std::uint32_t first, std::uint32_t count) {
  std::vector<std::uint32_t> out, stack;
  for (std::uint32_t k = 0; k < count; ++k) stack.push_back(first + k);
  while (!stack.empty()) {
    const std::uint32_t t = stack.back();
    stack.pop_back();
    out.push_back(t);
    for (std::uint32_t k = 0; k < flat.children[t].count; ++k) stack.push_back(flat.children[t].first + k);
  }
  return out;
}

// The clusters under a root entry, with their depth.
void clusters_below(const ClusterTree& tree, glm::uvec2 entry, std::uint32_t depth,
                    std::vector<std::pair<std::uint32_t, std::uint32_t>>& out) {
  for (std::uint32_t k = 0; k < (entry.y >> 16); ++k) {
    const std::uint32_t n = entry.x + k;
    const gpu::GpuClusterNode& node = tree.nodes[n];
    if ((node.count_level & 0xffffu) == NU_NODE_LEVEL)
      clusters_below(tree, {node.first, node.count_level}, depth + 1, out);
    else
      out.emplace_back(n, depth);
  }
}

void expect_bounds_hold(const FlatScene& flat, const ClusterTree& tree) {
  for (std::size_t n = 0; n < tree.nodes.size(); ++n) {
    const gpu::GpuClusterNode& node = tree.nodes[n];
    std::vector<std::uint32_t> triangles;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> clusters;
    if ((node.count_level & 0xffffu) == NU_NODE_LEVEL)
      clusters_below(tree, {node.first, node.count_level}, 0, clusters);
    else
      clusters.emplace_back(static_cast<std::uint32_t>(n), 0);
    for (const auto& [c, depth] : clusters) {
      const std::vector<std::uint32_t> t = below(flat, tree.nodes[c].first, tree.nodes[c].count_level >> 16);
      triangles.insert(triangles.end(), t.begin(), t.end());
    }
    for (const std::uint32_t t : triangles) {
      const gpu::GpuTriangle& tri = flat.triangles[t];
      const glm::vec3 p[3] = {flat.points[tri.a].position, flat.points[tri.b].position, flat.points[tri.c].position};
      for (const glm::vec3& q : p) EXPECT_LE(glm::length(q - node.centre), node.radius) << "node " << n;
      const glm::vec3 normal = glm::cross(p[1] - p[0], p[2] - p[0]);
      if (node.cone_cos > 0 && glm::length(normal) > 0) {
        EXPECT_GE(glm::dot(glm::normalize(normal), node.cone_axis), node.cone_cos - 1e-5f) << "node " << n;
      }
    }
  }
}

TEST(ClusterTree, EveryCoarsestTriangleIsInOneClusterAtOneDepth) {
  const FlatScene flat = flatten(make_builtin_scene("valley"));
  const ClusterTree& tree = flat.cluster_tree;
  ASSERT_FALSE(tree.empty());
  EXPECT_LE(tree.clusters, NU_MAX_CLUSTERS);
  ASSERT_EQ(tree.roots.size(), 2u);  // the clouds and the atmosphere, then the rest
  EXPECT_EQ(tree.see_through_roots, 1u);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> clusters;
  for (const glm::uvec2& r : tree.roots) {
    EXPECT_EQ(r.y & 0xffffu, NU_NODE_LEVEL);
    EXPECT_LE(r.y >> 16, NU_CLUSTER_TREE_FANOUT);
    clusters_below(tree, r, 1, clusters);
  }
  EXPECT_EQ(clusters.size(), tree.clusters);
  std::vector<int> covered(flat.triangles.size(), 0);
  for (const auto& [c, depth] : clusters) {
    EXPECT_EQ(depth, tree.depth) << "cluster " << c;
    const gpu::GpuClusterNode& node = tree.nodes[c];
    const std::uint32_t level = node.count_level & 0xffffu;
    const FlatInstance& inst = flat.instances[tree.node_instance[c]];
    EXPECT_EQ(level, inst.first_level);
    EXPECT_GE(node.first, flat.levels[level].first_triangle);
    EXPECT_LE(node.first + (node.count_level >> 16), flat.levels[level].first_triangle + flat.levels[level].triangle_count);
    for (std::uint32_t k = 0; k < (node.count_level >> 16); ++k) ++covered[node.first + k];
  }
  for (const FlatInstance& inst : flat.instances) {
    const gpu::GpuLodLevel& l = flat.levels[inst.first_level];
    for (std::uint32_t t = l.first_triangle; t < l.first_triangle + l.triangle_count; ++t)
      EXPECT_EQ(covered[t], 1) << inst.name << " triangle " << t;
  }
}

// Reordering the coarsest levels keeps every triangle and every subtree: each coarsest triangle's
// subtree, as corner triples, is one of the mesh's own (the valley's meshes sit untransformed).
TEST(ClusterTree, ReorderKeepsTrianglesAndLinks) {
  const Scene s = make_builtin_scene("valley");
  const FlatScene flat = flatten(s);
  using Corners = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const Mesh& mesh = *s.meshes[*s.nodes[i].mesh].mesh;
    const FlatInstance& inst = flat.instances[i];
    std::multiset<std::vector<Corners>> from_mesh, from_flat;
    // Mesh point v is the instance's v-th point not counting the backs of two-sided ones.
    std::vector<std::uint32_t> flat_of;
    for (std::uint32_t p = inst.first_point; p < inst.first_point + inst.point_count; ++p)
      if ((flat.points[p].flags & NU_SIDE_BACK) == 0u) flat_of.push_back(p);
    ASSERT_EQ(flat_of.size(), mesh.points.size()) << inst.name;
    for (std::uint32_t t = 0; t < mesh.levels[0].triangles.size(); ++t) {
      std::vector<Corners> keys;
      std::vector<std::pair<std::size_t, std::uint32_t>> stack{{0, t}};
      while (!stack.empty()) {
        const auto [l, k] = stack.back();
        stack.pop_back();
        const MeshTriangle& tri = mesh.levels[l].triangles[k];
        keys.emplace_back(flat_of[tri.v[0]], flat_of[tri.v[1]], flat_of[tri.v[2]]);
        if (l + 1 < mesh.levels.size())
          for (std::uint32_t c = 0; c < mesh.levels[l].children[k].count; ++c)
            stack.emplace_back(l + 1, mesh.levels[l].children[k].first + c);
      }
      std::sort(keys.begin(), keys.end());
      from_mesh.insert(keys);
    }
    const gpu::GpuLodLevel& l = flat.levels[inst.first_level];
    for (std::uint32_t t = l.first_triangle; t < l.first_triangle + l.triangle_count; ++t) {
      std::vector<Corners> keys;
      for (const std::uint32_t d : below(flat, t, 1))
        keys.emplace_back(flat.triangles[d].a, flat.triangles[d].b, flat.triangles[d].c);
      std::sort(keys.begin(), keys.end());
      from_flat.insert(keys);
    }
    EXPECT_EQ(from_mesh, from_flat) << inst.name;
  }
}

TEST(ClusterTree, BoundsAndConesHoldForEverythingBelow) {
  const FlatScene flat = flatten(make_builtin_scene("valley"));
  expect_bounds_hold(flat, flat.cluster_tree);
  // The sun (a closed opaque sphere) gets cones; the open terrain, the two-sided cards and the
  // see-through volumes do not.
  bool sun_cone = false;
  for (std::size_t n = 0; n < flat.cluster_tree.nodes.size(); ++n) {
    const std::uint32_t i = flat.cluster_tree.node_instance[n];
    if (i == ClusterTree::kNoInstance) continue;
    if (flat.instances[i].name == "sun") sun_cone = sun_cone || flat.cluster_tree.nodes[n].cone_cos > 0;
    else EXPECT_LE(flat.cluster_tree.nodes[n].cone_cos, 0.0f) << flat.instances[i].name;
  }
  EXPECT_TRUE(sun_cone);
}

// After the sun moves, refitting its clusters (and every inner node) bounds it again, and gives
// what refitting every node does.
TEST(ClusterTree, RefitFollowsMovedPoints) {
  const Scene s = make_builtin_scene("valley");
  FlatScene flat = flatten(s, 0.0);
  const FlatInstance* sun = find_instance(flat, "sun");
  const std::vector<gpu::GpuPoint> moved = sun_points(flat, s.suns[0], 150.0);
  std::copy(moved.begin(), moved.end(), flat.points.begin() + sun->first_point);
  ClusterTree whole = flat.cluster_tree;
  refit_cluster_tree(flat, flat.cluster_tree, static_cast<std::uint32_t>(sun - flat.instances.data()));
  expect_bounds_hold(flat, flat.cluster_tree);
  refit_cluster_tree(flat, whole);
  ASSERT_EQ(whole.nodes.size(), flat.cluster_tree.nodes.size());
  for (std::size_t n = 0; n < whole.nodes.size(); ++n) {
    EXPECT_EQ(whole.nodes[n].centre, flat.cluster_tree.nodes[n].centre) << n;
    EXPECT_EQ(whole.nodes[n].radius, flat.cluster_tree.nodes[n].radius) << n;
    EXPECT_EQ(whole.nodes[n].cone_cos, flat.cluster_tree.nodes[n].cone_cos) << n;
  }
}

TEST(ClusterTree, ScenesWithTooManyInstancesWalkOneRootPerInstance) {
  Scene s;
  s.materials = {Material{}};
  s.materials[0].id = "m";
  const std::size_t quad = s.add_generated_mesh("q", "quad", ParamSet{{"material", std::string("m")}});
  for (std::uint32_t i = 0; i <= NU_MAX_CLUSTERS; ++i) s.add_instance(quad).transform.translation = glm::vec3(float(i), 0, 0);
  EXPECT_TRUE(flatten(s).cluster_tree.empty());
  s.nodes.pop_back();
  EXPECT_FALSE(flatten(s).cluster_tree.empty());
}

}  // namespace
}  // namespace nusselt::scene
