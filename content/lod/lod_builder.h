// The LOD hierarchy of one mesh (docs/lod.md): the source is the finest level;
// each coarser level comes from OpenVDB (mesh -> narrow-band level set -> iso-surface at twice the
// previous voxel size) for closed meshes, or from meshoptimizer's simplification (which keeps
// original vertices) for open or thin ones (foliage cards, a terrain sheet); it is reduced to a
// triangle budget, its vertices are snapped to the source's points (every level indexes the one
// point table), degenerate and duplicate triangles are dropped, and fronts are turned to agree
// with the points' normals. Linking gives every triangle of level l + 1 exactly one parent in
// level l (the nearest by centroid, then childless parents take a child from a neighbour that
// has several) and reorders each level so that children are contiguous. Each level's geometric
// error is a two-sided Hausdorff-style distance to the source, and its refinement distance keeps
// that error under a pixel at R = 32 (lod::distance_threshold_for, engine/lod/refinement.h).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "engine/scene/mesh.h"

namespace nusselt::content {

struct LodOptions {
  int levels = 4;              // total, the source included (1 = the source alone)
  float budget_ratio = 4.0f;   // triangles of level l+1 per triangle of level l (at most)
  float voxel_size = 0.0f;     // of the finest remeshed level, metres; 0: the source's mean edge length
  float adaptivity = 0.0f;     // OpenVDB's volumeToMesh adaptivity in [0, 1]
  // Called with (what is being done, steps done, steps in all).
  std::function<void(const std::string&, int, int)> progress;
};

enum class LodPath { Single, LevelSet, Simplification };

struct LodReport {
  LodPath path = LodPath::Single;  // of the coarsest level (where a mesh switched, the later path)
  std::string why;                 // why (closed, open edges, thin for the level set's voxels, ...)
  std::vector<std::size_t> triangles;  // per level, coarsest first
  std::vector<LodPath> paths;          // per level, coarsest first (Single for the source)
  std::string summary() const;         // e.g. "level 0 simplification, levels 1-2 OpenVDB level set"
};

// Builds the levels of a single-level mesh (as the importer makes them). Throws
// std::invalid_argument for bad options and scene::SceneError if the result fails validate(Mesh).
scene::Mesh build_lod(const scene::Mesh& source, const LodOptions& options, LodReport* report = nullptr);

// Whether every edge of the triangles is shared by exactly two of them, in opposite directions
// (points at the same position counting as one).
bool is_closed(const std::vector<scene::MeshTriangle>& triangles, const std::vector<glm::vec3>& positions);

std::string_view path_name(LodPath path);

}  // namespace nusselt::content
