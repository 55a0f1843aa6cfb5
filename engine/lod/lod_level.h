// The data of a level-of-detail hierarchy (docs/lod.md): per level a triangle list into the one
// point table its mesh shares across levels, and for every triangle above the finest level a
// contiguous range of children in the next level. Level 0 is the coarsest.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace nusselt::lod {

struct MeshTriangle {
  std::array<std::uint32_t, 3> v;  // counter-clockwise seen from the front
  std::uint32_t material;
  bool operator==(const MeshTriangle& other) const { return v == other.v && material == other.material; }
};

struct ChildRange {
  std::uint32_t first = 0, count = 0;  // indices into the next level's triangles
  bool operator==(const ChildRange& other) const { return first == other.first && count == other.count; }
};

struct LodLevel {
  std::vector<MeshTriangle> triangles;
  std::vector<ChildRange> children;  // one per triangle; empty on the finest level
  float distance_threshold = 0.0f;   // metres; refine closer than this (0 on the finest level)
  float geometric_error = 0.0f;      // metres
  // Metres: the lighting detail a level drops, as a length that refines like a geometric error
  // (a flat patch's coarse levels are exact in shape: their cells' size sets where they refine);
  // a triangle refines by the larger of the two. 0 where the generator does not set it.
  float shading_error = 0.0f;
  // Metres: where the scheduler moves the lighting to a finer level (gi/update_scheduler.h), when
  // that is nearer than distance_threshold (where the geometry refines): a level whose geometry a
  // view must keep to a distance may still light what it stands for from farther away (foliage's
  // stand-ins). 0: where the geometry refines.
  float lighting_distance = 0.0f;
};

}  // namespace nusselt::lod
