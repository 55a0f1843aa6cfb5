// What a ray sees in a flattened scene: the radiance arriving at its origin from its direction,
// under one of the two models of docs/reference.md.
// - Consistent: the GPU kernel's model. Surfaces send out their vertices' radiance interpolated at
//   the hit (the table of the current bounce pass); opaque back faces are black, a card's back
//   face shows its corners' backs (two-sided points, scene/two_sided_points.h).
// - Physical: path tracing of the continuous scene. A surface sends out Le + albedo * E / pi with
//   E estimated by one cosine-weighted sample around its geometric normal (recursively, up to the
//   bounce depth) and, with a light sampler, one light sample at that vertex too, the two
//   combined by the balance heuristic (next-event estimation with multiple importance sampling at
//   every path vertex); one-sided surfaces as above; each side of a card sends out Le + albedo / pi *
//   (E_this_side + transmission * E_other_side), each E estimated so.
// See-through materials composite front to back in both: a sheet of opacity a shows a times its
// radiance and lets 1 - a through; a volume (closed mesh, outward normals) attenuates by
// exp(-extinction * length inside) and glows over each segment inside it with (1 - its
// transmittance) times the mean radiance of the crossings bounding the segment (in the physical
// model, each crossing's Le + albedo * E / pi, E over its outward hemisphere: a boundary-vertex
// model, not a participating-media path tracer).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "reference/emitter_sampler.h"
#include "engine/raycast/ray_scene.h"
#include "reference/sampling.h"

namespace nusselt::reference {

enum class Model { Consistent, Physical };

class IncomingRadiance {
 public:
  // `vertex_radiance` (consistent model: per point of the flat scene) must outlive this object
  // and may be swapped between passes with set_vertex_radiance.
  IncomingRadiance(const raycast::RayScene& scene, Model model);

  void set_vertex_radiance(const std::vector<glm::vec3>* radiance) { vertex_radiance_ = radiance; }
  // With a light sampler, a ray from a view origin or a path vertex (a call with `view_normal`)
  // sees the emission of the emitters the sampler samples weighted by the balance heuristic (the
  // caller adds the light samples' share, EmitterSampler::direct_irradiance with mis).
  void set_light_sampler(const EmitterSampler* lights) { lights_ = lights; }

  // Radiance arriving at `origin` from unit `direction`; `depth` bounces left (physical model).
  // `rays` counts the rays cast.
  glm::vec3 operator()(const glm::vec3& origin, const glm::vec3& direction, int depth, Pcg32& rng,
                       std::uint64_t& rays, const glm::vec3* view_normal = nullptr) const;

  // Most see-through crossings followed along one ray; a ray with more sees black beyond.
  static constexpr int kMaxCrossings = 256;

 private:
  struct Event;
  // Radiance a surface hit sends out from its front side (`back`: a card's back side), its
  // emission weighted by `emission_weight` (the balance heuristic's share for a view ray, else 1).
  glm::vec3 surface_radiance(const raycast::Hit& hit, const glm::vec3& point, bool back, int depth, Pcg32& rng,
                             std::uint64_t& rays, float emission_weight) const;

  const raycast::RayScene& scene_;
  Model model_;
  bool has_volumes_ = false;
  const std::vector<glm::vec3>* vertex_radiance_ = nullptr;
  const EmitterSampler* lights_ = nullptr;
};

}  // namespace nusselt::reference
