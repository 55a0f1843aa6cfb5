// The procedural generators: quads, disks, boxes, spheres, a heightfield terrain with a true
// triangle-linked LOD hierarchy, foliage cards and cloud blobs.
#include "engine/scene/procedural.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace nusselt::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBig = 1e7;  // bound on coordinates generators accept (10,000 km)
// A flat patch's coarse cell refines where its diagonal spans more than 1 / this many pixels of
// an R = 32 view (add_patch_levels).
constexpr float kPatchShadingError = 0.5f;
// Radians: how far apart, seen from the camera, foliage stand-ins may be where they take over their
// cards' lighting (make_foliage): the terrain's levels take over at 0.19-0.31 (BENCHMARKS.md).
constexpr double kFoliageLightingAngle = 0.25;

// ---- Deterministic randomness ----------------------------------------------------------------
// splitmix64's finalizer: a well-mixed 64-bit hash of an integer.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
// Uniform in [0, 1) from (seed, a, b).
double hash01(std::uint64_t seed, std::int64_t a, std::int64_t b = 0) {
  std::uint64_t h = mix(seed ^ mix(static_cast<std::uint64_t>(a) ^ mix(static_cast<std::uint64_t>(b) + 0x632be5ab)));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// ---- Shared helpers -------------------------------------------------------------------------
// One material slot for the mesh, named by the 'material' parameter.
std::uint32_t add_material(Mesh& mesh, const ParamSet& params, const std::string& fallback,
                           std::string_view key = "material") {
  Material m;
  m.id = params.string(key, fallback);
  if (m.id.empty()) throw ParamError(std::string(key), "a material id must not be empty");
  mesh.materials.push_back(m);
  return static_cast<std::uint32_t>(mesh.materials.size() - 1);
}

void add_triangle(LodLevel& level, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t material) {
  level.triangles.push_back(MeshTriangle{{a, b, c}, material});
}

glm::vec3 checked_direction(const ParamSet& params, std::string_view key, const glm::vec3& fallback) {
  glm::vec3 d = params.vec3(key, fallback);
  if (glm::length(d) < 1e-6f) throw ParamError(std::string(key), "expected a non-zero direction");
  return glm::normalize(d);
}

glm::vec3 checked_point(const ParamSet& params, std::string_view key, const glm::vec3& fallback) {
  glm::vec3 p = params.vec3(key, fallback);
  if (glm::length(p) > kBig) throw ParamError(std::string(key), fmt::format("coordinates beyond {} m", kBig));
  return p;
}

// A unit vector perpendicular to n, and the third axis: a right-handed frame (t, b, n).
void frame(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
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
void grid_children(const GridTriangle& t, GridTriangle out[4]) {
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
    std::vector<GridTriangle> next;
    next.reserve(current.size() * 4);
    level.children.reserve(current.size());
    for (const GridTriangle& t : current) {
      GridTriangle kids[4];
      grid_children(t, kids);
      level.children.push_back(ChildRange{static_cast<std::uint32_t>(next.size()), 4});
      next.insert(next.end(), kids, kids + 4);
    }
    current = std::move(next);
  }
}

// A bilinear patch p(u, v) over corners p0..p3 (counter-clockwise from the front), n x n cells.
void add_patch(Mesh& mesh, LodLevel& level, const glm::vec3 (&p)[4], int n, std::uint32_t material) {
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

// The most levels an n x n patch can have: its cells per side halve from level to level while
// they stay whole, so n = c * 2^k with c odd gives k + 1 (at most NU_MAX_LOD_LEVELS), the coarsest
// of c x c cells.
int patch_levels(int n) {
  int levels = 1;
  while (n % 2 == 0 && levels < int(NU_MAX_LOD_LEVELS)) n /= 2, ++levels;
  return levels;
}

// A patch (add_patch's points and triangulation) with `levels` nested levels, coarsest first: a
// coarse cell holds 2 x 2 finer cells, and each of its triangles exactly four finer ones
// (grid_children), so the levels link like the terrain's. A flat patch's levels are all exact in
// shape; what a coarse triangle loses is lighting detail: it shows the radiance interpolated from
// its corners where the finer points between them have their own. Its level's shading error is
// the cell's diagonal times kPatchShadingError, so that it refines where a cell would span more
// than about 1 / kPatchShadingError pixels (measured on bench_accuracy: BENCHMARKS.md); a twisted
// patch's levels also have a geometric error (measured), and refine by the larger.
void add_patch_levels(Mesh& mesh, const glm::vec3 (&p)[4], int n, int levels, std::uint32_t material) {
  LodLevel finest;
  add_patch(mesh, finest, p, n, material);  // the points (and the plain triangulation, unused)
  const std::uint32_t base = finest.triangles.front().v[0];
  auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (n + 1) + i); };
  add_grid_levels(mesh, n >> (levels - 1), levels, at, false, material);
  // A finest cell's diagonal: the patch's longer diagonal over n (a parallelogram's cells are equal).
  const float diagonal = std::max(glm::length(p[2] - p[0]), glm::length(p[3] - p[1])) / float(n);
  for (int l = 0; l + 1 < levels; ++l)
    mesh.levels[std::size_t(l)].shading_error = kPatchShadingError * diagonal * float(1 << (levels - 1 - l));
  measure_level_errors(mesh);  // 0 but for float rounding where the patch is flat
  for (LodLevel& level : mesh.levels)
    if (level.shading_error > 0)
      level.distance_threshold = distance_threshold_for(std::max(level.geometric_error, level.shading_error));
}

