// Regional change detection (issue: a change in one corner of the world relights that corner):
// which views see a change of a point's light. The view hierarchy is cut into at most
// NU_CHANGE_REGIONS regions (GpuClusterNode.region, scene/cluster_tree.h); every view reports the
// regions it walked into, that is, did not cull below its horizon or facing away
// (GpuViewStats.regions_seen), and the update scheduler (gi/update_scheduler.h) wakes a point when
// its irradiance changed in a region its last view walked into.
// A point's irradiance E reaches views through the radiance of every point that takes its
// lighting from it (its lighting-LOD sources, gi/lighting_lod.h): that point's own, and a card
// side's other side, which lets some of it through; views see a point's radiance where its
// triangles are, a card's back through its front's triangles' back faces.
#pragma once
#include <vector>

#include <glm/vec2.hpp>

#include "gi/lighting_lod.h"
#include "engine/scene/flatten.h"

namespace nusselt::gi {

struct ChangeRegions {
  // Per point, a bit per region (x: regions 0-31, y: 32-63): the regions of the triangles whose
  // shading reads its radiance (what moving or relighting the point itself changes)...
  std::vector<glm::uvec2> shown;
  // ... and the regions whose views see a change of its irradiance (GpuPointState.affects).
  std::vector<glm::uvec2> affects;
};

// All bits: a scene without a view hierarchy has no regions, every view may see every point.
inline constexpr glm::uvec2 kEveryRegion{0xffffffffu, 0xffffffffu};

ChangeRegions build_change_regions(const scene::FlatScene& scene, const LightingLod& lod);

}  // namespace nusselt::gi
