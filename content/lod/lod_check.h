// `nusselt import --check`: every invariant a mesh set's LOD hierarchy must keep, checked and
// tabulated: validate(Mesh) (indices, materials, contiguous non-empty child ranges, exactly one
// parent for every triangle below the coarsest level), coarser levels no larger than finer ones
// with a refinement distance, coarse levels that use only points the finest level uses, and per level its triangles, geometric error and refinement
// distance.
#pragma once
#include <string>
#include <vector>

#include "engine/scene/mesh.h"

namespace nusselt::content {

struct LevelRow {
  std::size_t triangles = 0;
  float geometric_error = 0, distance_threshold = 0;
};

struct LodCheck {
  std::vector<std::string> problems;  // empty: every invariant holds
  std::vector<LevelRow> levels;       // coarsest first
};

LodCheck check_lod(const scene::Mesh& mesh);

}  // namespace nusselt::content