// A latitude-longitude ellipsoid (a sphere when radii are equal) with `levels` LOD levels, the
// finest of `segments` x `rings` and each coarser one of half as many of both (so `segments` and
// `rings` must be divisible by 2^(levels - 1), which the callers check); normals outward, or
// inward with reversed winding when `inward`. Its triangles and child ranges are appended to
// mesh.levels[0 .. levels - 1], coarsest first. Every level uses the finest level's points: a
// coarse ring is every other finer ring, a coarse segment every other finer segment, so each
// coarse quad holds exactly 2 x 2 finer quads and its two triangles split along the same
// diagonal; a pole triangle holds two finer pole triangles and the two quads below them.
struct LatLongTriangle {
  enum Kind { Top, Bottom, Lower, Upper } kind;  // a pole fan triangle, or one half of a quad
  int ring, segment;  // in the level's own units: the quad between rings r and r + 1 at segment s
};

void add_ellipsoid(Mesh& mesh, const glm::vec3& centre, const glm::vec3& radii, int segments, int rings, int levels,
                   bool inward, std::uint32_t material) {
  const std::uint32_t base = static_cast<std::uint32_t>(mesh.points.size());
  const float sign = inward ? -1.0f : 1.0f;
  auto add_point = [&](double theta, double phi) {
    glm::vec3 dir(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)), float(-std::sin(theta) * std::sin(phi)));
    glm::vec3 normal = glm::normalize(dir / radii) * sign;  // ellipsoid normal: gradient of |x/r|^2
    return mesh.points.add(centre + dir * radii, normal, material);
  };
  const std::uint32_t top = add_point(0.0, 0.0);
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) add_point(kPi * r / rings, 2 * kPi * s / segments);
  const std::uint32_t bottom = add_point(kPi, 0.0);
  auto ring = [&](int r, int s) { return base + 1 + static_cast<std::uint32_t>((r - 1) * segments + (s % segments)); };

  auto emit = [&](LodLevel& level, const LatLongTriangle& t, int step) {
    const int s = t.segment * step, s1 = (t.segment + 1) * step, r = t.ring * step, r1 = (t.ring + 1) * step;
    std::uint32_t a, b, c;
    switch (t.kind) {
      case LatLongTriangle::Top: a = top, b = ring(step, s), c = ring(step, s1); break;
      case LatLongTriangle::Bottom: a = bottom, b = ring(rings - step, s1), c = ring(rings - step, s); break;
      case LatLongTriangle::Lower: a = ring(r, s), b = ring(r1, s), c = ring(r1, s1); break;
      default: a = ring(r, s), b = ring(r1, s1), c = ring(r, s1); break;
    }
    if (inward) add_triangle(level, a, c, b, material);
    else add_triangle(level, a, b, c, material);
  };
  auto split = [&](const LatLongTriangle& t, int level_rings, std::vector<LatLongTriangle>& out) {
    const int s = 2 * t.segment, r = 2 * t.ring;
    using K = LatLongTriangle;
    switch (t.kind) {
      case K::Top:  // two pole triangles and the quads between the first two finer rings
        out.insert(out.end(), {{K::Top, 0, s}, {K::Top, 0, s + 1}, {K::Lower, 1, s}, {K::Upper, 1, s},
                               {K::Lower, 1, s + 1}, {K::Upper, 1, s + 1}});
        break;
      case K::Bottom: {
        const int last = 2 * level_rings - 2;  // the finer level's last quad row
        out.insert(out.end(), {{K::Bottom, 0, s}, {K::Bottom, 0, s + 1}, {K::Lower, last, s}, {K::Upper, last, s},
                               {K::Lower, last, s + 1}, {K::Upper, last, s + 1}});
        break;
      }
      case K::Lower:  // below the diagonal from (r, s) to (r + 1, s + 1)
        out.insert(out.end(), {{K::Lower, r, s}, {K::Lower, r + 1, s}, {K::Upper, r + 1, s}, {K::Lower, r + 1, s + 1}});
        break;
      default:
        out.insert(out.end(), {{K::Upper, r, s}, {K::Lower, r, s + 1}, {K::Upper, r, s + 1}, {K::Upper, r + 1, s + 1}});
        break;
    }
  };

  // The coarsest level in the usual order: the top fan, the quad rows, the bottom fan.
  const int coarse = 1 << (levels - 1);
  int level_segments = segments / coarse, level_rings = rings / coarse;
  std::vector<LatLongTriangle> current;
  for (int s = 0; s < level_segments; ++s) current.push_back({LatLongTriangle::Top, 0, s});
  for (int r = 1; r + 1 < level_rings; ++r)
    for (int s = 0; s < level_segments; ++s)
      current.push_back({LatLongTriangle::Lower, r, s}), current.push_back({LatLongTriangle::Upper, r, s});
  for (int s = 0; s < level_segments; ++s) current.push_back({LatLongTriangle::Bottom, 0, s});
  for (int l = 0; l < levels; ++l) {
    LodLevel& level = mesh.levels[l];
    const int step = coarse >> l;  // finest rings and segments per ring and segment of this level
    for (const LatLongTriangle& t : current) emit(level, t, step);
    if (l + 1 == levels) break;
    std::vector<LatLongTriangle> next;
    std::uint32_t first = static_cast<std::uint32_t>(mesh.levels[l + 1].triangles.size());
    for (const LatLongTriangle& t : current) {
      const std::size_t before = next.size();
      split(t, level_rings, next);
      const auto count = static_cast<std::uint32_t>(next.size() - before);
      level.children.push_back(ChildRange{first, count});
      first += count;
    }
    current = std::move(next);
    level_segments *= 2, level_rings *= 2;
  }
}

