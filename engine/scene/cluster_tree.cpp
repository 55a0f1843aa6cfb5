// Building and refitting the view hierarchy (scene/cluster_tree.h).
#include "engine/scene/cluster_tree.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <tuple>

#include <glm/geometric.hpp>
#include <meshoptimizer.h>

#include "engine/scene/flatten.h"

namespace nusselt::scene {
namespace {

// Meshlet limits for meshoptimizer (at most 255 vertices; triangles a multiple of 4).
constexpr std::size_t kMeshletVertices = 128;
// How much the meshlet builder trades cluster size for narrow normal cones, where cones cull.
constexpr float kConeWeight = 0.5f;
constexpr std::uint32_t kNone = ClusterTree::kNoInstance;

// Whether every level of the instance is opaque, one-sided and closed with a consistent
// orientation (each directed edge met once, and its reverse once): a view from outside then never
// sees a back face first, so back-facing nodes can be skipped. Open meshes keep their back faces:
// they are black occluders (a blocker seen from below).
bool back_faces_never_show(const FlatScene& flat, const FlatInstance& inst) {
  for (std::uint32_t l = inst.first_level; l < inst.first_level + inst.level_count; ++l) {
    const gpu::GpuLodLevel& level = flat.levels[l];
    std::vector<std::uint64_t> edges;
    edges.reserve(3 * std::size_t(level.triangle_count));
    for (std::uint32_t t = level.first_triangle; t < level.first_triangle + level.triangle_count; ++t) {
      const gpu::GpuTriangle& tri = flat.triangles[t];
      if (flat.materials[tri.material].kind != NU_MATERIAL_DIFFUSE) return false;
      const std::uint32_t v[3] = {tri.a, tri.b, tri.c};
      for (int k = 0; k < 3; ++k) edges.push_back(std::uint64_t(v[k]) << 32 | v[(k + 1) % 3]);
    }
    std::sort(edges.begin(), edges.end());
    if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
    for (const std::uint64_t e : edges)
      if (!std::binary_search(edges.begin(), edges.end(), (e << 32) | (e >> 32))) return false;
  }
  return inst.level_count > 0;
}

// The coarsest level of `inst`, reordered in place (triangles and their child ranges together)
// into meshoptimizer meshlets; returns the meshlets' triangle counts in order. Meshlet triangles
// are matched back to the level's by their corner indices (meshoptimizer keeps each triangle's
// corner order); any it left out follow at the end.
std::vector<std::uint32_t> reorder_into_meshlets(FlatScene& flat, const FlatInstance& inst, float cone_weight,
                                                 std::size_t cluster_triangles) {
  const gpu::GpuLodLevel& level = flat.levels[inst.first_level];
  const std::uint32_t first = level.first_triangle, count = level.triangle_count;
  if (count == 0) return {};
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * std::size_t(count));
  for (std::uint32_t t = first; t < first + count; ++t) {
    const gpu::GpuTriangle& tri = flat.triangles[t];
    for (const std::uint32_t v : {tri.a, tri.b, tri.c}) indices.push_back(v - inst.first_point);
  }
  const std::size_t max_meshlets = meshopt_buildMeshletsBound(indices.size(), kMeshletVertices, cluster_triangles);
  std::vector<meshopt_Meshlet> meshlets(max_meshlets);
  std::vector<unsigned> meshlet_vertices(max_meshlets * kMeshletVertices);
  std::vector<unsigned char> meshlet_triangles(max_meshlets * cluster_triangles * 3);
  meshlets.resize(meshopt_buildMeshlets(meshlets.data(), meshlet_vertices.data(), meshlet_triangles.data(),
                                        indices.data(), indices.size(), &flat.points[inst.first_point].position.x,
                                        inst.point_count, sizeof(gpu::GpuPoint), kMeshletVertices,
                                        cluster_triangles, cone_weight));

