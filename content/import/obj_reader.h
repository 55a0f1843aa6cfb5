// OBJ (+ MTL) through tinyobjloader: polygons triangulated, every `usemtl` group its own
// material with Kd as albedo and Ke as emitted radiance (a material library the file names but
// that is missing is a warning, its groups get a default grey), vertex colours (the xyzrgb
// extension) linearized from sRGB.
#pragma once
#include <filesystem>

#include "content/import/imported_mesh.h"

namespace nusselt::content {

// Throws scene::SceneError naming the file (and tinyobjloader's message) if it cannot be read.
ImportedMesh read_obj(const std::filesystem::path& file);

}  // namespace nusselt::content
