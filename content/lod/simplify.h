// Triangle-count reduction that keeps original vertices (meshoptimizer): the result indexes the
// input's positions, so a simplified level lives on the source's own points.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace nusselt::content {

// At most `target` triangles of `triangles` (indices into `positions`), by edge collapses that
// preserve the surface's appearance; where topology stops the collapses short of the target, a
// second, topology-free pass (meshopt_simplifySloppy) finishes the job.
std::vector<std::array<std::uint32_t, 3>> simplify_to(const std::vector<glm::vec3>& positions,
                                                      const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                                      std::size_t target);

}  // namespace nusselt::content
