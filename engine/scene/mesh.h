// A mesh as Nusselt lights it: one point table shared by every level of detail, and per level a
// triangle list into it, with a contiguous child range in the next level for every triangle above
// the finest level (DESIGN-NOTES section 3). Level 0 is the coarsest, the last level the source.
// Materials are indices into the mesh's own material table.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/scene/material.h"

namespace nusselt::scene {

struct Bounds {
  glm::vec3 min{0.0f}, max{0.0f};
  bool empty = true;

  void extend(const glm::vec3& p);
  void extend(const Bounds& b);
  bool operator==(const Bounds& other) const;
};

struct MeshPoints {
  std::vector<glm::vec3> positions;  // metres, object space
  std::vector<glm::vec3> normals;    // unit length
  std::vector<glm::vec3> colours;    // linear RGB multiplier of the material's albedo (1 = none)
  std::vector<std::uint32_t> materials;

  std::size_t size() const { return positions.size(); }
  // Appends a point; returns its index.
  std::uint32_t add(const glm::vec3& position, const glm::vec3& normal, std::uint32_t material,
                    const glm::vec3& colour = glm::vec3(1.0f));
};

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

struct Mesh {
  std::string name;
  std::string source;  // where it came from: a generator call, an imported file
  std::vector<Material> materials;
  MeshPoints points;
  std::vector<LodLevel> levels;  // at least one

  const LodLevel& finest() const { return levels.back(); }
  std::size_t triangle_count() const;  // over all levels
  Bounds bounds() const;
};

// The distance below which a level with this geometric error must be refined: where the error
// would subtend more than about one pixel of a 32 x 32 view. A pixel near the view's zenith
// spans 2/32 of the unit disk, about 1/16 rad, so the threshold is 16 times the error.
float distance_threshold_for(float geometric_error);
// Metres: where the lighting moves to a level finer than `level` (LodLevel::lighting_distance
// where it is set, at most the distance_threshold; else the distance_threshold).
float lighting_distance_of(const LodLevel& level);

// Distance from p to triangle (a, b, c), by the closest point's Voronoi region (Ericson,
// Real-Time Collision Detection, 5.1.5).
double point_triangle_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);
// Barycentric weights of the point of triangle (a, b, c) closest to p: each in [0, 1], summing
// to 1 (Ericson, Real-Time Collision Detection, 5.1.5). A degenerate triangle gives its nearest
// vertex or edge point.
glm::vec3 closest_point_weights(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

// Sets the geometric error of every level above the finest, the largest distance of a finest-level
// point below one of its triangles (through the child ranges) from that triangle, an upper bound on
// the finest surface's distance from the level, and its distance threshold from it; the finest
// level gets 0 and 0. For generators whose levels are linked but whose error has no closed form.
void measure_level_errors(Mesh& mesh);

// Empty if `mesh` satisfies every invariant the kernel relies on, else the first violation, with
// the level and index it concerns: array sizes agree, indices and materials are in range,
// positions and normals are finite, normals have unit length (within 1e-3), child ranges are
// non-empty and give every triangle of the next level exactly one parent, thresholds are finite
// and >= 0, at most NU_MAX_LOD_LEVELS levels, and every material is admissible.
std::string validate(const Mesh& mesh);

}  // namespace nusselt::scene
