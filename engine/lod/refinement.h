// The rule that turns a level's geometric error into the distance where a view refines it, and the
// measurement of that error for levels that are linked but have no closed form (docs/lod.md). The
// content tool's builder, the generators and the flattener (for the kernel and the scheduler)
// all read it from here.
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "engine/lod/lod_level.h"

namespace nusselt::lod {

// The distance below which a level with this geometric error must be refined: where the error
// would subtend more than about one pixel of a 32 x 32 view. A pixel near the view's zenith
// spans 2/32 of the unit disk, about 1/16 rad, so the threshold is 16 times the error.
float distance_threshold_for(float geometric_error);
// Metres: where the lighting moves to a level finer than `level` (LodLevel::lighting_distance
// where it is set, at most the distance_threshold; else the distance_threshold).
float lighting_distance_of(const LodLevel& level);

// Sets the geometric error of every level above the finest, the largest distance of a finest-level
// point below one of its triangles (through the child ranges) from that triangle, an upper bound on
// the finest surface's distance from the level, and its distance threshold from it; the finest
// level gets 0 and 0. For generators whose levels are linked but whose error has no closed form.
void measure_level_errors(const std::vector<glm::vec3>& positions, std::vector<LodLevel>& levels);

}  // namespace nusselt::lod
