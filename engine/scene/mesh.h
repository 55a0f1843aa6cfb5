// A mesh as Nusselt lights it: one point table shared by every level of detail, and per level a
// triangle list into it, with a contiguous child range in the next level for every triangle above
// the finest level (docs/lod.md). Level 0 is the coarsest, the last level the source.
// Materials are indices into the mesh's own material table.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/lod/closest_point.h"
#include "engine/lod/lod_level.h"
#include "engine/lod/refinement.h"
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

// The level types live with the rest of the LOD concept (engine/lod/); the scene layer names them
// as its own.
using lod::ChildRange;
using lod::LodLevel;
using lod::MeshTriangle;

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

// The LOD rules, under the names the scene layer has always used for them (engine/lod/).
using lod::closest_point_weights;
using lod::distance_threshold_for;
using lod::lighting_distance_of;
using lod::point_triangle_distance;

// lod::measure_level_errors over the mesh's points and levels.
void measure_level_errors(Mesh& mesh);

// Empty if `mesh` satisfies every invariant the kernel relies on, else the first violation, with
// the level and index it concerns: array sizes agree, indices and materials are in range,
// positions and normals are finite, normals have unit length (within 1e-3), child ranges are
// non-empty and give every triangle of the next level exactly one parent, thresholds are finite
// and >= 0, at most NU_MAX_LOD_LEVELS levels, and every material is admissible.
std::string validate(const Mesh& mesh);

}  // namespace nusselt::scene
