// The error-to-distance rule and the measured geometric error (see refinement.h).
#include "engine/lod/refinement.h"

#include <algorithm>
#include <utility>

#include <glm/vec3.hpp>

#include "engine/lod/closest_point.h"

namespace nusselt::lod {

float distance_threshold_for(float geometric_error) { return 16.0f * geometric_error; }

float lighting_distance_of(const LodLevel& level) {
  return level.lighting_distance > 0 ? std::min(level.lighting_distance, level.distance_threshold)
                                     : level.distance_threshold;
}

void measure_level_errors(const std::vector<glm::vec3>& positions, std::vector<LodLevel>& levels) {
  const std::size_t finest = levels.size() - 1;
  auto position = [&](std::uint32_t v) { return glm::dvec3(positions[v]); };
  for (std::size_t l = 0; l < finest; ++l) {
    double error = 0;
    LodLevel& level = levels[l];
    for (std::size_t t = 0; t < level.triangles.size(); ++t) {
      const MeshTriangle& tri = level.triangles[t];
      const glm::dvec3 a = position(tri.v[0]), b = position(tri.v[1]), c = position(tri.v[2]);
      // Every finest triangle below t.
      std::vector<std::pair<std::size_t, std::uint32_t>> stack{{l, static_cast<std::uint32_t>(t)}};
      while (!stack.empty()) {
        const auto [k, u] = stack.back();
        stack.pop_back();
        if (k == finest) {
          for (const std::uint32_t v : levels[finest].triangles[u].v)
            error = std::max(error, point_triangle_distance(position(v), a, b, c));
          continue;
        }
        const ChildRange r = levels[k].children[u];
        for (std::uint32_t child = r.first; child < r.first + r.count; ++child) stack.emplace_back(k + 1, child);
      }
    }
    level.geometric_error = float(error);
    level.distance_threshold = distance_threshold_for(level.geometric_error);
  }
  levels[finest].geometric_error = 0;
  levels[finest].distance_threshold = 0;
}

}  // namespace nusselt::lod