  // The level's triangles sorted by corners, to find each meshlet triangle's original index.
  struct Keyed {
    std::uint32_t a, b, c, index;
    bool operator<(const Keyed& o) const { return std::tie(a, b, c, index) < std::tie(o.a, o.b, o.c, o.index); }
  };
  std::vector<Keyed> keyed(count);
  for (std::uint32_t t = 0; t < count; ++t) keyed[t] = {indices[3 * t], indices[3 * t + 1], indices[3 * t + 2], t};
  std::sort(keyed.begin(), keyed.end());
  std::vector<bool> taken(count, false);
  std::vector<std::uint32_t> order, sizes;
  order.reserve(count);
  for (const meshopt_Meshlet& m : meshlets) {
    std::uint32_t size = 0;
    for (std::uint32_t k = 0; k < m.triangle_count; ++k) {
      const unsigned char* local = &meshlet_triangles[m.triangle_offset + 3 * k];
      const Keyed key{meshlet_vertices[m.vertex_offset + local[0]], meshlet_vertices[m.vertex_offset + local[1]],
                      meshlet_vertices[m.vertex_offset + local[2]], 0};
      for (auto it = std::lower_bound(keyed.begin(), keyed.end(), key);
           it != keyed.end() && it->a == key.a && it->b == key.b && it->c == key.c; ++it)
        if (!taken[it->index]) {
          taken[it->index] = true;
          order.push_back(it->index);
          ++size;
          break;
        }
    }
    if (size > 0) sizes.push_back(size);
  }
  const std::size_t matched = order.size();
  for (std::uint32_t t = 0; t < count; ++t)
    if (!taken[t]) order.push_back(t);
  for (std::size_t done = matched; done < order.size(); done += cluster_triangles)
    sizes.push_back(static_cast<std::uint32_t>(std::min<std::size_t>(cluster_triangles, order.size() - done)));

