// The heightfield terrain: nested grid levels with a true triangle-linked hierarchy.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "engine/scene/generators/generator_kit.h"
#include "engine/scene/generators/generators.h"
#include "engine/scene/generators/terrain.h"

namespace nusselt::scene::procedural {

Mesh make_heightfield(const ParamSet& params, std::size_t max_triangles) {
  const Terrain terrain(params);
  const int base = params.integer("base_cells", 45, 1, 4096);
  const int levels = params.integer("levels", 4, 1, int(NU_MAX_LOD_LEVELS));
  const int fine = base << (levels - 1);  // cells per side of the finest level
  if (fine > 8192) throw ParamError("levels", fmt::format("{} cells per side at the finest level, at most 8192", fine));
  check_budget(2.0 * base * base * (std::pow(4.0, levels) - 1) / 3, max_triangles);
  Mesh mesh;
  const std::uint32_t material = add_material(mesh, params, "ground");

  // Points: the finest grid, shared by every level.
  const double cell = terrain.size / fine, half = terrain.size / 2;
  auto height_at = [&](int i, int j) { return terrain.height(-half + i * cell, -half + j * cell); };
  std::vector<double> heights(std::size_t(fine + 1) * (fine + 1));
  for (int j = 0; j <= fine; ++j)
    for (int i = 0; i <= fine; ++i) heights[std::size_t(j) * (fine + 1) + i] = height_at(i, j);
  auto h = [&](int i, int j) { return heights[std::size_t(j) * (fine + 1) + i]; };
  for (int j = 0; j <= fine; ++j)
    for (int i = 0; i <= fine; ++i) {
      // Central differences of the analytic height, so that borders get proper normals too.
      const double dx = (terrain.height(-half + (i + 1) * cell, -half + j * cell) -
                         terrain.height(-half + (i - 1) * cell, -half + j * cell)) / (2 * cell);
      const double dz = (terrain.height(-half + i * cell, -half + (j + 1) * cell) -
                         terrain.height(-half + i * cell, -half + (j - 1) * cell)) / (2 * cell);
      const glm::vec3 n = glm::normalize(glm::vec3(float(-dx), 1.0f, float(-dz)));
      mesh.points.add(glm::vec3(float(-half + i * cell), float(h(i, j)), float(-half + j * cell)), n, material);
    }
  auto index = [&](int i, int j) { return static_cast<std::uint32_t>(j * (fine + 1) + i); };

  // Levels, coarsest first (counter-clockwise seen from +y: the grid's order reversed).
  add_grid_levels(mesh, base, levels, index, true, material);
  for (int l = 0; l < levels; ++l) {
    const int step = 1 << (levels - 1 - l);  // in finest cells
    LodLevel& level = mesh.levels[std::size_t(l)];
    // Geometric error: the largest vertical distance of a finest-grid point from this level's
    // surface (an upper bound on the true distance).
    double error = 0;
    if (step > 1)
      for (int j = 0; j <= fine; ++j)
        for (int i = 0; i <= fine; ++i) {
          const int ci = std::min(i / step, fine / step - 1), cj = std::min(j / step, fine / step - 1);
          const double u = double(i - ci * step) / step, v = double(j - cj * step) / step;
          const double h00 = h(ci * step, cj * step), h11 = h((ci + 1) * step, (cj + 1) * step);
          const double surface = u >= v ? h00 + u * (h((ci + 1) * step, cj * step) - h00) + v * (h11 - h((ci + 1) * step, cj * step))
                                        : h00 + v * (h(ci * step, (cj + 1) * step) - h00) + u * (h11 - h(ci * step, (cj + 1) * step));
          error = std::max(error, std::abs(h(i, j) - surface));
        }
    level.geometric_error = float(error);
    level.distance_threshold = distance_threshold_for(level.geometric_error);
  }
  mesh.levels.back().distance_threshold = 0;
  return mesh;
}

}  // namespace nusselt::scene::procedural
