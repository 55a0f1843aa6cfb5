// The primitive shapes: quads and flat patches with nested levels, disks, boxes, latitude-longitude
// spheres with nested levels, and cloud blobs (ellipsoids).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "engine/scene/generators/generator_kit.h"
#include "engine/scene/generators/generators.h"

namespace nusselt::scene::procedural {
namespace {

// A flat patch's coarse cell refines where its diagonal spans more than 1 / this many pixels of
// an R = 32 view (add_patch_levels).
constexpr float kPatchShadingError = 0.5f;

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

}  // namespace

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

}  // namespace nusselt::scene::procedural
