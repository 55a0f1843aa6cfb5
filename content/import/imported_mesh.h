// What a file reader hands to the importer: triangles with the file's own indexing, materials,
// and optional per-vertex normals and colours, before any of Nusselt's checks. Readers (one per
// file family) fill it; mesh_import.cpp turns it into a valid scene::Mesh.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/scene/material.h"

namespace nusselt::content {

struct ImportedMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // per vertex, or empty: computed from the faces
  std::vector<glm::vec3> colours;  // per vertex linear RGB, or empty: white
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> triangle_materials;  // parallel to triangles
  std::vector<scene::Material> materials;         // at least one when there are triangles
  std::vector<std::string> warnings;
};

// 8-bit sRGB-encoded channel -> linear (files store vertex colours encoded).
float srgb_to_linear(float encoded);

// The file formats the importer reads, told by the file's extension in any case (exporters write
// ".STL" as often as ".stl").
enum class MeshFileFormat { None, Obj, Ply, Stl, Off, Gltf, Glb };
MeshFileFormat mesh_file_format(const std::filesystem::path& file);

}  // namespace nusselt::content
