// The invariants of a level-of-detail hierarchy that the kernel's walk relies on (docs/lod.md),
// checked by validate(Mesh) for every mesh from every source: files, the importer, the builder and
// the generators.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "engine/lod/lod_level.h"

namespace nusselt::lod {

// Empty if `levels` is a hierarchy the kernel can walk, else the first violation, with the level
// and index it concerns: at least one and at most NU_MAX_LOD_LEVELS levels, distances finite and
// >= 0, point and material indices below `point_count` and `material_count`, no child ranges on
// the finest level and one per triangle above it, each non-empty, and every triangle of a level
// below the coarsest the child of exactly one triangle of the level above.
std::string validate_levels(const std::vector<LodLevel>& levels, std::size_t point_count, std::size_t material_count);

}  // namespace nusselt::lod