// `levels` levels of a latitude-longitude mesh: the counts must halve evenly down to at least 3
// segments and 2 rings.
int ellipsoid_levels(const ParamSet& params, int segments, int rings) {
  const int levels = params.integer("levels", 1, 1, int(NU_MAX_LOD_LEVELS));
  const int coarse = 1 << (levels - 1);
  if (segments % coarse != 0 || rings % coarse != 0 || segments / coarse < 3 || rings / coarse < 2)
    throw ParamError("levels", fmt::format("{} levels need segments and rings divisible by {} (at least 3 x {} segments and "
                                           "2 x {} rings), not {} x {}",
                                           levels, coarse, coarse, coarse, segments, rings));
  return levels;
}

Mesh with_levels(int levels) {
  Mesh mesh;
  mesh.levels.resize(levels);
  return mesh;
}

// Generators check their triangle count before they allocate, so that a scene file cannot ask
// for more memory than the caller allows.
void check_budget(double triangles, std::size_t max_triangles) {
  if (triangles > double(max_triangles))
    throw ParamError("", fmt::format("these parameters make {:.0f} triangles, more than the limit of {}", triangles,
                                     max_triangles));
}

Mesh single_level() {
  Mesh mesh;
  mesh.levels.emplace_back();
  return mesh;
}