  std::vector<gpu::GpuTriangle> triangles(count);
  std::vector<gpu::GpuChildRange> children(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    triangles[t] = flat.triangles[first + order[t]];
    children[t] = flat.children[first + order[t]];
  }
  std::copy(triangles.begin(), triangles.end(), flat.triangles.begin() + first);
  std::copy(children.begin(), children.end(), flat.children.begin() + first);
  return sizes;
}

// A node under construction: a cluster (`cluster` >= 0) or an inner node over `kids`.
struct Proto {
  int cluster = -1;
  std::vector<Proto> kids;
};

// Builds a subtree of exactly `depth` node levels over `items` (cluster indices, at most
// FANOUT^depth): sorted along the longest axis of their centres and cut into FANOUT runs of
// equal size, recursively; a run of one cluster above the last level becomes a chain.
Proto build_subtree(std::vector<int> items, std::uint32_t depth, const std::vector<glm::vec3>& centres) {
  Proto p;
  if (depth == 1) {
    if (items.size() != 1) throw std::logic_error("cluster tree: a leaf must hold exactly one cluster");
    p.cluster = items[0];
    return p;
  }
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (int i : items) lo = glm::min(lo, centres[i]), hi = glm::max(hi, centres[i]);
  const glm::vec3 extent = hi - lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  std::stable_sort(items.begin(), items.end(), [&](int a, int b) { return centres[a][axis] < centres[b][axis]; });
  const std::size_t run = (items.size() + NU_CLUSTER_TREE_FANOUT - 1) / NU_CLUSTER_TREE_FANOUT;
  for (std::size_t b = 0; b < items.size(); b += run)
    p.kids.push_back(build_subtree(std::vector<int>(items.begin() + b, items.begin() + std::min(items.size(), b + run)),
                                   depth - 1, centres));
  return p;
}

// Levels of nodes needed for `n` clusters below one root entry of at most FANOUT top nodes.
std::uint32_t depth_for(std::size_t n) {
  std::uint32_t depth = 1;
  for (std::size_t reach = NU_CLUSTER_TREE_FANOUT; reach < n; reach *= NU_CLUSTER_TREE_FANOUT) ++depth;
  return depth;
}

// Bounds of one cluster: everything below its triangles, every level.
void bound_cluster(const FlatScene& flat, gpu::GpuClusterNode& node, bool cone) {
  std::vector<std::uint32_t> stack;
  for (std::uint32_t k = 0; k < gpu::nu_walk_count(node.count_level); ++k) stack.push_back(node.first + k);
  std::vector<std::uint32_t> subtree;
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  while (!stack.empty()) {
    const std::uint32_t t = stack.back();
    stack.pop_back();
    subtree.push_back(t);
    const gpu::GpuTriangle& tri = flat.triangles[t];
    for (const std::uint32_t v : {tri.a, tri.b, tri.c})
      lo = glm::min(lo, flat.points[v].position), hi = glm::max(hi, flat.points[v].position);
    const gpu::GpuChildRange& c = flat.children[t];
    for (std::uint32_t k = 0; k < c.count; ++k) stack.push_back(c.first + k);
  }
  const glm::vec3 centre = 0.5f * (lo + hi);
  float radius = 0.0f;
  glm::vec3 normal_sum(0.0f);
  for (const std::uint32_t t : subtree) {
    const gpu::GpuTriangle& tri = flat.triangles[t];
    const glm::vec3 a = flat.points[tri.a].position, b = flat.points[tri.b].position, c = flat.points[tri.c].position;
    radius = std::max({radius, glm::length(a - centre), glm::length(b - centre), glm::length(c - centre)});
    normal_sum += glm::cross(b - a, c - a);
  }
  node.centre = centre;
  // Rounding of the lengths above is far below this margin.
  node.radius = radius * (1.0f + 1e-5f) + 1e-6f * glm::length(centre);
  node.cone_axis = glm::vec3(0.0f, 0.0f, 1.0f);
  node.cone_cos = -1.0f;
  const float sum_length = glm::length(normal_sum);
  if (!cone || !(sum_length > 0.0f) || !std::isfinite(sum_length)) return;
  const glm::vec3 axis = normal_sum / sum_length;
  float cos_min = 1.0f;
  for (const std::uint32_t t : subtree) {
    const gpu::GpuTriangle& tri = flat.triangles[t];
    const glm::vec3 a = flat.points[tri.a].position, b = flat.points[tri.b].position, c = flat.points[tri.c].position;
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    if (length > 0.0f) cos_min = std::min(cos_min, glm::dot(axis, n) / length);
  }
  node.cone_axis = axis;
  // Widened by a little against rounding; a cone of 85 degrees or more culls too little to keep.
  node.cone_cos = cos_min - 1e-4f > 0.09f ? cos_min - 1e-4f : -1.0f;
}

// Bounds of an inner node from its children's.
void bound_inner(gpu::GpuClusterNode& node, const std::vector<gpu::GpuClusterNode>& nodes) {
  const std::uint32_t first = node.first, count = gpu::nu_walk_count(node.count_level);
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  glm::vec3 axis_sum(0.0f);
  bool cone = true;
  node.triangles = 0;
  for (std::uint32_t k = first; k < first + count; ++k) {
    lo = glm::min(lo, nodes[k].centre - nodes[k].radius), hi = glm::max(hi, nodes[k].centre + nodes[k].radius);
    cone = cone && nodes[k].cone_cos > 0.0f;
    axis_sum += nodes[k].cone_axis * float(nodes[k].triangles);
    node.triangles += nodes[k].triangles;
  }
  node.centre = 0.5f * (lo + hi);
  float radius = 0.0f;
  for (std::uint32_t k = first; k < first + count; ++k)
    radius = std::max(radius, glm::length(nodes[k].centre - node.centre) + nodes[k].radius);
  node.radius = radius * (1.0f + 1e-5f);
  node.cone_axis = glm::vec3(0.0f, 0.0f, 1.0f);
  node.cone_cos = -1.0f;
  const float sum_length = glm::length(axis_sum);
  if (!cone || !(sum_length > 0.0f)) return;
  const glm::vec3 axis = axis_sum / sum_length;
  // The widest child cone seen from the new axis: angle to its axis plus its own half-angle.
  float half_angle = 0.0f;
  for (std::uint32_t k = first; k < first + count; ++k)
    half_angle = std::max(half_angle, std::acos(std::clamp(glm::dot(axis, nodes[k].cone_axis), -1.0f, 1.0f)) +
                                          std::acos(nodes[k].cone_cos));
  node.cone_axis = axis;
  const float c = std::cos(half_angle) - 1e-4f;
  node.cone_cos = c > 0.09f ? c : -1.0f;
}

// The regions of change detection: starting from the top nodes, the node with the most
// triangles below it is replaced by its children while the regions stay within
// NU_CHANGE_REGIONS (ties: the first node), so that regions are subtrees of about equal weight;
// each node of a region's subtree gets its number, the nodes above get NU_NO_REGION.
void assign_change_regions(ClusterTree& tree) {
  std::vector<std::uint32_t> frontier;
  for (const glm::uvec2& root : tree.roots)
    for (std::uint32_t k = 0; k < gpu::nu_walk_count(root.y); ++k) frontier.push_back(root.x + k);
  for (;;) {
    std::size_t widest = frontier.size();
    for (std::size_t i = 0; i < frontier.size(); ++i) {
      const gpu::GpuClusterNode& node = tree.nodes[frontier[i]];
      const bool inner = gpu::nu_walk_level(node.count_level) == NU_NODE_LEVEL;
      if (!inner || frontier.size() - 1 + gpu::nu_walk_count(node.count_level) > NU_CHANGE_REGIONS) continue;
      if (widest == frontier.size() || node.triangles > tree.nodes[frontier[widest]].triangles) widest = i;
    }
    if (widest == frontier.size()) break;
    const gpu::GpuClusterNode node = tree.nodes[frontier[widest]];
    frontier.erase(frontier.begin() + std::ptrdiff_t(widest));
    for (std::uint32_t k = 0; k < gpu::nu_walk_count(node.count_level); ++k) frontier.push_back(node.first + k);
  }
  std::sort(frontier.begin(), frontier.end());
  for (gpu::GpuClusterNode& node : tree.nodes) node.region = NU_NO_REGION;
  for (std::size_t r = 0; r < frontier.size(); ++r) tree.nodes[frontier[r]].region = static_cast<std::uint32_t>(r);
  // Breadth first: a node's children come after it.
  for (const gpu::GpuClusterNode& node : tree.nodes)
    if (node.region != NU_NO_REGION && gpu::nu_walk_level(node.count_level) == NU_NODE_LEVEL)
      for (std::uint32_t k = 0; k < gpu::nu_walk_count(node.count_level); ++k) tree.nodes[node.first + k].region = node.region;
}

}  // namespace

