// OBJ, PLY, STL and OFF through OpenMesh. Polygons are triangulated by OpenMesh; OBJ material
// colours (Kd) arrive as face colours and become one material each; vertex colours are 8-bit
// sRGB and are linearized.
#pragma once
#include <filesystem>

#include "import/imported_mesh.h"

namespace nusselt::content {

// Throws scene::SceneError if OpenMesh cannot read the file.
ImportedMesh read_with_openmesh(const std::filesystem::path& file);

}  // namespace nusselt::content
