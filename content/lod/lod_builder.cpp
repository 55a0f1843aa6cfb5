// Building, snapping, cleaning, linking and measuring the levels (see lod_builder.h).
#include "content/lod/lod_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "content/lod/point_index.h"
#include "content/lod/simplify.h"
#include "content/lod/vdb_remesh.h"
#include "engine/scene/scene_error.h"

namespace nusselt::content {
namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

// Fewer triangles than this make no useful coarser level.
constexpr std::size_t kSmallestLevel = 8;
// Candidates (by centroid) searched for the nearest triangle to a point.
constexpr std::size_t kCandidates = 16;

glm::vec3 centroid(const std::vector<glm::vec3>& p, const std::array<std::uint32_t, 3>& t) {
  return (p[t[0]] + p[t[1]] + p[t[2]]) / 3.0f;
}

// Distance from p to triangle (a, b, c) (Ericson, Real-Time Collision Detection, 5.1.5).
float point_triangle_distance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const float denom = 1.0f / (va + vb + vc);
  return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

// Distance from each query point (every `step`-th) to the nearest of `triangles`, searched among
// the triangles whose centroids are nearest to it.
std::vector<float> nearest_distances(const std::vector<glm::vec3>& queries, const std::vector<glm::vec3>& p,
                                     const Triangles& triangles, std::size_t step = 1) {
  std::vector<float> out;
  if (queries.empty() || triangles.empty()) return out;
  std::vector<glm::vec3> centres;
  centres.reserve(triangles.size());
  for (const auto& t : triangles) centres.push_back(centroid(p, t));
  const PointIndex index(std::move(centres));
  for (std::size_t i = 0; i < queries.size(); i += step) {
    float best = INFINITY;
    for (std::uint32_t k : index.nearest(queries[i], kCandidates)) {
      const auto& t = triangles[k];
      best = std::min(best, point_triangle_distance(queries[i], p[t[0]], p[t[1]], p[t[2]]));
    }
    out.push_back(best);
  }
  return out;
}

// The largest of those distances: a Hausdorff-style bound from one side.
float one_sided_distance(const std::vector<glm::vec3>& queries, const std::vector<glm::vec3>& p, const Triangles& triangles) {
  const std::vector<float> d = nearest_distances(queries, p, triangles);
  return d.empty() ? 0.0f : *std::max_element(d.begin(), d.end());
}

// Their mean over up to 4096 evenly picked query points.
float mean_distance(const std::vector<glm::vec3>& queries, const std::vector<glm::vec3>& p, const Triangles& triangles) {
  const std::vector<float> d = nearest_distances(queries, p, triangles, std::max<std::size_t>(1, queries.size() / 4096));
  return d.empty() ? 0.0f : float(std::accumulate(d.begin(), d.end(), 0.0) / double(d.size()));
}

// Two-sided: the source's points to the level, and the level's centroids to the source.
float geometric_error(const std::vector<glm::vec3>& p, const Triangles& level, const Triangles& source) {
  std::vector<glm::vec3> level_centres;
  for (const auto& t : level) level_centres.push_back(centroid(p, t));
  std::set<std::uint32_t> used;
  for (const auto& t : source) used.insert(t.begin(), t.end());
  std::vector<glm::vec3> source_points;
  for (std::uint32_t v : used) source_points.push_back(p[v]);
  return std::max(one_sided_distance(source_points, p, level), one_sided_distance(level_centres, p, source));
}

// Drops triangles that repeat a corner or repeat another triangle (in any rotation or winding).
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

// Turns each triangle so that its front agrees with its points' mean normal.
void orient(Triangles& triangles, const scene::MeshPoints& points) {
  for (auto& t : triangles) {
    const glm::vec3 a = points.positions[t[0]], b = points.positions[t[1]], c = points.positions[t[2]];
    const glm::vec3 n = points.normals[t[0]] + points.normals[t[1]] + points.normals[t[2]];
    if (glm::dot(glm::cross(b - a, c - a), n) < 0) std::swap(t[1], t[2]);
  }
}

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

// Parents of `children` among `parents` (nearest centroid), every parent given at least one.
std::vector<std::uint32_t> assign_parents(const std::vector<glm::vec3>& p, const Triangles& parents, const Triangles& children) {
  std::vector<glm::vec3> parent_centres, child_centres;
  for (const auto& t : parents) parent_centres.push_back(centroid(p, t));
  for (const auto& t : children) child_centres.push_back(centroid(p, t));
  const PointIndex by_parent(parent_centres);
  std::vector<std::uint32_t> parent(children.size());
  std::vector<std::uint32_t> count(parents.size(), 0);
  for (std::size_t c = 0; c < children.size(); ++c) ++count[parent[c] = by_parent.nearest(child_centres[c])];
  if (children.size() < parents.size())
    throw std::logic_error("a coarser level cannot have more triangles than the next finer one");
  const PointIndex by_child(child_centres);
  for (std::uint32_t q = 0; q < parents.size(); ++q) {
    if (count[q] > 0) continue;
    // Take the nearest child whose parent can spare it, searching ever wider.
    bool found = false;
    for (std::size_t k = kCandidates; !found; k *= 4) {
      for (std::uint32_t c : by_child.nearest(parent_centres[q], k)) {
        if (count[parent[c]] < 2) continue;
        --count[parent[c]];
        parent[c] = q;
        count[q] = 1;
        found = true;
        break;
      }
      if (k >= children.size()) break;
    }
    if (!found) throw std::logic_error("no child can be spared for a parent");
  }
  return parent;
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
    std::vector<std::uint32_t> order(levels[l + 1].size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return parent[a] < parent[b]; });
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
    ranges[l].assign(levels[l].size(), scene::ChildRange{});
    for (std::uint32_t k = 0; k < order.size(); ++k) {
      scene::ChildRange& range = ranges[l][parent[order[k]]];
      if (range.count == 0) range.first = k;
      ++range.count;
    }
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