bool holds_see_through(const FlatScene& flat, const FlatInstance& inst) {
  for (std::uint32_t l = inst.first_level; l < inst.first_level + inst.level_count; ++l)
    for (std::uint32_t t = flat.levels[l].first_triangle; t < flat.levels[l].first_triangle + flat.levels[l].triangle_count; ++t)
      if (flat.materials[flat.triangles[t].material].kind >= NU_MATERIAL_TRANSPARENT) return true;
  return false;
}

ClusterTree build_cluster_tree(FlatScene& flat) {
  ClusterTree tree;
  std::vector<std::uint32_t> meshed;  // instances with triangles
  for (std::uint32_t i = 0; i < flat.instances.size(); ++i)
    if (flat.instances[i].level_count > 0 && flat.levels[flat.instances[i].first_level].triangle_count > 0)
      meshed.push_back(i);
  if (meshed.empty() || meshed.size() > NU_MAX_CLUSTERS) return tree;

  // Meshlets per instance, then the smallest merge factor (consecutive meshlets per cluster) that
  // keeps the scene within NU_MAX_CLUSTERS.
  std::vector<std::vector<std::uint32_t>> meshlets(flat.instances.size());
  std::vector<bool> cone(flat.instances.size(), false), see_through(flat.instances.size(), false);
  std::size_t total = 0;
  for (const std::uint32_t i : meshed) {
    cone[i] = back_faces_never_show(flat, flat.instances[i]);
    see_through[i] = holds_see_through(flat, flat.instances[i]);
    meshlets[i] = cone[i] ? reorder_into_meshlets(flat, flat.instances[i], kConeWeight, NU_CONE_CLUSTER_TRIANGLES)
                          : reorder_into_meshlets(flat, flat.instances[i], 0.0f, NU_CLUSTER_TRIANGLES);
    total += meshlets[i].size();
  }
  std::size_t merge = std::max<std::size_t>(1, (total + NU_MAX_CLUSTERS - 1) / NU_MAX_CLUSTERS);
  auto clusters_with = [&](std::size_t m) {
    std::size_t n = 0;
    for (const std::uint32_t i : meshed) n += (meshlets[i].size() + m - 1) / m;
    return n;
  };
  while (clusters_with(merge) > NU_MAX_CLUSTERS) ++merge;

  // The clusters, as nodes of their own (bounds below), and their groups.
  std::vector<gpu::GpuClusterNode> clusters;
  std::vector<std::uint32_t> cluster_instance;
  std::vector<int> groups[2];  // see-through, opaque
  for (const std::uint32_t i : meshed) {
    const gpu::GpuLodLevel& level = flat.levels[flat.instances[i].first_level];
    std::uint32_t first = level.first_triangle;
    for (std::size_t m = 0; m < meshlets[i].size(); m += merge) {
      std::uint32_t count = 0;
      for (std::size_t k = m; k < std::min(meshlets[i].size(), m + merge); ++k) count += meshlets[i][k];
      if (count > NU_WALK_MAX_COUNT) return ClusterTree{};
      gpu::GpuClusterNode node{};
      node.first = first;
      node.count_level = gpu::nu_walk_entry(0, count, flat.instances[i].first_level).y;
      node.triangles = count;
      bound_cluster(flat, node, cone[i]);
      groups[see_through[i] ? 0 : 1].push_back(static_cast<int>(clusters.size()));
      clusters.push_back(node);
      cluster_instance.push_back(i);
      first += count;
    }
  }
  std::vector<glm::vec3> centres;
  for (const gpu::GpuClusterNode& c : clusters) centres.push_back(c.centre);

  // Both groups get the same depth, so that every walk round holds only nodes until the clusters.
  // One root entry per group covers its top nodes (at most FANOUT of them).
  tree.depth = std::max(depth_for(groups[0].size()), depth_for(groups[1].size()));
  std::deque<std::pair<const Proto*, std::uint32_t>> queue;
  std::vector<Proto> tops;
  tops.reserve(2);
  for (int g = 0; g < 2; ++g) {
    if (groups[g].empty()) continue;
    tops.push_back(build_subtree(groups[g], tree.depth + 1, centres));
  }
  for (std::size_t g = 0; g < tops.size(); ++g) {
    // The top proto stands for the group's root entry: its kids are the top nodes.
    const std::uint32_t first = static_cast<std::uint32_t>(tree.nodes.size());
    for (const Proto& k : tops[g].kids) {
      queue.emplace_back(&k, static_cast<std::uint32_t>(tree.nodes.size()));
      tree.nodes.emplace_back();
      tree.node_instance.push_back(kNone);
    }
    tree.roots.push_back(gpu::nu_walk_entry(first, static_cast<std::uint32_t>(tops[g].kids.size()), NU_NODE_LEVEL));
  }
  tree.see_through_roots = groups[0].empty() ? 0u : 1u;
  while (!queue.empty()) {
    const auto [proto, index] = queue.front();
    queue.pop_front();
    if (proto->cluster >= 0) {
      tree.nodes[index] = clusters[proto->cluster];
      tree.node_instance[index] = cluster_instance[proto->cluster];
      ++tree.clusters;
      continue;
    }
    const std::uint32_t first = static_cast<std::uint32_t>(tree.nodes.size());
    for (const Proto& k : proto->kids) {
      queue.emplace_back(&k, static_cast<std::uint32_t>(tree.nodes.size()));
      tree.nodes.emplace_back();
      tree.node_instance.push_back(kNone);
    }
    tree.nodes[index].first = first;
    tree.nodes[index].count_level = gpu::nu_walk_entry(0, static_cast<std::uint32_t>(proto->kids.size()), NU_NODE_LEVEL).y;
  }
  tree.instance_cone.assign(cone.begin(), cone.end());
  refit_cluster_tree(flat, tree);
  assign_change_regions(tree);
  return tree;
}

void refit_cluster_tree(const FlatScene& flat, ClusterTree& tree, std::uint32_t instance) {
  for (std::size_t k = tree.nodes.size(); k-- > 0;) {
    gpu::GpuClusterNode& node = tree.nodes[k];
    if (tree.node_instance[k] == kNone)
      bound_inner(node, tree.nodes);
    else if (instance == kNone || tree.node_instance[k] == instance)
      bound_cluster(flat, node, tree.instance_cone[tree.node_instance[k]] != 0);
  }
}

}  // namespace nusselt::scene
