// From a reader's ImportedMesh to a valid single-level scene::Mesh.
#include "content/import/mesh_import.h"

#include <cctype>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "content/import/gltf_reader.h"
#include "content/import/obj_reader.h"
#include "content/import/openmesh_reader.h"
#include "engine/scene/scene_error.h"

namespace nusselt::content {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

scene::Mesh build(ImportedMesh in, const std::filesystem::path& file, const ImportOptions& options,
                  std::vector<std::string>& warnings) {
  const std::string label = file.string();
  if (!(std::isfinite(options.metres_per_unit) && options.metres_per_unit > 0))
    throw scene::SceneError(fmt::format("{}: metres per unit must be positive, got {}", label, options.metres_per_unit));
  for (glm::vec3& p : in.positions) p *= options.metres_per_unit;

  // Materials: admissible, albedo clamped below 1, ids unique.
  std::map<std::string, int> seen;
  for (scene::Material& m : in.materials) {
    if (int n = seen[m.id]++; n > 0) m.id = fmt::format("{}_{}", m.id, n);
    const glm::vec3 before = m.albedo;
    m.albedo = glm::clamp(m.albedo, glm::vec3(0.0f), glm::vec3(0.99f));
    if (m.albedo != before)
      warnings.push_back(fmt::format("material '{}': albedo ({}, {}, {}) clamped to [0, 0.99] so that bounces converge",
                                     m.id, before.x, before.y, before.z));
    if (!finite(m.emission)) m.emission = glm::vec3(0.0f);
    m.emission = glm::max(m.emission, glm::vec3(0.0f));
    if (std::string why = scene::validate(m); !why.empty())
      throw scene::SceneError(fmt::format("{}: material '{}': {}", label, m.id, why));
  }

  // Triangles: indices in range, finite positions, non-zero area.
  std::vector<std::size_t> kept;
  std::vector<glm::vec3> face_normal_sum(in.positions.size(), glm::vec3(0.0f));
  std::size_t degenerate = 0, not_finite = 0;
  if (in.triangles.empty())
    throw scene::SceneError(in.positions.empty()
                                ? fmt::format("{}: an empty mesh (no vertices, no faces)", label)
                                : fmt::format("{}: no faces: {} vertices and no triangle (points or lines only?), no "
                                              "surface to light", label, in.positions.size()));
  for (std::size_t t = 0; t < in.triangles.size(); ++t) {
    const auto& v = in.triangles[t];
    for (std::uint32_t i : v)
      if (i >= in.positions.size())
        throw scene::SceneError(fmt::format("{}: triangle {} uses vertex {} of {}", label, t, i, in.positions.size()));
    if (in.triangle_materials[t] >= in.materials.size())
      throw scene::SceneError(fmt::format("{}: triangle {} uses material {} of {}", label, t, in.triangle_materials[t],
                                          in.materials.size()));
    const glm::vec3 a = in.positions[v[0]], b = in.positions[v[1]], c = in.positions[v[2]];
    const glm::vec3 n = glm::cross(b - a, c - a);  // twice the area, along the front normal
    if (!finite(a) || !finite(b) || !finite(c) || !finite(n) || glm::length(n) == 0.0f) {
      ++degenerate;
      if (!finite(a) || !finite(b) || !finite(c)) ++not_finite;
      continue;
    }
    kept.push_back(t);
    for (std::uint32_t i : v) face_normal_sum[i] += n;
  }
  if (degenerate) warnings.push_back(fmt::format("{} degenerate triangles (zero area or not finite) dropped", degenerate));
  if (kept.empty())
    throw scene::SceneError(fmt::format("{}: no triangle with a non-zero area: all {} are degenerate{}", label, degenerate,
                                        not_finite ? fmt::format(" ({} with non-finite vertex positions)", not_finite) : ""));

  // Points: one per (vertex, material), so that each lit point has one material.
  scene::Mesh mesh;
  mesh.name = file.stem().string();
  mesh.source = "import:" + file.filename().string();
  mesh.materials = in.materials;
  mesh.levels.emplace_back();
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> point_of;
  std::size_t recomputed = 0;
  for (std::size_t t : kept) {
    const std::uint32_t material = in.triangle_materials[t];
    scene::MeshTriangle tri{{}, material};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = in.triangles[t][k];
      auto [it, added] = point_of.emplace(std::make_pair(v, material), 0u);
      if (added) {
        // Normalized in double: a file's normal may be tiny or huge, where float's length fails.
        glm::dvec3 normal = v < in.normals.size() ? glm::dvec3(in.normals[v]) : glm::dvec3(0.0);
        double length = glm::length(normal);
        if (!(std::isfinite(length) && length > 1e-20)) {
          normal = glm::dvec3(face_normal_sum[v]);
          length = glm::length(normal);
          ++recomputed;
        }
        if (!(std::isfinite(length) && length > 0))  // faces around the vertex cancel out
          normal = glm::dvec3(glm::cross(in.positions[in.triangles[t][1]] - in.positions[in.triangles[t][0]],
                                         in.positions[in.triangles[t][2]] - in.positions[in.triangles[t][0]])),
          length = glm::length(normal);
        const glm::vec3 colour = v < in.colours.size() && finite(in.colours[v]) ? glm::max(in.colours[v], glm::vec3(0.0f))
                                                                                 : glm::vec3(1.0f);
        it->second = mesh.points.add(in.positions[v], glm::vec3(normal / length), material, colour);
      }
      tri.v[k] = it->second;
    }
    mesh.levels[0].triangles.push_back(tri);
  }
  if (recomputed && !in.normals.empty())
    warnings.push_back(fmt::format("{} vertex normals were missing or zero and were computed from the faces", recomputed));
  if (std::string why = scene::validate(mesh); !why.empty())
    throw scene::SceneError(fmt::format("{}: the imported mesh is not valid: {}", label, why));
  return mesh;
}

}  // namespace

float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

MeshFileFormat mesh_file_format(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".obj") return MeshFileFormat::Obj;
  if (ext == ".ply") return MeshFileFormat::Ply;
  if (ext == ".stl") return MeshFileFormat::Stl;
  if (ext == ".off") return MeshFileFormat::Off;
  if (ext == ".gltf") return MeshFileFormat::Gltf;
  if (ext == ".glb") return MeshFileFormat::Glb;
  return MeshFileFormat::None;
}

bool is_importable(const std::filesystem::path& file) { return mesh_file_format(file) != MeshFileFormat::None; }

ImportResult import_mesh_file(const std::filesystem::path& file, const ImportOptions& options) {
  if (!is_importable(file))
    throw scene::SceneError(fmt::format("{}: not a mesh format the importer reads (OBJ, PLY, STL, OFF, glTF)", file.string()));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw scene::SceneError(fmt::format("{}: no such file", file.string()));
  const MeshFileFormat format = mesh_file_format(file);
  ImportedMesh in = format == MeshFileFormat::Gltf || format == MeshFileFormat::Glb ? read_gltf(file)
                    : format == MeshFileFormat::Obj                                  ? read_obj(file)
                                                                                     : read_with_openmesh(file);
  ImportResult result;
  result.warnings = in.warnings;
  result.mesh = build(std::move(in), file, options, result.warnings);
  return result;
}

}  // namespace nusselt::content
