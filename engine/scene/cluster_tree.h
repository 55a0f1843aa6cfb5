// The view hierarchy: a tree over clusters of every instance's coarsest LOD level, with the
// bounding sphere and normal cone of everything below each node (every finer level included), so
// that a hemisphere view walks it from one or two roots instead of one root range per instance and
// skips whole nodes that lie below its horizon or face away from it
// (shaders/gi/hemisphere_view.comp). Flattening builds it (scene/flatten.h): it first reorders each
// instance's coarsest level into meshoptimizer meshlets, so that a cluster is a contiguous range
// of triangles; finer levels keep their order (their parents' child ranges point into them).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "shaders/gpu_layout.h"

namespace nusselt::scene {

struct FlatScene;
struct FlatInstance;

struct ClusterTree {
  // Breadth first: the children of a node are contiguous and come after it. Every cluster sits at
  // the same depth, so a walk meets only nodes until it reaches the clusters' triangles.
  std::vector<gpu::GpuClusterNode> nodes;
  std::vector<std::uint32_t> node_instance;  // per node: the instance of a cluster, kNoInstance for inner nodes
  // Walk entries (first node, count << 16 | NU_NODE_LEVEL): the see-through group's top nodes
  // (instances that hold transparent, cloud or atmosphere materials) first, then the opaque group's.
  std::vector<glm::uvec2> roots;
  std::uint32_t see_through_roots = 0;  // how many of `roots` are the see-through group's (0 or 1)
  std::uint32_t clusters = 0;
  std::uint32_t depth = 0;  // levels of nodes, clusters included
  // Per instance: 1 where back faces never show (closed, opaque, one-sided), so its clusters
  // carry normal cones.
  std::vector<std::uint8_t> instance_cone;

  static constexpr std::uint32_t kNoInstance = 0xffffffffu;
  bool empty() const { return nodes.empty(); }
};

// Whether any level of the instance holds a transparent, cloud or atmosphere material: such
// instances form the walk's first group, the only one the kernel's see-through passes walk.
bool holds_see_through(const FlatScene& flat, const FlatInstance& inst);

// A tree's nodes also say which region of change detection they lie in (GpuClusterNode.region):
// at most NU_CHANGE_REGIONS subtrees of about equal triangle counts. A view reports the regions
// it walked into, and the update scheduler relights a point when a region its last view walked
// into changed (gi/change_regions.h).

// Reorders the coarsest level of every instance of `flat` into clusters (of about
// NU_CLUSTER_TRIANGLES triangles; consecutive meshlets merged so that the scene has at most
// NU_MAX_CLUSTERS) and returns the tree over them with its bounds. Empty when the scene has more
// instances than NU_MAX_CLUSTERS or a cluster would pass 65535 triangles: views then walk one
// root range per instance, without culling.
ClusterTree build_cluster_tree(FlatScene& flat);

// Recomputes the bounds of the clusters of instance `instance` (all when kNoInstance), then of
// every inner node, from `flat`'s points: after an instance's points moved (a sun on its orbit).
void refit_cluster_tree(const FlatScene& flat, ClusterTree& tree, std::uint32_t instance = ClusterTree::kNoInstance);

}  // namespace nusselt::scene
