// The flattened tables as files, for tools outside the engine (the Python harness reads them
// with numpy): one .npy per table, with the structured dtypes of shaders/gpu_layout.h, and
// flat.json with the tables' file names, the background, the instances, the material ids, the
// view hierarchy's roots, every instance's coarsest and finest walk roots (walk_roots.h) and the
// radiance tolerance of flat patches' refinement.
//
//   points.CRC.npy  triangles.CRC.npy  children.CRC.npy  levels.CRC.npy  materials.CRC.npy
//   nudges.CRC.npy  nodes.CRC.npy  shaded.CRC.npy  shading_samples.CRC.npy  flat.json
//
// CRC is each file's CRC-32: a new flattening never overwrites the tables the current flat.json
// names, and flat.json's rename is the commit point, so an interrupted write leaves the previous
// scene loadable; the tables it no longer names are removed after it.
#pragma once
#include <filesystem>

#include "engine/scene/flatten.h"

namespace nusselt::scene {

// Creates `folder` if needed and writes every file atomically; throws SceneError.
void write_flat_scene(const FlatScene& scene, const std::filesystem::path& folder);

}  // namespace nusselt::scene