// ---- Generators -----------------------------------------------------------------------------
Mesh make_quad(const ParamSet& params, std::size_t max_triangles) {
  Mesh mesh = single_level();
  const glm::vec3 p[4] = {checked_point(params, "p0", {-0.5f, 0, 0.5f}), checked_point(params, "p1", {0.5f, 0, 0.5f}),
                          checked_point(params, "p2", {0.5f, 0, -0.5f}),
                          checked_point(params, "p3", {-0.5f, 0, -0.5f})};
  const int n = params.integer("subdivisions", 1, 1, 1024);
  const std::uint32_t material = add_material(mesh, params, "default");
  const int levels = params.integer("levels", 1, 1, int(NU_MAX_LOD_LEVELS));
  if (levels > patch_levels(n))
    throw ParamError("levels", fmt::format("{} levels halve the cells {} times, so subdivisions must be divisible by {}; "
                                           "{} allows at most {}",
                                           levels, levels - 1, 1 << (levels - 1), n, patch_levels(n)));
  double triangles = 0;  // over all levels: 2 n^2 (1 + 1/4 + ...)
  for (int l = 0; l < levels; ++l) triangles += 2.0 * n * n / double(1 << (2 * l));
  check_budget(triangles, max_triangles);
  add_patch_levels(mesh, p, n, levels, material);
  return mesh;
}

Mesh make_disk(const ParamSet& params, std::size_t max_triangles) {
  Mesh mesh = single_level();
  const glm::vec3 centre = checked_point(params, "centre", glm::vec3(0));
  const glm::vec3 n = checked_direction(params, "normal", {0, 1, 0});
  const double radius = params.number("radius", 1.0, 1e-6, kBig);
  const int segments = params.integer("segments", 32, 3, 4096);
  const int rings = params.integer("rings", 4, 1, 1024);
  check_budget(double(segments) * (2 * rings - 1), max_triangles);
  const std::uint32_t material = add_material(mesh, params, "default");
  glm::vec3 t, b;
  frame(n, t, b);
  LodLevel& level = mesh.levels[0];
  const std::uint32_t middle = mesh.points.add(centre, n, material);
  for (int r = 1; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double rho = radius * r / rings, phi = 2 * kPi * s / segments;
      mesh.points.add(centre + float(rho * std::cos(phi)) * t + float(rho * std::sin(phi)) * b, n, material);
    }
  auto at = [&](int r, int s) { return middle + 1 + static_cast<std::uint32_t>((r - 1) * segments + s % segments); };
  // (t, b, n) is right-handed, so increasing phi is counter-clockwise seen from +n.
  for (int s = 0; s < segments; ++s) add_triangle(level, middle, at(1, s), at(1, s + 1), material);
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      add_triangle(level, at(r, s), at(r + 1, s), at(r + 1, s + 1), material);
      add_triangle(level, at(r, s), at(r + 1, s + 1), at(r, s + 1), material);
    }
  return mesh;
}

