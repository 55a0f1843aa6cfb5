// One way in for every command that takes a SCENE argument: a built-in scene's name, a scene
// file (.json), or a binary mesh set (.numeta, lit as one instance at the origin).
#pragma once
#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace nusselt::scene {

// Throws SceneError saying what SCENE was taken for and why it failed.
Scene load_scene(const std::string& spec);

// Writes `scene` as the scene file `json_path`. With `mesh_sets`, every mesh is also written as
// a binary mesh set into the folder "<stem>_meshes" beside it and the file refers to those;
// otherwise meshes are written as their generator calls. Throws SceneError.
void export_scene(const Scene& scene, const std::filesystem::path& json_path, bool mesh_sets);

}  // namespace nusselt::scene
