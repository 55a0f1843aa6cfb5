// Building and snapping the levels, then linking and measuring them (see lod_builder.h); the error
// estimation, the cleaning and the parents are level_error, level_cleaning and parent_links.
#include "content/lod/lod_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "content/lod/level_cleaning.h"
#include "content/lod/level_error.h"
#include "content/lod/parent_links.h"
#include "content/lod/point_index.h"
#include "content/lod/simplify.h"
#include "content/lod/vdb_remesh.h"
#include "engine/lod/linking.h"
#include "engine/scene/scene_error.h"

namespace nusselt::content {
namespace {

// Fewer triangles than this make no useful coarser level.
constexpr std::size_t kSmallestLevel = 8;

float mean_edge_length(const std::vector<glm::vec3>& p, const Triangles& triangles) {
  double sum = 0;
  for (const auto& t : triangles)
    sum += glm::length(p[t[1]] - p[t[0]]) + glm::length(p[t[2]] - p[t[1]]) + glm::length(p[t[0]] - p[t[2]]);
  return triangles.empty() ? 0.0f : float(sum / (3.0 * double(triangles.size())));
}

double surface_area(const std::vector<glm::vec3>& p, const Triangles& triangles) {
  double sum = 0;
  for (const auto& t : triangles) sum += 0.5 * glm::length(glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]));
  return sum;
}

}  // namespace

std::string_view path_name(LodPath path) {
  switch (path) {
    case LodPath::Single: return "single level";
    case LodPath::LevelSet: return "OpenVDB level set";
    case LodPath::Simplification: return "simplification";
  }
  return "?";
}

std::string LodReport::summary() const {
  std::string out;
  for (std::size_t l = 0; l + 1 < paths.size(); ++l) {
    std::size_t last = l;
    while (last + 2 < paths.size() && paths[last + 1] == paths[l]) ++last;
    out += fmt::format("{}{} {}", out.empty() ? "" : ", ", last == l ? fmt::format("level {}", l) : fmt::format("levels {}-{}", l, last),
                       path_name(paths[l]));
    l = last;
  }
  return out.empty() ? "the source only" : out;
}

bool is_closed(const std::vector<scene::MeshTriangle>& triangles, const std::vector<glm::vec3>& positions) {
  // Points at the same position count as one: the importer splits points where materials meet,
  // which opens no real edge.
  std::map<std::array<float, 3>, std::uint32_t> by_position;
  std::vector<std::uint32_t> canonical(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i)
    canonical[i] = by_position.emplace(std::array<float, 3>{positions[i].x, positions[i].y, positions[i].z},
                                       std::uint32_t(i)).first->second;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) ++directed[{canonical[t.v[k]], canonical[t.v[(k + 1) % 3]]}];
  for (const auto& [edge, n] : directed) {
    if (n != 1) return false;  // an edge used twice in the same direction: non-manifold or inconsistent
    const auto back = directed.find({edge.second, edge.first});
    if (back == directed.end() || back->second != 1) return false;  // a boundary edge
  }
  return !triangles.empty();
}

