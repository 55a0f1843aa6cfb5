// Per-point lighting sources for every LOD level.
#include "gi/lighting_lod.h"

#include <limits>

#include <glm/geometric.hpp>

#include "engine/scene/mesh.h"
#include "engine/scene/two_sided_points.h"

namespace nusselt::gi {

LightingLod build_lighting_lod(const scene::FlatScene& scene) {
  LightingLod out;
  out.points.resize(scene.points.size());
  // Parents from the child ranges (each triangle of a finer level has exactly one).
  std::vector<std::uint32_t> parent(scene.triangles.size(), std::numeric_limits<std::uint32_t>::max());
  for (std::uint32_t t = 0; t < scene.triangles.size(); ++t)
    for (std::uint32_t k = 0; k < scene.children[t].count; ++k) parent[scene.children[t].first + k] = t;

  for (const scene::FlatInstance& inst : scene.instances) {
    const std::uint32_t levels = inst.level_count;
    const gpu::GpuLodLevel& finest = scene.levels[inst.first_level + levels - 1];
    // The finest triangles around each point of the instance.
    std::vector<std::vector<std::uint32_t>> around(inst.point_count);
    for (std::uint32_t t = finest.first_triangle; t < finest.first_triangle + finest.triangle_count; ++t)
      for (std::uint32_t v : {scene.triangles[t].a, scene.triangles[t].b, scene.triangles[t].c})
        around[v - inst.first_point].push_back(t);
    std::vector<std::vector<bool>> vertex_of(levels, std::vector<bool>(inst.point_count, false));
    for (std::uint32_t l = 0; l < levels; ++l) {
      const gpu::GpuLodLevel& level = scene.levels[inst.first_level + l];
      for (std::uint32_t t = level.first_triangle; t < level.first_triangle + level.triangle_count; ++t)
        for (std::uint32_t v : {scene.triangles[t].a, scene.triangles[t].b, scene.triangles[t].c})
          vertex_of[l][v - inst.first_point] = true;
    }

    for (std::uint32_t i = 0; i < inst.point_count; ++i) {
      const std::uint32_t p = inst.first_point + i;
      const gpu::GpuMaterial& m = scene.materials[scene.points[p].material];
      gpu::GpuPointLod& lod = out.points[p];
      lod.first_source = static_cast<std::uint32_t>(out.sources.size());
      lod.first_level = inst.first_level;
      lod.level_count = levels;
      lod.flags = (m.albedo.x > 0 || m.albedo.y > 0 || m.albedo.z > 0) ? NU_POINT_RECEIVER : 0u;
      if ((scene.points[p].flags & NU_SIDE_BACK) != 0u) {
        // A back is no triangle's corner: it takes its front's sources, each corner's other side in
        // place of the corner (every corner of a card triangle is two-sided, scene/flatten.h).
        const gpu::GpuPointLod& front = out.points[p - 1];
        for (std::uint32_t l = 0; l < levels; ++l) {
          gpu::GpuPointSource s = out.sources[front.first_source + l];
          for (std::uint32_t* v : {&s.a, &s.b, &s.c}) *v = scene::other_side(scene, *v);
          out.sources.push_back(s);
        }
        continue;
      }
      for (std::uint32_t l = 0; l < levels; ++l) {
        gpu::GpuPointSource s{p, p, p, 1u, glm::vec3(1, 0, 0), inst.first_level + l};
        if (!vertex_of[l][i] && !around[i].empty()) {
          const glm::vec3 x = scene.points[p].position;
          float best = std::numeric_limits<float>::infinity();
          for (std::uint32_t t : around[i]) {
            for (std::uint32_t up = l; up + 1 < levels; ++up) t = parent[t];  // the ancestor at level l
            const gpu::GpuTriangle& tri = scene.triangles[t];
            const glm::vec3 a = scene.points[tri.a].position, b = scene.points[tri.b].position,
                            c = scene.points[tri.c].position;
            const glm::vec3 w = scene::closest_point_weights(x, a, b, c);
            const glm::vec3 q = w.x * a + w.y * b + w.z * c;
            const float d = glm::dot(q - x, q - x);
            if (d < best) {
              best = d;
              s = gpu::GpuPointSource{tri.a, tri.b, tri.c, 0u, w, inst.first_level + l};
            }
          }
          // A card's side takes the side of the stand-in that faces the nearer way (stand-ins
          // turn at random): the light on a card follows the way it faces far more than where it
          // stands.
          if ((scene.points[p].flags & NU_SIDE_FRONT) != 0u &&
              glm::dot(scene.points[s.a].normal, scene.points[p].normal) < 0.0f)
            for (std::uint32_t* v : {&s.a, &s.b, &s.c}) *v = scene::other_side(scene, *v);
        }
        out.sources.push_back(s);
      }
    }
  }
  return out;
}

}  // namespace nusselt::gi
