// How far a level lies from the source (the LOD builder's error estimation): nearest distances
// between points and triangles, searched among the triangles of nearest centroids (nanoflann),
// one-sided and two-sided. The two-sided one is each level's geometric error, which
// lod::distance_threshold_for turns into its refinement distance (docs/lod.md).
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "content/lod/level_triangles.h"

namespace nusselt::content {

// The largest distance from a query point to the nearest of `triangles`: a Hausdorff-style
// bound from one side.
float one_sided_distance(const std::vector<glm::vec3>& queries, const std::vector<glm::vec3>& p,
                         const Triangles& triangles);
// The mean of those distances over up to 4096 evenly picked query points.
float mean_distance(const std::vector<glm::vec3>& queries, const std::vector<glm::vec3>& p, const Triangles& triangles);
// Two-sided: the source's points to the level, and the level's centroids to the source.
float geometric_error(const std::vector<glm::vec3>& p, const Triangles& level, const Triangles& source);

}  // namespace nusselt::content
