// Linking two levels (docs/lod.md): given each triangle's parent in the coarser level, the order
// that makes every parent's children contiguous, and each parent's child range in that order. The
// content tool's builder chooses parents by nearest centroid, the generators' grids by
// construction; both link through here.
#pragma once
#include <cstdint>
#include <vector>

#include "engine/lod/lod_level.h"

namespace nusselt::lod {

struct Links {
  std::vector<std::uint32_t> order;  // the finer level's triangles, by parent (stable within one)
  std::vector<ChildRange> ranges;    // per parent, into `order`
};

// `parent[c]` is the parent of finer triangle c, below `parent_count`. A parent without children
// gets an empty range, which validate_levels refuses: the caller gives every parent one.
Links link_by_parent(const std::vector<std::uint32_t>& parent, std::size_t parent_count);

}  // namespace nusselt::lod
