// What the procedural generators share (engine/scene/procedural.h is their registry, the shapes,
// the terrain and the foliage are beside this file): deterministic hashing, parameter checks,
// material and triangle helpers, and nested grid levels linked through engine/lod.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "engine/lod/linking.h"
#include "engine/scene/mesh.h"
#include "engine/scene/param_set.h"

namespace nusselt::scene::procedural {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBig = 1e7;  // bound on coordinates generators accept (10,000 km)

// ---- Deterministic randomness ----------------------------------------------------------------
// splitmix64's finalizer: a well-mixed 64-bit hash of an integer.
inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
// Uniform in [0, 1) from (seed, a, b).
inline double hash01(std::uint64_t seed, std::int64_t a, std::int64_t b = 0) {
  std::uint64_t h = mix(seed ^ mix(static_cast<std::uint64_t>(a) ^ mix(static_cast<std::uint64_t>(b) + 0x632be5ab)));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// ---- Shared helpers -------------------------------------------------------------------------
// One material slot for the mesh, named by the 'material' parameter.
inline std::uint32_t add_material(Mesh& mesh, const ParamSet& params, const std::string& fallback,
                                  std::string_view key = "material") {
  Material m;
  m.id = params.string(key, fallback);
  if (m.id.empty()) throw ParamError(std::string(key), "a material id must not be empty");
  mesh.materials.push_back(m);
  return static_cast<std::uint32_t>(mesh.materials.size() - 1);
}

inline void add_triangle(LodLevel& level, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t material) {
  level.triangles.push_back(MeshTriangle{{a, b, c}, material});
}

inline glm::vec3 checked_direction(const ParamSet& params, std::string_view key, const glm::vec3& fallback) {
  glm::vec3 d = params.vec3(key, fallback);
  if (glm::length(d) < 1e-6f) throw ParamError(std::string(key), "expected a non-zero direction");
  return glm::normalize(d);
}

inline glm::vec3 checked_point(const ParamSet& params, std::string_view key, const glm::vec3& fallback) {
  glm::vec3 p = params.vec3(key, fallback);
  if (glm::length(p) > kBig) throw ParamError(std::string(key), fmt::format("coordinates beyond {} m", kBig));
  return p;
}

// A unit vector perpendicular to n, and the third axis: a right-handed frame (t, b, n).
inline void frame(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
  t = glm::normalize(std::abs(n.x) < 0.9f ? glm::cross(glm::vec3(1, 0, 0), n) : glm::cross(glm::vec3(0, 1, 0), n));
  b = glm::cross(n, t);
}

// Triangles of a grid of cells with a fixed diagonal: cell (i, j) spans x in [i, i+1], z in
// [j, j+1] (in units of the level's step) and holds two triangles, 0 below and 1 above the
// diagonal from (i, j) to (i+1, j+1). Splitting a cell at its edge midpoints maps each triangle
// onto exactly four triangles of the finer grid, which gives the LOD links.
struct GridTriangle {
  int i, j, which;
};
inline void grid_children(const GridTriangle& t, GridTriangle out[4]) {
  const int i = 2 * t.i, j = 2 * t.j;
  if (t.which == 0) {
    out[0] = {i, j, 0}, out[1] = {i + 1, j + 1, 0}, out[2] = {i + 1, j, 0}, out[3] = {i + 1, j, 1};
  } else {
    out[0] = {i, j, 1}, out[1] = {i + 1, j + 1, 1}, out[2] = {i, j + 1, 0}, out[3] = {i, j + 1, 1};
  }
}

// The triangles and child links of `levels` nested grid levels into mesh.levels, coarsest first:
// the coarsest has base x base cells, level l's cells span 2^(levels - 1 - l) finest cells, and
// each level's triangles are grouped by parent, in parent order. corner(i, j) is the point at
// finest-grid corner (i, j); triangle 0 of a cell is (i0, j0), (i1, j0), (i1, j1) in that order,
// or reversed with `reversed`. The levels' errors and thresholds are the caller's.
template <class Corner>
void add_grid_levels(Mesh& mesh, int base, int levels, const Corner& corner, bool reversed, std::uint32_t material) {
  std::vector<GridTriangle> current;
  for (int j = 0; j < base; ++j)
    for (int i = 0; i < base; ++i) current.push_back({i, j, 0}), current.push_back({i, j, 1});
  mesh.levels.assign(std::size_t(levels), LodLevel{});
  for (int l = 0; l < levels; ++l) {
    const int step = 1 << (levels - 1 - l);
    LodLevel& level = mesh.levels[std::size_t(l)];
    level.triangles.reserve(current.size());
    for (const GridTriangle& t : current) {
      const int i0 = t.i * step, j0 = t.j * step, i1 = i0 + step, j1 = j0 + step;
      const std::uint32_t a = corner(i0, j0), b = t.which == 0 ? corner(i1, j0) : corner(i1, j1),
                          c = t.which == 0 ? corner(i1, j1) : corner(i0, j1);
      if (reversed) add_triangle(level, a, c, b, material);
      else add_triangle(level, a, b, c, material);
    }
    if (l + 1 == levels) break;
    // Each triangle's four children, then the links (already in parent order: the order stays).
    std::vector<GridTriangle> next;
    std::vector<std::uint32_t> parent;
    next.reserve(current.size() * 4);
    parent.reserve(current.size() * 4);
    for (std::size_t t = 0; t < current.size(); ++t) {
      GridTriangle kids[4];
      grid_children(current[t], kids);
      next.insert(next.end(), kids, kids + 4);
      parent.insert(parent.end(), 4, static_cast<std::uint32_t>(t));
    }
    level.children = lod::link_by_parent(parent, current.size()).ranges;
    current = std::move(next);
  }
}

// A bilinear patch p(u, v) over corners p0..p3 (counter-clockwise from the front), n x n cells.
inline void add_patch(Mesh& mesh, LodLevel& level, const glm::vec3 (&p)[4], int n, std::uint32_t material) {
  glm::vec3 normal = glm::cross(p[2] - p[0], p[3] - p[1]);
  if (glm::length(normal) < 1e-12f) throw ParamError("", "the quad's corners are degenerate (zero area)");
  normal = glm::normalize(normal);
  const std::uint32_t base = static_cast<std::uint32_t>(mesh.points.size());
  // Weights from integers, so that two patches sharing an edge (in either direction, with the
  // same subdivision) compute bit-identical points along it: the mesh is then watertight there.
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float u0 = float(n - i) / float(n), u1 = float(i) / float(n);
      const float v0 = float(n - j) / float(n), v1 = float(j) / float(n);
      const glm::vec3 q = v0 * (u0 * p[0] + u1 * p[1]) + v1 * (u0 * p[3] + u1 * p[2]);
      mesh.points.add(q, normal, material);
    }
  auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      add_triangle(level, at(i, j), at(i + 1, j), at(i + 1, j + 1), material);
      add_triangle(level, at(i, j), at(i + 1, j + 1), at(i, j + 1), material);
    }
}

inline Mesh with_levels(int levels) {
  Mesh mesh;
  mesh.levels.resize(levels);
  return mesh;
}

// Generators check their triangle count before they allocate, so that a scene file cannot ask
// for more memory than the caller allows.
inline void check_budget(double triangles, std::size_t max_triangles) {
  if (triangles > double(max_triangles))
    throw ParamError("", fmt::format("these parameters make {:.0f} triangles, more than the limit of {}", triangles,
                                     max_triangles));
}

inline Mesh single_level() {
  Mesh mesh;
  mesh.levels.emplace_back();
  return mesh;
}

}  // namespace nusselt::scene::procedural
