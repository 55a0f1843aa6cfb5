// Foliage: cards planted on the heightfield terrain, with coarser levels of stand-ins.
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
namespace {

// Radians: how far apart, seen from the camera, foliage stand-ins may be where they take over their
// cards' lighting (make_foliage): the terrain's levels take over at 0.19-0.31 (BENCHMARKS.md).
constexpr double kFoliageLightingAngle = 0.25;

// One card of the foliage, or a coarse stand-in for several: a single upright triangle of their
// summed area (base `width`, apex `height` above the middle of its base), so that refining it
// hands its whole group on as one child range. Over many stand-ins at hashed yaws the projected
// area averages what the same area of cards at random yaws shows (2 / pi of it).
struct FoliageCard {
  glm::dvec3 foot;
  double yaw, width, height;
  bool stand_in = false;
  std::uint32_t cell = 0;  // Morton code of its quadtree cell (see make_foliage)
  double area() const { return width * height * (stand_in ? 0.5 : 1.0); }
  std::uint32_t triangles() const { return stand_in ? 1u : 2u; }
};

void add_card(Mesh& mesh, LodLevel& level, const FoliageCard& c, std::uint32_t material) {
  const glm::vec3 along(float(std::cos(c.yaw) * c.width / 2), 0, float(std::sin(c.yaw) * c.width / 2));
  const glm::vec3 f(c.foot), up(0, float(c.height), 0);
  if (!c.stand_in) {
    const glm::vec3 p[4] = {f - along, f + along, f + along + up, f - along + up};
    add_patch(mesh, level, p, 1, material);
    return;
  }
  const glm::vec3 normal = glm::normalize(glm::cross(2.0f * along, up));
  const std::uint32_t a = mesh.points.add(f - along, normal, material), b = mesh.points.add(f + along, normal, material),
                      c_top = mesh.points.add(f + up, normal, material);
  add_triangle(level, a, b, c_top, material);
}

// Interleaves the low 16 bits of x and z (a Morton code): cards in this order are near their
// neighbours in the list, so runs of it are compact groups.
std::uint32_t morton(std::uint32_t x, std::uint32_t z) {
  auto spread = [](std::uint32_t v) {
    v &= 0xffff;
    v = (v | (v << 8)) & 0x00ff00ff;
    v = (v | (v << 4)) & 0x0f0f0f0f;
    v = (v | (v << 2)) & 0x33333333;
    return (v | (v << 1)) & 0x55555555;
  };
  return spread(x) | (spread(z) << 1);
}

}  // namespace

