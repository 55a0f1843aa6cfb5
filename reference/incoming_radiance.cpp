// Front-to-back compositing along one ray (see incoming_radiance.h).
#include "reference/incoming_radiance.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace nusselt::reference {

constexpr float kOneOverPi = 0.318309886183790671538f;

// One see-through crossing (or the opaque end) along the ray.
struct IncomingRadiance::Event {
  raycast::Hit hit;
  std::uint32_t material = 0;
  bool entering = false;  // volume crossings: front-facing (normals point out of the volume)
  glm::vec3 radiance{0.0f};
};

IncomingRadiance::IncomingRadiance(const raycast::RayScene& scene, Model model) : scene_(scene), model_(model) {
  for (const gpu::GpuMaterial& m : scene.flat().materials) has_volumes_ = has_volumes_ || is_volume(m.kind);
}

glm::vec3 IncomingRadiance::surface_radiance(const raycast::Hit& hit, const glm::vec3& point, bool back, int depth,
                                             Pcg32& rng, std::uint64_t& rays, float emission_weight) const {
  const gpu::GpuMaterial& m = scene_.flat().materials[scene_.material(hit)];
  if (model_ == Model::Consistent) {
    if (hit.primitive != raycast::Primitive::Triangle) return emission_weight * m.emission;  // no vertices: the emission
    if (!vertex_radiance_) throw std::logic_error("the consistent model needs the vertices' radiance");
    const gpu::GpuTriangle& t = scene_.triangles()[hit.index];
    const std::vector<glm::vec3>& l = *vertex_radiance_;
    const std::uint32_t side = back ? 1 : 0;  // a card's back face: its corners' backs, the next points
    const glm::vec3 shown = (1.0f - hit.u - hit.v) * l[t.a + side] + hit.u * l[t.b + side] + hit.v * l[t.c + side];
    if (emission_weight == 1.0f) return shown;
    // An emitter's vertices send Le + albedo E / pi: the emission at its weight, the rest in full.
    return glm::max(glm::vec3(0.0f), shown - m.emission) + emission_weight * m.emission;
  }
  glm::vec3 out = emission_weight * m.emission;
  if (depth > 0 && glm::dot(m.albedo, m.albedo) > 0.0f) {
    // E / pi over the hemisphere around n, estimated by one light sample and one cosine-weighted
    // ray. Next-event estimation at every path vertex, not only the first: the light sample is
    // weighted by the balance heuristic against the ray, whose emitter hits take the other
    // weight (the ray is given the hemisphere's normal for that).
    const auto reflected = [&](const glm::vec3& n) {
      const Frame frame(n);
      const glm::vec3 from = point + n * scene_.epsilon();
      glm::vec3 e_over_pi(0.0f);
      if (lights_) {
        e_over_pi += kOneOverPi * lights_->direct_irradiance(from, n, 1, rng, true);
        ++rays;
      }
      const glm::vec3 d = frame.to_world(cosine_weighted(glm::vec2(rng.uniform(), rng.uniform())));
      // Cosine sampling: the pdf cancels cos / pi.
      return e_over_pi + (*this)(from, d, depth - 1, rng, rays, lights_ ? &n : nullptr);
    };
    // The side seen sends out its own light, and a card also what it lets through of the other's.
    const glm::vec3 seen_side = back ? -hit.normal : hit.normal;
    out += m.albedo * reflected(seen_side);
    if (m.kind == NU_MATERIAL_CARD && m.param > 0.0f) out += m.albedo * m.param * reflected(-seen_side);
  }
  return out;
}

