// Mesh invariants and bounds.
#include "engine/scene/mesh.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace nusselt::scene {
namespace {
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

void Bounds::extend(const glm::vec3& p) {
  min = empty ? p : glm::min(min, p);
  max = empty ? p : glm::max(max, p);
  empty = false;
}

void Bounds::extend(const Bounds& b) {
  if (b.empty) return;
  extend(b.min);
  extend(b.max);
}

bool Bounds::operator==(const Bounds& o) const {
  return empty == o.empty && (empty || (min == o.min && max == o.max));
}

std::uint32_t MeshPoints::add(const glm::vec3& position, const glm::vec3& normal, std::uint32_t material,
                              const glm::vec3& colour) {
  positions.push_back(position);
  normals.push_back(normal);
  colours.push_back(colour);
  materials.push_back(material);
  return static_cast<std::uint32_t>(positions.size() - 1);
}

std::size_t Mesh::triangle_count() const {
  std::size_t n = 0;
  for (const LodLevel& level : levels) n += level.triangles.size();
  return n;
}

Bounds Mesh::bounds() const {
  Bounds b;
  for (const glm::vec3& p : points.positions) b.extend(p);
  return b;
}

float distance_threshold_for(float geometric_error) { return 16.0f * geometric_error; }

float lighting_distance_of(const LodLevel& level) {
  return level.lighting_distance > 0 ? std::min(level.lighting_distance, level.distance_threshold)
                                     : level.distance_threshold;
}

glm::vec3 closest_point_weights(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  // The Voronoi regions of the vertices, then of the edges, then the face (Ericson 5.1.5), with
  // the weights instead of the point.
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f) return {1, 0, 0};
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3) return {0, 1, 0};
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) {
    const float v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6) return {0, 0, 1};
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) {
    const float w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f) {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const float sum = va + vb + vc;
  if (!(sum > 0.0f)) return {1, 0, 0};  // degenerate: every region test failed on rounding
  const float v = vb / sum, w = vc / sum;
  return {1 - v - w, v, w};
}

// Distance from p to triangle (a, b, c), by the closest point's Voronoi region (Ericson,
// Real-Time Collision Detection, 5.1.5).
double point_triangle_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::length(ap);
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::length(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::length(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const double denom = 1.0 / (va + vb + vc);
  return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}


void measure_level_errors(Mesh& mesh) {
  const std::size_t finest = mesh.levels.size() - 1;
  auto position = [&](std::uint32_t v) { return glm::dvec3(mesh.points.positions[v]); };
  for (std::size_t l = 0; l < finest; ++l) {
    double error = 0;
    LodLevel& level = mesh.levels[l];
    for (std::size_t t = 0; t < level.triangles.size(); ++t) {
      const MeshTriangle& tri = level.triangles[t];
      const glm::dvec3 a = position(tri.v[0]), b = position(tri.v[1]), c = position(tri.v[2]);
      // Every finest triangle below t.
      std::vector<std::pair<std::size_t, std::uint32_t>> stack{{l, static_cast<std::uint32_t>(t)}};
      while (!stack.empty()) {
        const auto [k, u] = stack.back();
        stack.pop_back();
        if (k == finest) {
          for (const std::uint32_t v : mesh.levels[finest].triangles[u].v)
            error = std::max(error, point_triangle_distance(position(v), a, b, c));
          continue;
        }
        const ChildRange r = mesh.levels[k].children[u];
        for (std::uint32_t child = r.first; child < r.first + r.count; ++child) stack.emplace_back(k + 1, child);
      }
    }
    level.geometric_error = float(error);
    level.distance_threshold = distance_threshold_for(level.geometric_error);
  }
  mesh.levels[finest].geometric_error = 0;
  mesh.levels[finest].distance_threshold = 0;
}

std::string validate(const Mesh& mesh) {
  const MeshPoints& pts = mesh.points;
  const std::size_t n = pts.size();
  if (pts.normals.size() != n || pts.colours.size() != n || pts.materials.size() != n)
    return fmt::format("point arrays disagree in size: {} positions, {} normals, {} colours, {} materials", n,
                       pts.normals.size(), pts.colours.size(), pts.materials.size());
  if (n > 0xfffffffeu) return fmt::format("{} points: more than a 32-bit index can address", n);
  if (mesh.materials.empty() && n > 0) return "the mesh has points but no materials";
  for (std::size_t i = 0; i < mesh.materials.size(); ++i)
    if (std::string why = validate(mesh.materials[i]); !why.empty())
      return fmt::format("material {} ('{}'): {}", i, mesh.materials[i].id, why);
  const std::size_t material_count = mesh.materials.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(pts.positions[i])) return fmt::format("point {}: position is not finite", i);
    if (!finite(pts.normals[i]) || std::abs(glm::length(pts.normals[i]) - 1.0f) > 1e-3f)
      return fmt::format("point {}: normal ({}, {}, {}) is not of unit length", i, pts.normals[i].x, pts.normals[i].y,
                         pts.normals[i].z);
    const glm::vec3& c = pts.colours[i];
    if (!finite(c) || c.x < 0 || c.y < 0 || c.z < 0) return fmt::format("point {}: colour is not finite and >= 0", i);
    if (pts.materials[i] >= material_count)
      return fmt::format("point {}: material {} but the mesh has {} materials", i, pts.materials[i], material_count);
  }
  if (mesh.levels.empty()) return "the mesh has no level";
  if (mesh.levels.size() > NU_MAX_LOD_LEVELS)
    return fmt::format("{} levels, at most {} are supported", mesh.levels.size(), NU_MAX_LOD_LEVELS);
  for (std::size_t l = 0; l < mesh.levels.size(); ++l) {
    const LodLevel& level = mesh.levels[l];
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
    const bool finest = l + 1 == mesh.levels.size();
    if (finest) {
      if (!level.children.empty()) return fmt::format("level {} is the finest but has child ranges", l);
      continue;
    }
    if (level.children.size() != level.triangles.size())
      return fmt::format("level {}: {} child ranges for {} triangles", l, level.children.size(),
                         level.triangles.size());
    const std::size_t next = mesh.levels[l + 1].triangles.size();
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

}  // namespace nusselt::scene
