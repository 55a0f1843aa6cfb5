// Mesh invariants and bounds.
#include "engine/scene/mesh.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "engine/lod/invariants.h"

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

void measure_level_errors(Mesh& mesh) { lod::measure_level_errors(mesh.points.positions, mesh.levels); }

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
  return lod::validate_levels(mesh.levels, n, material_count);
}

}  // namespace nusselt::scene
