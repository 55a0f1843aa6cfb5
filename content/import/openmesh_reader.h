// PLY, STL and OFF through OpenMesh (OBJ goes through obj_reader.h, which reads MTL emission).
// Polygons are triangulated by OpenMesh; face colours become one material each; vertex colours
// are 8-bit sRGB and are linearized.
#pragma once
#include <filesystem>

#include "content/import/imported_mesh.h"

namespace nusselt::content {

// Throws scene::SceneError if OpenMesh cannot read the file.
ImportedMesh read_with_openmesh(const std::filesystem::path& file);

}  // namespace nusselt::content
