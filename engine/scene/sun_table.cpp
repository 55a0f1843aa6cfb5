// The suns' table and the triangles' bounds for the sun pass.
#include "engine/scene/sun_table.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace nusselt::scene {

std::vector<gpu::GpuSun> sun_table(const FlatScene& flat, double time) {
  if (flat.suns.size() > NU_MAX_SUNS)
    throw SceneError(fmt::format("{} suns: the sun pass lights at most {}", flat.suns.size(), NU_MAX_SUNS));
  std::vector<gpu::GpuSun> out;
  for (const Sun& sun : flat.suns) {
    const auto id = std::find(flat.material_ids.begin(), flat.material_ids.end(), sun.material_id());
    if (id == flat.material_ids.end())
      throw SceneError(fmt::format("the flat scene has no material '{}' for its sun", sun.material_id()));
    gpu::GpuSun g{};
    g.position = sun.centre + float(sun.distance) * sun.direction_at(time);
    g.radius = float(sun.radius());
    g.radiance = sun.radiance;
    g.material = std::uint32_t(id - flat.material_ids.begin());
    out.push_back(g);
  }
  return out;
}

std::vector<glm::vec4> triangle_bounds(const FlatScene& flat) {
  std::vector<glm::vec4> bounds(flat.triangles.size());
  auto position = [&](std::uint32_t p) { return flat.points[p].position; };
  for (const FlatInstance& inst : flat.instances) {
    // Finest level first: a triangle's children have their spheres before it needs them.
    for (std::uint32_t l = inst.first_level + inst.level_count; l-- > inst.first_level;) {
      const gpu::GpuLodLevel& level = flat.levels[l];
      for (std::uint32_t t = level.first_triangle; t < level.first_triangle + level.triangle_count; ++t) {
        const gpu::GpuTriangle& tri = flat.triangles[t];
        const glm::vec3 a = position(tri.a), b = position(tri.b), c = position(tri.c);
        const glm::vec3 centre = (a + b + c) / 3.0f;
        float radius = std::max({glm::length(a - centre), glm::length(b - centre), glm::length(c - centre)});
        const gpu::GpuChildRange& range = flat.children[t];
        for (std::uint32_t k = range.first; k < range.first + range.count; ++k)
          radius = std::max(radius, glm::length(glm::vec3(bounds[k]) - centre) + bounds[k].w);
        // float rounding of the lengths above: a relative margin far beyond it.
        bounds[t] = glm::vec4(centre, radius * (1.0f + 1e-5f) + 1e-6f * glm::length(centre));
      }
    }
  }
  return bounds;
}

}  // namespace nusselt::scene
