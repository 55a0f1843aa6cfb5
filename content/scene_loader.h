// One way in for every command that takes a SCENE argument: a built-in scene's name, a scene
// file (.json, whose meshes may be mesh sets or OBJ/PLY/STL/OFF/glTF files), a binary mesh set
// (.numeta), or a mesh file that the importer reads (materials taken from it). A single mesh is
// lit as one instance at the origin.
#pragma once
#include <string>

#include "engine/scene/scene.h"

namespace nusselt::content {

// Throws scene::SceneError saying what SCENE was taken for and why it failed.
scene::Scene load_scene(const std::string& spec);

}  // namespace nusselt::content