Mesh make_box(const ParamSet& params, std::size_t max_triangles) {
  Mesh mesh = single_level();
  const glm::vec3 lo = checked_point(params, "min", glm::vec3(-0.5f)), hi = checked_point(params, "max", glm::vec3(0.5f));
  if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) throw ParamError("max", "expected max > min on every axis");
  const int n = params.integer("subdivisions", 1, 1, 1024);
  const bool inward = params.boolean("inward", false);
  check_budget(12.0 * n * n, max_triangles);
  const std::uint32_t material = add_material(mesh, params, "default");
  auto corner = [&](int x, int y, int z) { return glm::vec3(x ? hi.x : lo.x, y ? hi.y : lo.y, z ? hi.z : lo.z); };
  // Each face counter-clockwise seen from outside.
  const int faces[6][4][3] = {{{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}, {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},
                              {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}}, {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},
                              {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}, {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}};
  for (const auto& f : faces) {
    glm::vec3 p[4];
    for (int k = 0; k < 4; ++k) {
      const auto& c = f[inward ? 3 - k : k];
      p[k] = corner(c[0], c[1], c[2]);
    }
    add_patch(mesh, mesh.levels[0], p, n, material);
  }
  return mesh;
}

Mesh make_sphere(const ParamSet& params, std::size_t max_triangles) {
  const glm::vec3 centre = checked_point(params, "centre", glm::vec3(0));
  const double radius = params.number("radius", 1.0, 1e-6, kBig);
  const glm::vec3 scale = params.vec3("scale", glm::vec3(1));
  if (!(scale.x > 0 && scale.y > 0 && scale.z > 0)) throw ParamError("scale", "expected a positive scale on every axis");
  const int segments = params.integer("segments", 32, 3, 4096);
  const int rings = params.integer("rings", 16, 2, 4096);
  const bool inward = params.boolean("inward", false);
  const int levels = ellipsoid_levels(params, segments, rings);
  check_budget(2.0 * segments * (rings - 1) * 4.0 / 3.0, max_triangles);
  Mesh mesh = with_levels(levels);
  const std::uint32_t material = add_material(mesh, params, "default");
  add_ellipsoid(mesh, centre, float(radius) * scale, segments, rings, levels, inward, material);
  if (levels > 1) measure_level_errors(mesh);
  return mesh;
}

// ---- Terrain --------------------------------------------------------------------------------
struct Terrain {
  double size, amplitude, valley_depth, feature;
  std::uint64_t seed;
  explicit Terrain(const ParamSet& p)
      : size(p.number("size", 2000.0, 1.0, kBig)),
        amplitude(p.number("amplitude", 120.0, 0.0, kBig)),
        valley_depth(p.number("valley_depth", 150.0, 0.0, kBig)),
        feature(p.number("feature_size", 400.0, 1e-3, kBig)),
        seed(static_cast<std::uint64_t>(p.integer("seed", 1, 0, 1 << 30))) {}

  // Smooth value noise on the integer lattice, quintic fade, in [0, 1).
  double noise(double x, double z, std::uint64_t octave) const {
    const double fx = std::floor(x), fz = std::floor(z);
    const auto ix = static_cast<std::int64_t>(fx), iz = static_cast<std::int64_t>(fz);
    auto fade = [](double t) { return t * t * t * (t * (t * 6 - 15) + 10); };
    const double u = fade(x - fx), v = fade(z - fz);
    auto h = [&](std::int64_t a, std::int64_t b) { return hash01(seed * 131 + octave, a, b); };
    const double a = h(ix, iz) + (h(ix + 1, iz) - h(ix, iz)) * u;
    const double b = h(ix, iz + 1) + (h(ix + 1, iz + 1) - h(ix, iz + 1)) * u;
    return a + (b - a) * v;
  }

  // Five octaves of noise for hills, plus a parabolic valley running along x.
  double height(double x, double z) const {
    double h = 0, scale = 1.0 / feature, weight = 1.0, total = 0;
    for (std::uint64_t o = 0; o < 5; ++o) {
      h += weight * (noise(x * scale, z * scale, o) - 0.5);
      total += weight;
      weight *= 0.5;
      scale *= 2.0;
    }
    const double across = 2.0 * z / size;  // -1 .. 1 over the terrain
    return amplitude * 2.0 * h / total + valley_depth * (across * across - 1.0 / 3.0);
  }
};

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

  // Levels (DESIGN-NOTES section 3, with points of their own): a quadtree over the planting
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

