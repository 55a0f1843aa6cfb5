// The Monte Carlo reference for per-point irradiance (docs/reference.md): the hemisphere
// integral at each point by stratified cosine-weighted ray casting, with a standard error from
// independent replicas.
// - Consistent: B + 1 Jacobi passes like the GPU solver's, every pass tracing every point (the
//   last only the views), surfaces showing the previous pass's vertex radiance interpolated.
// - Physical: one pass over the views, each ray a path of up to B bounces.
// Every sample is a function of (seed, point, pass, sample index): results are bit-identical
// whatever the number of threads.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "reference/incoming_radiance.h"
#include "engine/scene/flatten.h"

namespace nusselt::reference {

struct ReferenceOptions {
  Model model = Model::Consistent;
  int bounces = 0;
  // Per point and pass: 16 independent sets of side^2 strata, side = ceil(sqrt(samples / 16)).
  std::uint32_t samples = 4096;
  std::vector<std::uint32_t> views;  // the points to estimate (empty: all)
  std::uint64_t seed = 1;
  // Direct light from opaque emitters also by next-event estimation (as many emitter samples as
  // cosine-weighted rays), the two combined by the balance heuristic: the same expectation with
  // far less noise from small lights, and no loss where a crease puts a wall next to the point.
  // Off: rays alone (exact for a furnace).
  bool light_sampling = true;
  float origin_offset = scene::kViewOriginOffset;
  // Called from the calling thread with (points done, points in all passes).
  std::function<void(std::size_t, std::size_t)> progress;
};

struct ReferenceSolution {
  // Per point of the flat scene; points that are not views are zero.
  std::vector<glm::vec3> irradiance, radiance, standard_error;  // E, L = Le + albedo E / pi, SE of E
  std::uint32_t samples = 0;  // per point and pass, as used
  std::uint64_t rays = 0;
};

// Throws std::invalid_argument for bad options (negative bounces, zero samples, a view beyond the
// points).
ReferenceSolution reference_irradiance(const scene::FlatScene& scene, const ReferenceOptions& options);

// The origin of point i's view: as the GPU kernel places it (scene/flatten.h).
glm::vec3 view_origin(const scene::FlatScene& scene, std::uint32_t point, float origin_offset);

}  // namespace nusselt::reference