Mesh make_foliage(const ParamSet& params, std::size_t max_triangles) {
  const Terrain terrain(params);  // reads (and marks used) the terrain's parameters
  const int count = params.integer("count", 2000, 0, 1 << 20);
  const double width = params.number("card_width", 1.5, 1e-3, 1e3);
  const double height = params.number("card_height", 2.0, 1e-3, 1e3);
  const double margin = params.number("margin", 50.0, 0.0, kBig);
  const std::uint64_t seed = static_cast<std::uint64_t>(params.integer("placement_seed", 7, 0, 1 << 30));
  const int levels = params.integer("levels", 1, 1, int(NU_MAX_LOD_LEVELS));
  const double lighting_angle = params.number("lighting_angle", kFoliageLightingAngle, 0.0, 10.0);
  check_budget(2.0 * count * (levels > 1 ? 1.5 : 1.0), max_triangles);
  const double span = std::max(0.0, terrain.size - 2 * margin);
  std::vector<FoliageCard> cards;
  for (int k = 0; k < count; ++k) {
    const double x = -span / 2 + span * hash01(seed, k, 0), z = -span / 2 + span * hash01(seed, k, 1);
    const double yaw = 2 * kPi * hash01(seed, k, 2);
    const double scale = 0.7 + 0.6 * hash01(seed, k, 3);
    cards.push_back({glm::dvec3(x, double(float(terrain.height(x, z))), z), yaw, width * scale, height * scale});
  }
  Mesh mesh = with_levels(levels);
  const std::uint32_t material = add_material(mesh, params, "leaves");
  if (levels == 1) {
    for (const FoliageCard& c : cards) add_card(mesh, mesh.levels[0], c, material);
    return mesh;
  }

  // Levels (docs/lod.md, with points of their own): a quadtree over the planting
  // square whose level just above the cards has about one cell per four cards. Each coarser level
  // holds one stand-in per non-empty cell, an upright triangle of the summed area of what its
  // subcells hold, at their area-weighted mean foot and height (a cell holding one item copies
  // it); its child range is the subcells' triangles. Items are in Morton order of their cells, so
  // a cell's items are contiguous: every finer triangle has one parent and every parent one
  // contiguous child range, and a stand-in is never farther from what it stands for than its cell.
  const int top = levels - 2;  // the stand-in level just above the cards
  const int top_bits = std::max(top, int(std::lround(std::log(std::max(1.0, count / 4.0)) / std::log(4.0))));
  auto cell_of = [&](const glm::dvec3& foot) {
    const double cells = double(1 << top_bits);
    auto index = [&](double v) {
      return std::uint32_t(std::clamp(span > 0 ? std::floor((v + span / 2) / span * cells) : 0.0, 0.0, cells - 1));
    };
    return morton(index(foot.x), index(foot.z));
  };
  for (FoliageCard& c : cards) c.cell = cell_of(c.foot);
  std::stable_sort(cards.begin(), cards.end(), [](const FoliageCard& a, const FoliageCard& b) { return a.cell < b.cell; });
  std::vector<std::vector<FoliageCard>> by_level(levels);
  std::vector<std::vector<std::uint32_t>> runs(levels);  // per stand-in level: items of the next level per stand-in
  by_level[levels - 1] = cards;
  for (int l = top; l >= 0; --l) {
    const std::vector<FoliageCard>& finer = by_level[l + 1];
    const int shift = l == top ? 0 : 2;  // cards carry their top-level cell; stand-ins their own
    for (std::size_t g = 0; g < finer.size();) {
      const std::uint32_t cell = finer[g].cell >> shift;
      std::size_t end = g;
      while (end < finer.size() && finer[end].cell >> shift == cell) ++end;
      runs[l].push_back(static_cast<std::uint32_t>(end - g));
      if (end - g == 1) {
        FoliageCard copy = finer[g];
        copy.cell = cell;
        by_level[l].push_back(copy);
        g = end;
        continue;
      }
      double area = 0, h = 0;
      glm::dvec3 foot(0.0);
      for (std::size_t k = g; k < end; ++k) {
        area += finer[k].area();
        h += finer[k].height * finer[k].area();
        foot += finer[k].foot * finer[k].area();
      }
      foot /= area, h /= area;
      foot.y = double(float(terrain.height(foot.x, foot.z)));
      const double yaw = 2 * kPi * hash01(seed ^ 0x5bd1e995u, std::int64_t(l) << 32 | std::int64_t(cell), 4);
      by_level[l].push_back({foot, yaw, 2 * area / h, h, true, cell});
      g = end;
    }
  }
  for (int l = 0; l < levels; ++l) {
    for (const FoliageCard& c : by_level[l]) add_card(mesh, mesh.levels[l], c, material);
    if (l + 1 == levels) break;
    // Child ranges: stand-in i holds the next run of items of the next level; a copied card's two
    // triangles take one each of its copy's.
    const std::vector<FoliageCard>& finer = by_level[l + 1];
    std::uint32_t first = 0;
    std::size_t next_item = 0;
    for (std::size_t i = 0; i < by_level[l].size(); ++i) {
      std::uint32_t below = 0;
      for (std::uint32_t k = 0; k < runs[l][i]; ++k) below += finer[next_item++].triangles();
      const std::uint32_t parents = by_level[l][i].triangles();
      for (std::uint32_t t = 0; t < parents; ++t) {
        const std::uint32_t lo = below * t / parents, hi = below * (t + 1) / parents;
        mesh.levels[l].children.push_back(ChildRange{first + lo, hi - lo});
      }
      first += below;
    }
  }
  measure_level_errors(mesh);
  // Lighting (gi/update_scheduler.h): a stand-in's geometric error is its cell (its cards moved to
  // its centre), which keeps views from drawing it nearer than 16 cells; the light over a cell
  // varies like the ground's under it, so the cards may take their light from the stand-ins from
  // nearer: where the level's triangles (their mean spacing over the planting square) are
  // lighting_angle apart seen from the camera (0: where the geometry refines).
  if (lighting_angle > 0)
    for (LodLevel& level : mesh.levels)
      if (!level.children.empty())
        level.lighting_distance = float(span / std::sqrt(double(level.triangles.size())) / lighting_angle);
  return mesh;
}

}  // namespace nusselt::scene::procedural