Mesh make_clouds(const ParamSet& params, std::size_t max_triangles) {
  const int count = params.integer("count", 5, 0, 4096);
  const double extent = params.number("extent", 1600.0, 0.0, kBig);
  const double altitude = params.number("altitude", 450.0, -kBig, kBig);
  const double min_radius = params.number("min_radius", 80.0, 1e-3, kBig);
  const double max_radius = params.number("max_radius", 200.0, min_radius, kBig);
  const int segments = params.integer("segments", 16, 4, 1024);
  const std::uint64_t seed = static_cast<std::uint64_t>(params.integer("seed", 3, 0, 1 << 30));
  const int levels = ellipsoid_levels(params, segments, segments / 2);
  check_budget(2.0 * count * segments * (segments / 2 - 1) * 4.0 / 3.0, max_triangles);
  Mesh mesh = with_levels(levels);
  const std::uint32_t material = add_material(mesh, params, "cloud");
  for (int k = 0; k < count; ++k) {
    const glm::vec3 centre(float(extent * (hash01(seed, k, 0) - 0.5)), float(altitude + 0.2 * max_radius * hash01(seed, k, 1)),
                           float(extent * (hash01(seed, k, 2) - 0.5)));
    const float r = float(min_radius + (max_radius - min_radius) * hash01(seed, k, 3));
    add_ellipsoid(mesh, centre, glm::vec3(r * 1.4f, r * 0.45f, r), segments, segments / 2, levels, false, material);
  }
  if (levels > 1) measure_level_errors(mesh);
  return mesh;
}

}  // namespace

const std::vector<Generator>& generators() {
  static const std::vector<Generator> all{
      {"quad", "p0..p3 (corners, counter-clockwise from the front), subdivisions=1, levels=1, material; each coarser level has half the cells per side", make_quad},
      {"disk", "centre, normal=[0,1,0], radius=1, segments=32, rings=4, material", make_disk},
      {"box", "min, max, subdivisions=1, inward=false, material", make_box},
      {"sphere",
       "centre, radius=1, scale=[1,1,1], segments=32, rings=16, inward=false, levels=1, material; each coarser level "
       "halves segments and rings",
       make_sphere},
      {"heightfield",
       "size=2000, amplitude=120, valley_depth=150, feature_size=400, seed=1, base_cells=45, levels=4, material; "
       "(base_cells * 2^(levels-1))^2 * 2 triangles at the finest level, a triangle-linked LOD hierarchy",
       make_heightfield},
      {"foliage",
       "the heightfield's terrain parameters, count=2000, card_width=1.5, card_height=2, margin=50, "
       "placement_seed=7, levels=1, lighting_angle=0.25, material; each coarser level stands in for runs of four "
       "cards by an upright triangle of their area, and lights them where its stand-ins are lighting_angle "
       "radians apart (0: where its geometry refines)",
       make_foliage},
      {"clouds",
       "count=5, extent=1600, altitude=450, min_radius=80, max_radius=200, segments=16, seed=3, levels=1, material; "
       "each coarser level halves the segments",
       make_clouds},
  };
  return all;
}

Mesh generate(std::string_view name, const ParamSet& params, std::size_t max_triangles) {
  for (const Generator& g : generators()) {
    if (g.name != name) continue;
    Mesh mesh = g.make(params, max_triangles);
    params.reject_unused(fmt::format("generator '{}'", name));
    mesh.source = fmt::format("generator:{}", name);
    if (std::string why = validate(mesh); !why.empty())
      throw SceneError(fmt::format("generator '{}' made an invalid mesh ({}): the parameters are out of its range", name, why));
    return mesh;
  }
  std::string known;
  for (const Generator& g : generators()) known += (known.empty() ? "" : ", ") + std::string(g.name);
  throw SceneError(fmt::format("unknown generator '{}' (known: {})", name, known));
}

}  // namespace nusselt::scene
