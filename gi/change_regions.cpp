// Regions of change detection: from the view hierarchy's clusters down to every triangle of every
// level, then to the points the triangles show and the points those take their lighting from.
#include "gi/change_regions.h"

#include "engine/scene/two_sided_points.h"

namespace nusselt::gi {
namespace {

glm::uvec2 region_bit(std::uint32_t region) {
  return region < 32 ? glm::uvec2(1u << region, 0u) : glm::uvec2(0u, 1u << (region - 32));
}

// Per triangle of the table: its cluster's region bit; kEveryRegion where no cluster holds it.
std::vector<glm::uvec2> triangle_regions(const scene::FlatScene& scene) {
  const scene::ClusterTree& tree = scene.cluster_tree;
  std::vector<glm::uvec2> regions(scene.triangles.size(), kEveryRegion);
  std::vector<std::uint32_t> stack;
  for (std::size_t k = 0; k < tree.nodes.size(); ++k) {
    const gpu::GpuClusterNode& node = tree.nodes[k];
    if (tree.node_instance[k] == scene::ClusterTree::kNoInstance || node.region >= NU_CHANGE_REGIONS) continue;
    for (std::uint32_t t = 0; t < gpu::nu_walk_count(node.count_level); ++t) stack.push_back(node.first + t);
    while (!stack.empty()) {  // the cluster's triangles and everything below them
      const std::uint32_t t = stack.back();
      stack.pop_back();
      regions[t] = region_bit(node.region);
      const gpu::GpuChildRange& c = scene.children[t];
      for (std::uint32_t i = 0; i < c.count; ++i) stack.push_back(c.first + i);
    }
  }
  return regions;
}

}  // namespace

ChangeRegions build_change_regions(const scene::FlatScene& scene, const LightingLod& lod) {
  const std::size_t n = scene.points.size();
  ChangeRegions out;
  if (scene.cluster_tree.empty()) {
    out.shown.assign(n, kEveryRegion);
    out.affects.assign(n, kEveryRegion);
    return out;
  }
  out.shown.assign(n, glm::uvec2(0u));
  const std::vector<glm::uvec2> regions = triangle_regions(scene);
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    const gpu::GpuTriangle& tri = scene.triangles[t];
    for (const std::uint32_t v : {tri.a, tri.b, tri.c}) {
      out.shown[v] |= regions[t];
      // A card's back face shows its corners' backs.
      if (scene.points[v].flags & NU_SIDE_FRONT) out.shown[v + 1] |= regions[t];
    }
  }
  out.affects.assign(n, glm::uvec2(0u));
  for (std::uint32_t x = 0; x < n; ++x) {
    const glm::uvec2 through = out.shown[x] | out.shown[scene::other_side(scene, x)];
    const gpu::GpuPointLod& pl = lod.points[x];
    for (std::uint32_t l = 0; l < pl.level_count; ++l) {
      const gpu::GpuPointSource& s = lod.sources[pl.first_source + l];
      out.affects[s.a] |= through;
      if (!s.direct) out.affects[s.b] |= through, out.affects[s.c] |= through;
    }
  }
  return out;
}

}  // namespace nusselt::gi
