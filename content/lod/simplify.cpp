// meshoptimizer behind simplify_to.
#include "content/lod/simplify.h"

#include <meshoptimizer.h>

namespace nusselt::content {

std::vector<std::array<std::uint32_t, 3>> simplify_to(const std::vector<glm::vec3>& positions,
                                                      const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                                      std::size_t target) {
  if (triangles.size() <= target) return triangles;
  std::vector<unsigned> indices;
  indices.reserve(3 * triangles.size());
  for (const auto& t : triangles) indices.insert(indices.end(), {t[0], t[1], t[2]});
  std::vector<unsigned> out(indices.size());
  const float* xyz = &positions[0].x;
  std::size_t n = meshopt_simplify(out.data(), indices.data(), indices.size(), xyz, positions.size(), sizeof(glm::vec3),
                                   3 * target, 1.0f, 0, nullptr);
  if (n > 3 * target) {
    std::vector<unsigned> sloppy(n);
    n = meshopt_simplifySloppy(sloppy.data(), out.data(), n, xyz, positions.size(), sizeof(glm::vec3), 3 * target, 1.0f,
                               nullptr);
    out.swap(sloppy);
  }
  std::vector<std::array<std::uint32_t, 3>> result;
  result.reserve(n / 3);
  for (std::size_t i = 0; i + 2 < n; i += 3) result.push_back({out[i], out[i + 1], out[i + 2]});
  return result;
}

}  // namespace nusselt::content
