// Emitter picking, area sampling and shadow transmittance (see emitter_sampler.h).
#include "reference/emitter_sampler.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>

#include "shaders/gpu_layout.h"

namespace nusselt::reference {

float fresnel_dielectric(float cos_i, float eta_i, float eta_t) {
  const float sin_t = eta_i / eta_t * std::sqrt(std::max(0.0f, 1.0f - cos_i * cos_i));
  if (sin_t >= 1.0f) return 1.0f;
  const float cos_t = std::sqrt(std::max(0.0f, 1.0f - sin_t * sin_t));
  const float rs = (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t);
  const float rp = (eta_t * cos_i - eta_i * cos_t) / (eta_t * cos_i + eta_i * cos_t);
  return 0.5f * (rs * rs + rp * rp);
}

EmitterSampler::EmitterSampler(const raycast::RayScene& scene) : scene_(scene) {
  const auto& flat = scene.flat();
  double total = 0;
  triangle_emitter_.assign(scene.triangles().size(), -1);
  quad_emitter_.assign(scene.quads().size(), -1);
  auto add = [&](raycast::Primitive primitive, std::uint32_t index, float area, std::uint32_t material) {
    const gpu::GpuMaterial& m = flat.materials[material];
    if (m.kind >= NU_MATERIAL_TRANSPARENT) return;  // see-through emitters are found by the rays that cross them
    const float power = area * gpu::nu_luminance(m.emission);
    if (!(power > 0)) return;
    (primitive == raycast::Primitive::Triangle ? triangle_emitter_ : quad_emitter_)[index] = std::int32_t(emitters_.size());
    emitters_.push_back({primitive, index, area});
    total += power;
    cdf_.push_back(float(total));
  };
  for (std::uint32_t i = 0; i < scene.triangles().size(); ++i) {
    const gpu::GpuTriangle& t = scene.triangles()[i];
    const glm::vec3 a = flat.points[t.a].position, b = flat.points[t.b].position, c = flat.points[t.c].position;
    add(raycast::Primitive::Triangle, i, 0.5f * glm::length(glm::cross(b - a, c - a)), t.material);
  }
  for (std::uint32_t i = 0; i < scene.quads().size(); ++i) {
    const glm::vec3* q = scene.quads()[i].corners;
    add(raycast::Primitive::Quad, i, 0.5f * glm::length(glm::cross(q[2] - q[0], q[3] - q[1])), scene.quads()[i].material);
  }
  for (float& c : cdf_) c = float(c / total);
  if (!cdf_.empty()) cdf_.back() = 1.0f;
}

float EmitterSampler::light_pdf(std::size_t e, float d2, float cos_q) const {
  const float pick = cdf_[e] - (e > 0 ? cdf_[e - 1] : 0.0f);
  return cos_q > 0 ? pick / emitters_[e].area * d2 / cos_q : 0.0f;
}

float EmitterSampler::mis_weight_of_ray(const raycast::Hit& hit, const glm::vec3& n, const glm::vec3& direction) const {
  if (!samples(hit, direction)) return 1.0f;
  const std::int32_t e = hit.primitive == raycast::Primitive::Triangle ? triangle_emitter_[hit.index] : quad_emitter_[hit.index];
  if (e < 0) return 1.0f;
  const float p_ray = std::max(0.0f, glm::dot(n, direction)) / 3.14159265358979f;
  const float p_light = light_pdf(std::size_t(e), hit.t * hit.t, -glm::dot(hit.normal, direction));
  return p_ray + p_light > 0 ? p_ray / (p_ray + p_light) : 1.0f;
}

bool EmitterSampler::samples(const raycast::Hit& hit, const glm::vec3& direction) const {
  if (!hit || !hit.front_facing(direction) || hit.primitive == raycast::Primitive::Sphere) return false;
  const gpu::GpuMaterial& m = scene_.flat().materials[scene_.material(hit)];
  return m.kind < NU_MATERIAL_TRANSPARENT && gpu::nu_luminance(m.emission) > 0;
}

float EmitterSampler::transmittance(const glm::vec3& from, const glm::vec3& to) const {
  const auto& materials = scene_.flat().materials;
  const auto& extras = scene_.flat().material_extras;
  const glm::vec3 d = to - from;
  const float distance = glm::length(d);
  if (!(distance > 0)) return 1.0f;
  const glm::vec3 dir = d / distance;
  const float t_far = distance * (1 - 1e-5f);
  float through = 1.0f, t_near = 0.0f;
  std::map<std::uint32_t, float> entered;  // volume material -> where the segment entered it
  for (int k = 0; k < 256; ++k) {
    const raycast::Hit hit = scene_.intersect(from, dir, t_near, t_far);
    if (!hit) break;
    t_near = raycast::next_t_near(hit.t);
    const std::uint32_t material = scene_.material(hit);
    const gpu::GpuMaterial& m = materials[material];
    if (m.kind < NU_MATERIAL_TRANSPARENT) return 0.0f;
    if (m.kind == NU_MATERIAL_TRANSPARENT) {
      through *= 1.0f - std::clamp(m.param, 0.0f, 1.0f);
      const float ior = material < extras.size() ? extras[material].ior : 1.0f;
      if (ior != 1.0f) through *= 1.0f - fresnel_dielectric(std::abs(glm::dot(hit.normal, dir)), 1.0f, ior);
      continue;
    }
    if (hit.front_facing(dir)) {
      entered[material] = hit.t;
    } else {
      const auto it = entered.find(material);
      const float start = it == entered.end() ? 0.0f : it->second;  // no entry seen: the segment starts inside
      through *= std::exp(-m.param * (hit.t - start));
      entered.erase(material);
    }
  }
  for (const auto& [material, start] : entered) through *= std::exp(-materials[material].param * (distance - start));
  return through;
}

glm::vec3 EmitterSampler::direct_irradiance(const glm::vec3& p, const glm::vec3& n, std::uint32_t side, Pcg32& rng,
                                            bool mis) const {
  if (emitters_.empty() || side == 0) return glm::vec3(0.0f);
  const auto& flat = scene_.flat();
  glm::vec3 sum(0.0f);
  for (std::uint32_t k = 0; k < side * side; ++k) {
    const glm::vec2 u = stratified(k, side, rng);
    // The emitter by power (u.x), reused as a uniform number within its slice of the CDF so the
    // strata also spread over the emitter's area.
    const std::size_t e = std::min<std::size_t>(cdf_.size() - 1, std::size_t(std::upper_bound(cdf_.begin(), cdf_.end(), u.x) - cdf_.begin()));
    const float lo = e > 0 ? cdf_[e - 1] : 0.0f, pick = cdf_[e] - lo;
    const Emitter& em = emitters_[e];
    float r1 = pick > 0 ? std::clamp((u.x - lo) / pick, 0.0f, 1.0f) : rng.uniform(), r2 = u.y;
    glm::vec3 q, nq;
    std::uint32_t material;
    if (em.primitive == raycast::Primitive::Triangle) {
      const gpu::GpuTriangle& t = scene_.triangles()[em.index];
      const glm::vec3 a = flat.points[t.a].position, b = flat.points[t.b].position, c = flat.points[t.c].position;
      // Uniform on the triangle (the square folded along its diagonal).
      if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
      q = a + r1 * (b - a) + r2 * (c - a);
      nq = glm::normalize(glm::cross(b - a, c - a));
      material = t.material;
    } else {
      const glm::vec3* c = scene_.quads()[em.index].corners;  // a parallelogram from corners 0, 1, 3
      q = c[0] + r1 * (c[1] - c[0]) + r2 * (c[3] - c[0]);
      nq = glm::normalize(glm::cross(c[2] - c[0], c[3] - c[1]));
      material = scene_.quads()[em.index].material;
    }
    const glm::vec3 to = q - p;
    const float d2 = glm::dot(to, to);
    if (!(d2 > 0)) continue;
    const glm::vec3 w = to / std::sqrt(d2);
    const float cos_p = glm::dot(n, w), cos_q = -glm::dot(nq, w);
    if (cos_p <= 0 || cos_q <= 0) continue;  // behind the point, or the emitter's back (one-sided)
    const float through = transmittance(p, q);
    if (through <= 0) continue;
    float weight = 1.0f;
    if (mis) {
      const float p_light = pick / em.area * d2 / cos_q, p_ray = cos_p / 3.14159265358979f;
      weight = p_light / (p_light + p_ray);
    }
    sum += flat.materials[material].emission * (weight * through * cos_p * cos_q * em.area / (d2 * pick));
  }
  return sum / float(side * side);
}

}  // namespace nusselt::reference
