// The flattened tables as files, for tools outside the engine (the Python harness reads them
// with numpy): one .npy per table, with the structured dtypes of shaders/gpu_layout.h, and
// flat.json with the background, the instances, the material ids and the view hierarchy's roots.
//
//   points.npy  triangles.npy  children.npy  levels.npy  materials.npy  nudges.npy  nodes.npy
//   flat.json
#pragma once
#include <filesystem>

#include "scene/flatten.h"

namespace nusselt::scene {

// Creates `folder` if needed and writes every file atomically; throws SceneError.
void write_flat_scene(const FlatScene& scene, const std::filesystem::path& folder);

}  // namespace nusselt::scene
