// The content import tool's way in: a triangle mesh file (OBJ, PLY, STL, OFF, glTF 2.0) read
// into a single-level scene::Mesh that passes validate(Mesh). Degenerate triangles are dropped,
// missing or unusable normals are computed from the faces (area-weighted), points are split
// where materials meet (each lit point has one material), albedos of 1 or more are clamped to
// 0.99 with a warning (docs/bounces.md), and unreferenced vertices are dropped.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "engine/scene/mesh.h"

namespace nusselt::content {

struct ImportOptions {
  float metres_per_unit = 1.0f;  // glTF is in metres; OBJ, PLY, STL and OFF carry no unit
};

struct ImportResult {
  scene::Mesh mesh;
  std::vector<std::string> warnings;  // what was repaired, for the user
};

// True for the extensions import_mesh_file reads.
bool is_importable(const std::filesystem::path& file);

// Throws scene::SceneError naming the file and what is wrong with it.
ImportResult import_mesh_file(const std::filesystem::path& file, const ImportOptions& options = {});

}  // namespace nusselt::content
