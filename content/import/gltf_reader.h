// glTF 2.0 (.gltf and .glb) through tinygltf: the default scene's node hierarchy with every
// node's transform applied, triangle primitives, materials from the metallic-roughness base
// colour (albedo), emissiveFactor (times KHR_materials_emissive_strength) and alpha mode BLEND
// (transparent, opacity = base alpha). Every accessor is bounds-checked against its buffer view
// and buffer before it is read (tinygltf does not); textures are not decoded.
#pragma once
#include <filesystem>

#include "content/import/imported_mesh.h"

namespace nusselt::content {

// Throws scene::SceneError naming the file and the bad element (e.g. "accessor 3").
ImportedMesh read_gltf(const std::filesystem::path& file);

}  // namespace nusselt::content
