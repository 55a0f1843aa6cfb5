// The LOD builder's working form of a level: corner triangles into the source's point table,
// without materials (they are put back when the levels are linked, lod_builder.cpp).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace nusselt::content {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

// Candidates (by centroid) searched for the nearest triangle to a point.
inline constexpr std::size_t kCandidates = 16;

inline glm::vec3 centroid(const std::vector<glm::vec3>& p, const std::array<std::uint32_t, 3>& t) {
  return (p[t[0]] + p[t[1]] + p[t[2]]) / 3.0f;
}

}  // namespace nusselt::content