scene::Mesh build_lod(const scene::Mesh& source, const LodOptions& options, LodReport* report) {
  if (options.levels < 1 || options.levels > int(NU_MAX_LOD_LEVELS))
    throw std::invalid_argument(fmt::format("levels must lie in [1, {}], got {}", NU_MAX_LOD_LEVELS, options.levels));
  if (!(options.budget_ratio >= 1.5f)) throw std::invalid_argument("the budget ratio must be at least 1.5");
  if (!(options.adaptivity >= 0.0f && options.adaptivity <= 1.0f)) throw std::invalid_argument("adaptivity must lie in [0, 1]");
  if (!(options.voxel_size >= 0.0f)) throw std::invalid_argument("the voxel size must be >= 0");
  if (source.levels.size() != 1) throw std::invalid_argument("the source must have exactly one level");
  LodReport local;
  LodReport& r = report ? *report : local;
  r = LodReport{};

  const std::vector<glm::vec3>& p = source.points.positions;
  Triangles finest;
  for (const auto& t : source.levels[0].triangles) finest.push_back(t.v);
  // Levels, finest last; a level is only added while it stays above kSmallestLevel triangles.
  std::vector<Triangles> levels{finest};
  std::vector<LodPath> paths{LodPath::Single};
  const bool closed = is_closed(source.levels[0].triangles, p);
  r.path = options.levels == 1 ? LodPath::Single : closed ? LodPath::LevelSet : LodPath::Simplification;
  r.why = options.levels == 1 ? "one level asked for" : closed ? "closed and manifold" : "open edges (not remeshable as a volume)";
  // The first remeshed level samples at the source's own resolution (its mean edge), so that thin
  // parts survive; simplification then brings it down to the budget. Each coarser level doubles it.
  float voxel = options.voxel_size > 0 ? options.voxel_size : mean_edge_length(p, finest);
  std::unique_ptr<PointIndex> snap;
  const int steps = options.levels - 1;
  for (int l = 1; l < options.levels; ++l) {
    const auto budget = std::size_t(double(finest.size()) / std::pow(double(options.budget_ratio), l));
    if (budget < kSmallestLevel) break;
    if (options.progress) options.progress(fmt::format("level {} of {} ({})", options.levels - 1 - l, options.levels, path_name(r.path)), l - 1, steps);
    Triangles level;
    if (r.path == LodPath::LevelSet) {
      TriangleSoup soup{p, finest};
      TriangleSoup remeshed = remesh_through_level_set(soup, voxel, options.adaptivity);
      // A level set cannot hold a surface thinner than its voxels: its iso-surface then loses the
      // area, or wraps the mesh a voxel away instead of following it (a proper one stays within
      // a fraction of a voxel). Simplification takes over for this and the coarser levels.
      const double area = surface_area(remeshed.positions, remeshed.triangles), source_area = surface_area(p, finest);
      const float off = mean_distance(remeshed.positions, p, finest);
      if (remeshed.triangles.size() < kSmallestLevel || area < 0.5 * source_area || area > 2.0 * source_area ||
          off > 0.25f * voxel) {
        r.path = LodPath::Simplification;
        r.why = fmt::format("closed, but thin for the level set: at {:.3g} m voxels it kept {:.0f} % of the area, {:.2g} "
                            "voxels off the surface on average",
                            voxel, 100 * area / std::max(source_area, 1e-30), off / voxel);
      } else {
        Triangles reduced = simplify_to(remeshed.positions, remeshed.triangles, budget);
        if (!snap) snap = std::make_unique<PointIndex>(p);
        for (const auto& t : reduced)
          level.push_back({snap->nearest(remeshed.positions[t[0]]), snap->nearest(remeshed.positions[t[1]]),
                           snap->nearest(remeshed.positions[t[2]])});
      }
      voxel *= 2.0f;
    }
    if (r.path == LodPath::Simplification) level = simplify_to(p, finest, budget);
    level = clean(level);
    orient(level, source.points);
    if (level.size() < kSmallestLevel || level.size() >= levels.back().size()) break;
    levels.push_back(std::move(level));
    paths.push_back(r.path);
  }
  std::reverse(levels.begin(), levels.end());  // coarsest first
  std::reverse(paths.begin(), paths.end());
  r.paths = paths;
  if (levels.size() == 1 && r.path != LodPath::Single) r.why += "; too small for a coarser level";

  // Link level l + 1 to level l, from the finest pair upwards; reordering a level carries its own
  // child ranges (to l + 2) along, so indices computed earlier stay valid.
  scene::Mesh out;
  out.name = source.name;
  out.source = source.source;
  out.points = source.points;
  out.materials = source.materials;
  out.levels.resize(levels.size());
  std::vector<std::vector<scene::ChildRange>> ranges(levels.size());
  std::vector<std::uint32_t> finest_materials;  // parallel to levels.back(), reordered with it
  for (const auto& t : source.levels[0].triangles) finest_materials.push_back(t.material);
  for (int l = int(levels.size()) - 2; l >= 0; --l) {
    const std::vector<std::uint32_t> parent = assign_parents(p, levels[l], levels[l + 1]);
    lod::Links links = lod::link_by_parent(parent, levels[l].size());
    const std::vector<std::uint32_t>& order = links.order;
    Triangles reordered;
    std::vector<scene::ChildRange> carried;
    for (std::uint32_t c : order) {
      reordered.push_back(levels[l + 1][c]);
      if (!ranges[l + 1].empty()) carried.push_back(ranges[l + 1][c]);
    }
    if (l + 2 == int(levels.size())) {
      std::vector<std::uint32_t> materials;
      for (std::uint32_t c : order) materials.push_back(finest_materials[c]);
      finest_materials = std::move(materials);
    }
    levels[l + 1] = std::move(reordered);
    ranges[l + 1] = std::move(carried);
    ranges[l] = std::move(links.ranges);
  }
  for (std::size_t l = 0; l < levels.size(); ++l) {
    scene::LodLevel& level = out.levels[l];
    const bool is_finest = l + 1 == levels.size();
    for (std::size_t k = 0; k < levels[l].size(); ++k)
      level.triangles.push_back({levels[l][k], is_finest ? finest_materials[k] : source.points.materials[levels[l][k][0]]});
    level.children = ranges[l];
    if (l + 1 < levels.size()) {
      level.geometric_error = geometric_error(p, levels[l], levels.back());
      level.distance_threshold = scene::distance_threshold_for(level.geometric_error);
    }
    r.triangles.push_back(levels[l].size());
  }
  // (The finest level keeps the source's materials per triangle; a coarse triangle takes its first
  // point's, and the importer split points where materials meet.)
  if (options.progress) options.progress("linked", steps, steps);
  if (std::string why = scene::validate(out); !why.empty())
    throw scene::SceneError(fmt::format("{}: the LOD build made an invalid mesh: {}", source.name, why));
  return out;
}

}  // namespace nusselt::content