glm::vec3 IncomingRadiance::operator()(const glm::vec3& origin, const glm::vec3& direction, int depth, Pcg32& rng,
                                       std::uint64_t& rays, const glm::vec3* view_normal) const {
  const auto& materials = scene_.flat().materials;
  // Crossings in front of the first opaque surface, then that surface (if any).
  std::vector<Event> events;
  Event opaque;
  bool hit_opaque = false;
  // The origin is already off its surface (a lifted view origin, or a hit point moved along its
  // normal): nothing near it may be skipped, or a crease's other wall would be missed.
  float t_near = 0.0f;
  for (int k = 0; k < kMaxCrossings; ++k) {
    const raycast::Hit hit = scene_.intersect(origin, direction, t_near);
    ++rays;
    if (!hit) break;
    t_near = raycast::next_t_near(hit.t);
    Event e{hit, scene_.material(hit), hit.front_facing(direction), glm::vec3(0.0f)};
    if (materials[e.material].kind < NU_MATERIAL_TRANSPARENT) {
      opaque = e;
      hit_opaque = true;
      break;
    }
    events.push_back(e);
  }
  // Whether the origin is inside each volume: its first crossing along the whole ray leaves it.
  // Crossings behind the opaque surface decide for volumes not crossed in front of it.
  std::map<std::uint32_t, bool> inside;
  if (has_volumes_) {
    for (const Event& e : events)
      if (is_volume(materials[e.material].kind)) inside.emplace(e.material, !e.entering);
    for (int k = 0; hit_opaque && k < kMaxCrossings; ++k) {
      const raycast::Hit hit = scene_.intersect(origin, direction, t_near);
      ++rays;
      if (!hit) break;
      t_near = raycast::next_t_near(hit.t);
      const std::uint32_t material = scene_.material(hit);
      if (is_volume(materials[material].kind)) inside.emplace(material, !hit.front_facing(direction));
    }
  }

  for (Event& e : events)
    e.radiance = surface_radiance(e.hit, origin + e.hit.t * direction, false, depth, rng, rays, 1.0f);
  glm::vec3 sum(0.0f), through(1.0f);
  float t_prev = 0.0f;
  glm::vec3 segment_start_radiance(0.0f);
  bool segment_has_start = false;
  // A segment [t_prev, t) inside the volumes `inside` marks: attenuate and glow.
  auto segment = [&](float t, const glm::vec3* end_radiance) {
    float extinction = 0.0f;
    for (const auto& [material, in] : inside)
      if (in) extinction += materials[material].param;
    if (extinction > 0.0f && t > t_prev) {
      const float transmittance = std::exp(-extinction * (t - t_prev));
      glm::vec3 glow(0.0f);
      int n = 0;
      if (segment_has_start) glow += segment_start_radiance, ++n;
      if (end_radiance) glow += *end_radiance, ++n;
      if (n > 0) sum += through * (1.0f - transmittance) * glow / float(n);
      through *= transmittance;
    }
    t_prev = t;
  };
  for (const Event& e : events) {
    const gpu::GpuMaterial& m = materials[e.material];
    if (m.kind == NU_MATERIAL_TRANSPARENT) {
      segment(e.hit.t, nullptr);
      const float opacity = std::min(1.0f, std::max(0.0f, m.param));
      sum += through * opacity * e.radiance;
      through *= 1.0f - opacity;
      continue;
    }
    segment(e.hit.t, &e.radiance);
    inside[e.material] = e.entering;
    segment_start_radiance = e.radiance;
    segment_has_start = true;
  }
  if (!hit_opaque) {
    // Beyond the last crossing nothing is inside a closed volume; the background shows.
    return sum + through * scene_.flat().background;
  }
  segment(opaque.hit.t, nullptr);
  const gpu::GpuMaterial& m = materials[opaque.material];
  // A one-sided surface shows nothing from behind; a card shows its back.
  if (opaque.entering || m.kind == NU_MATERIAL_CARD) {
    const raycast::Hit& hit = opaque.hit;
    const glm::vec3 point = origin + hit.t * direction;
    const float weight = lights_ && view_normal ? lights_->mis_weight_of_ray(hit, *view_normal, direction) : 1.0f;
    sum += through * surface_radiance(hit, point, !opaque.entering, depth, rng, rays, weight);
  }
  return sum;
}

}  // namespace nusselt::reference
