// Cleaning a level (see level_cleaning.h).
#include "content/lod/level_cleaning.h"

#include <algorithm>
#include <set>
#include <utility>

#include <glm/geometric.hpp>

namespace nusselt::content {

Triangles clean(const Triangles& in) {
  Triangles out;
  std::set<std::array<std::uint32_t, 3>> seen;
  for (const auto& t : in) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    std::array<std::uint32_t, 3> key = t;
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second) out.push_back(t);
  }
  return out;
}

void orient(Triangles& triangles, const scene::MeshPoints& points) {
  for (auto& t : triangles) {
    const glm::vec3 a = points.positions[t[0]], b = points.positions[t[1]], c = points.positions[t[2]];
    const glm::vec3 n = points.normals[t[0]] + points.normals[t[1]] + points.normals[t[2]];
    if (glm::dot(glm::cross(b - a, c - a), n) < 0) std::swap(t[1], t[2]);
  }
}

}  // namespace nusselt::content
