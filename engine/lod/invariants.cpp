// The hierarchy's invariants (see invariants.h).
#include "engine/lod/invariants.h"

#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "shaders/gpu_layout.h"

namespace nusselt::lod {

std::string validate_levels(const std::vector<LodLevel>& levels, std::size_t point_count, std::size_t material_count) {
  const std::size_t n = point_count;
  if (levels.empty()) return "the mesh has no level";
  if (levels.size() > NU_MAX_LOD_LEVELS)
    return fmt::format("{} levels, at most {} are supported", levels.size(), NU_MAX_LOD_LEVELS);
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const LodLevel& level = levels[l];
    if (!std::isfinite(level.distance_threshold) || level.distance_threshold < 0 ||
        !std::isfinite(level.geometric_error) || level.geometric_error < 0 ||
        !std::isfinite(level.lighting_distance) || level.lighting_distance < 0)
      return fmt::format("level {}: distance threshold, geometric error and lighting distance must be finite and >= 0",
                         l);
    for (std::size_t t = 0; t < level.triangles.size(); ++t) {
      const MeshTriangle& tri = level.triangles[t];
      for (std::uint32_t v : tri.v)
        if (v >= n) return fmt::format("level {} triangle {}: point index {} but the mesh has {} points", l, t, v, n);
      if (tri.material >= material_count)
        return fmt::format("level {} triangle {}: material {} but the mesh has {} materials", l, t, tri.material,
                           material_count);
    }
    const bool finest = l + 1 == levels.size();
    if (finest) {
      if (!level.children.empty()) return fmt::format("level {} is the finest but has child ranges", l);
      continue;
    }
    if (level.children.size() != level.triangles.size())
      return fmt::format("level {}: {} child ranges for {} triangles", l, level.children.size(),
                         level.triangles.size());
    const std::size_t next = levels[l + 1].triangles.size();
    std::vector<std::uint32_t> parent(next, 0xffffffffu);
    for (std::size_t t = 0; t < level.children.size(); ++t) {
      const ChildRange& r = level.children[t];
      if (r.count == 0) return fmt::format("level {} triangle {}: empty child range", l, t);
      if (std::uint64_t(r.first) + r.count > next)
        return fmt::format("level {} triangle {}: children [{}, {}) beyond the {} triangles of level {}", l, t, r.first,
                           std::uint64_t(r.first) + r.count, next, l + 1);
      for (std::uint32_t c = r.first; c < r.first + r.count; ++c) {
        if (parent[c] != 0xffffffffu)
          return fmt::format("level {} triangle {} has two parents in level {} ({} and {})", l + 1, c, l, parent[c], t);
        parent[c] = static_cast<std::uint32_t>(t);
      }
    }
    for (std::size_t c = 0; c < next; ++c)
      if (parent[c] == 0xffffffffu) return fmt::format("level {} triangle {} has no parent in level {}", l + 1, c, l);
  }
  return {};
}

}  // namespace nusselt::lod
