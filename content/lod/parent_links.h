// The LOD builder's linking rule: each triangle of a finer level gets the coarser triangle whose
// centroid is nearest as its parent, and a parent left without children takes the nearest child
// of a parent that has several. lod::link_by_parent then makes each parent's children contiguous
// (docs/lod.md).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "content/lod/level_triangles.h"

namespace nusselt::content {

// Parents of `children` among `parents` (nearest centroid), every parent given at least one.
// Throws std::logic_error if the finer level has fewer triangles than the coarser one.
std::vector<std::uint32_t> assign_parents(const std::vector<glm::vec3>& p, const Triangles& parents,
                                          const Triangles& children);

}  // namespace nusselt::content
