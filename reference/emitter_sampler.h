// Light sampling for the CPU reference: the scene's opaque emissive triangles and quads (the
// only lights in Nusselt), picked by power and sampled uniformly by area, and the transmittance of
// a shadow segment through see-through surfaces. The Whitted tracer lights with it; the Monte
// Carlo reference uses it to take the emitters' direct light by next-event estimation, since a
// cosine-weighted ray rarely finds a small light (the Cornell box's at B = 0).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/raycast/ray_scene.h"
#include "reference/sampling.h"

namespace nusselt::reference {

class EmitterSampler {
 public:
  explicit EmitterSampler(const raycast::RayScene& scene);

  bool empty() const { return emitters_.empty(); }

  // Irradiance at p (normal n) from the emitters' emission, by side x side stratified samples,
  // each shadow ray attenuated by what it passes through; emitters are one-sided (their front
  // emits). p must already be off its surface. With `mis`, each sample is weighted by the
  // balance heuristic against as many cosine-weighted directions (mis_weight_of_ray is the
  // other half): the sum is then the part of E that light sampling estimates well, and the
  // rays take the rest, such as a wall a crease puts next to the point, which area samples
  // practically never hit where it matters.
  glm::vec3 direct_irradiance(const glm::vec3& p, const glm::vec3& n, std::uint32_t side, Pcg32& rng,
                              bool mis = false) const;

  // The balance-heuristic weight of a cosine-weighted ray from a point of normal n that hit the
  // sampled emitter `hit` at distance hit.t along unit `direction` (1 if it is no sampled emitter).
  float mis_weight_of_ray(const raycast::Hit& hit, const glm::vec3& n, const glm::vec3& direction) const;

  // How much of the light from `from` reaches `to`: 0 behind an opaque surface, else the product
  // of (1 - opacity) of the sheets crossed (and 1 - Fresnel reflectance of refracting ones) and
  // exp(-extinction * length inside) of the volumes.
  float transmittance(const glm::vec3& from, const glm::vec3& to) const;

  // Whether a hit's emission is one the sampler accounts for (an opaque emitter's front).
  bool samples(const raycast::Hit& hit, const glm::vec3& direction) const;

 private:
  struct Emitter {
    raycast::Primitive primitive;
    std::uint32_t index;
    float area;
  };
  const raycast::RayScene& scene_;
  std::vector<Emitter> emitters_;
  std::vector<float> cdf_;  // by area times luminance of the emission
  std::vector<std::int32_t> triangle_emitter_;  // triangle -> emitter index, -1 for none
  std::vector<std::int32_t> quad_emitter_;
  // Solid-angle density of light sampling for direction w at distance d hitting emitter e with cos_q.
  float light_pdf(std::size_t e, float d2, float cos_q) const;
};

// Whether a material kind is a volume (cloud or atmosphere: a closed mesh with outward normals).
inline bool is_volume(std::uint32_t kind) { return kind == NU_MATERIAL_CLOUD || kind == NU_MATERIAL_ATMOSPHERE; }

// Fresnel reflectance of unpolarized light at a dielectric boundary, from the side of index eta_i
// into eta_t, with cos_i the cosine of the incidence angle: 1 beyond total internal reflection.
float fresnel_dielectric(float cos_i, float eta_i, float eta_t);

}  // namespace nusselt::reference
