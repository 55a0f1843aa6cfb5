// Whitted shading, emitter sampling, shadow transmittance and tiled rendering (see the header).
#include "reference/whitted_tracer.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace nusselt::reference {
namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr int kTile = 16;

float luminance(const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }
bool is_volume(std::uint32_t kind) { return kind == NU_MATERIAL_CLOUD || kind == NU_MATERIAL_ATMOSPHERE; }

// Fresnel reflectance of unpolarized light at a dielectric boundary, from the side of index
// eta_i into eta_t, with cos_i the cosine of the incidence angle: 1 beyond total internal reflection.
float fresnel_dielectric(float cos_i, float eta_i, float eta_t) {
  const float sin_t = eta_i / eta_t * std::sqrt(std::max(0.0f, 1.0f - cos_i * cos_i));
  if (sin_t >= 1.0f) return 1.0f;
  const float cos_t = std::sqrt(std::max(0.0f, 1.0f - sin_t * sin_t));
  const float rs = (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t);
  const float rp = (eta_t * cos_i - eta_i * cos_t) / (eta_t * cos_i + eta_i * cos_t);
  return 0.5f * (rs * rs + rp * rp);
}

std::uint32_t pixel_stream(int x, int y, int width) { return std::uint32_t(y) * std::uint32_t(width) + std::uint32_t(x); }

}  // namespace

PinholeCamera::PinholeCamera(const scene::Camera& c, int width, int height) : position(c.position) {
  forward = glm::normalize(c.target - c.position);
  right = glm::normalize(glm::cross(forward, c.up));
  up = glm::cross(right, forward);
  const float half = std::tan(glm::radians(c.vertical_fov_deg) / 2);
  up *= half;
  right *= half * float(width) / float(height);
}

glm::vec3 PinholeCamera::direction(float x, float y, int width, int height) const {
  const float sx = 2 * x / width - 1, sy = 1 - 2 * y / height;
  return glm::normalize(forward + sx * right + sy * up);
}

WhittedTracer::WhittedTracer(const RayScene& scene, const scene::Camera& camera, const TraceOptions& options)
    : scene_(scene), options_(options), camera_(camera, options.width, options.height) {
  const auto& flat = scene.flat();
  double total = 0;
  auto add = [&](Primitive primitive, std::uint32_t index, float area, std::uint32_t material) {
    const float power = area * luminance(flat.materials[material].emission);
    if (!(power > 0)) return;
    emitters_.push_back({primitive, index, area});
    total += power;
    emitter_cdf_.push_back(float(total));
  };
  for (std::uint32_t i = 0; i < scene.triangles().size(); ++i) {
    const gpu::GpuTriangle& t = scene.triangles()[i];
    const glm::vec3 a = flat.points[t.a].position, b = flat.points[t.b].position, c = flat.points[t.c].position;
    add(Primitive::Triangle, i, 0.5f * glm::length(glm::cross(b - a, c - a)), t.material);
  }
  for (std::uint32_t i = 0; i < scene.quads().size(); ++i) {
    const glm::vec3* q = scene.quads()[i].corners;
    add(Primitive::Quad, i, 0.5f * glm::length(glm::cross(q[2] - q[0], q[3] - q[1])), scene.quads()[i].material);
  }
  for (float& c : emitter_cdf_) c /= float(total);
}

void WhittedTracer::set_camera(const scene::Camera& camera) { camera_ = PinholeCamera(camera, options_.width, options_.height); }

glm::vec3 WhittedTracer::shading_normal(const Hit& hit) const {
  if (hit.primitive != Primitive::Triangle) return hit.normal;
  const gpu::GpuTriangle& t = scene_.triangles()[hit.index];
  const auto& p = scene_.flat().points;
  glm::vec3 n = (1 - hit.u - hit.v) * p[t.a].normal + hit.u * p[t.b].normal + hit.v * p[t.c].normal;
  const float len = glm::length(n);
  n = len > 0 ? n / len : hit.normal;
  return glm::dot(n, hit.normal) > 0 ? n : hit.normal;  // a normal against the face is a modelling error
}

glm::vec3 WhittedTracer::albedo_at(std::uint32_t material, const glm::vec3& p) const {
  const gpu::GpuMaterial& m = scene_.flat().materials[material];
  const auto& extra = scene_.flat().material_extras;
  if (material < extra.size() && extra[material].texture) return m.albedo * textures_(*extra[material].texture, p);
  return m.albedo;
}

float WhittedTracer::transmittance(const glm::vec3& from, const glm::vec3& to) const {
  const auto& materials = scene_.flat().materials;
  const auto& extras = scene_.flat().material_extras;
  const glm::vec3 d = to - from;
  const float distance = glm::length(d);
  if (!(distance > 0)) return 1.0f;
  const glm::vec3 dir = d / distance;
  const float t_far = distance * (1 - 1e-5f);
  float through = 1.0f, t_near = 0.0f;
  std::map<std::uint32_t, float> entered;  // volume material -> where the ray entered it (0: inside at the start)
  for (int k = 0; k < 256; ++k) {
    const Hit hit = scene_.intersect(from, dir, t_near, t_far);
    if (!hit) break;
    t_near = hit.t + std::max(hit.t * 1e-6f, 1e-30f);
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
      const float start = it == entered.end() ? 0.0f : it->second;  // no entry seen: the start is inside
      through *= std::exp(-m.param * (hit.t - start));
      entered.erase(material);
    }
  }
  for (const auto& [material, start] : entered) through *= std::exp(-materials[material].param * (distance - start));
  return through;
}

glm::vec3 WhittedTracer::direct_irradiance(const glm::vec3& p, const glm::vec3& n, int light_side, Pcg32& rng) const {
  if (emitters_.empty() || light_side <= 0) return glm::vec3(0.0f);
  const auto& flat = scene_.flat();
  const auto side = static_cast<std::uint32_t>(light_side);
  glm::vec3 sum(0.0f);
  for (std::uint32_t k = 0; k < side * side; ++k) {
    const glm::vec2 u = stratified(k, side, rng);
    // Pick an emitter by power (u.x), then a uniform point on it (u.y and a fresh number).
    const std::size_t e = std::min<std::size_t>(
        emitter_cdf_.size() - 1, std::size_t(std::lower_bound(emitter_cdf_.begin(), emitter_cdf_.end(), u.x) - emitter_cdf_.begin()));
    const Emitter& em = emitters_[e];
    const float pick = emitter_cdf_[e] - (e > 0 ? emitter_cdf_[e - 1] : 0.0f);
    float r1 = u.y, r2 = rng.uniform();
    glm::vec3 q, nq;
    std::uint32_t material;
    if (em.primitive == Primitive::Triangle) {
      const gpu::GpuTriangle& t = scene_.triangles()[em.index];
      const glm::vec3 a = flat.points[t.a].position, b = flat.points[t.b].position, c = flat.points[t.c].position;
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
    const float through = transmittance(p + n * scene_.epsilon(), q);
    if (through <= 0) continue;
    const float pdf = pick / em.area;
    sum += flat.materials[material].emission * (through * cos_p * cos_q / (d2 * pdf));
  }
  return sum / float(side * side);
}

glm::vec3 WhittedTracer::radiance(const glm::vec3& origin, const glm::vec3& dir, int depth, int light_side,
                                  Pcg32& rng) const {
  const auto& flat = scene_.flat();
  if (depth > options_.max_depth) return glm::vec3(0.0f);
  const Hit hit = scene_.intersect(origin, dir, 0.0f);
  if (!hit) return flat.background;
  const std::uint32_t material = scene_.material(hit);
  const gpu::GpuMaterial& m = flat.materials[material];
  const scene::MaterialExtra extra = material < flat.material_extras.size() ? flat.material_extras[material]
                                                                             : scene::MaterialExtra{};
  const glm::vec3 p = origin + hit.t * dir;
  const bool front = hit.front_facing(dir);
  const float eps = scene_.epsilon();
  glm::vec3 n = shading_normal(hit);
  if (is_volume(m.kind)) {
    // Absorbing (and emitting) medium: on to the next surface, attenuated over the length inside.
    // Leaving without having entered: the ray started inside, over the distance to here.
    const Hit exit = front ? scene_.intersect(p + dir * eps, dir, 0.0f) : hit;
    const float length = exit ? exit.t : 0.0f;
    const float t = std::exp(-m.param * length);
    return (1 - t) * m.emission + t * radiance(p + dir * eps, dir, depth, light_side, rng);
  }
  glm::vec3 out(0.0f);
  auto diffuse = [&](const glm::vec3& normal, const glm::vec3& from) {
    return m.emission + albedo_at(material, p) / kPi * direct_irradiance(from, normal, light_side, rng);
  };
  if (m.kind == NU_MATERIAL_TRANSPARENT) {
    const glm::vec3 facing = front ? n : -n;
    const float opacity = std::clamp(m.param, 0.0f, 1.0f);
    if (opacity > 0) out += opacity * diffuse(facing, p + facing * eps);
    if (opacity < 1) {
      glm::vec3 rest(0.0f);
      if (extra.ior == 1.0f) {
        rest = radiance(p + dir * eps, dir, depth + 1, light_side, rng);
      } else {
        const float eta_i = front ? 1.0f : extra.ior, eta_t = front ? extra.ior : 1.0f;
        const float cos_i = std::min(1.0f, -glm::dot(facing, dir));
        const float f = fresnel_dielectric(cos_i, eta_i, eta_t);
        const glm::vec3 reflected = glm::reflect(dir, facing);
        rest = f * radiance(p + facing * eps, reflected, depth + 1, light_side, rng);
        if (f < 1) {
          const glm::vec3 refracted = glm::refract(dir, facing, eta_i / eta_t);
          rest += (1 - f) * radiance(p - facing * eps, glm::normalize(refracted), depth + 1, light_side, rng);
        }
      }
      out += (1 - opacity) * rest;
    }
  } else if (front) {
    out += diffuse(n, p + hit.normal * eps);
  } else if (m.kind == NU_MATERIAL_CARD) {
    // The back of a card shows its transmission times the front's shading.
    out += m.param * diffuse(n, p + hit.normal * eps);
  }
  if (extra.reflectance != glm::vec3(0.0f) && (front || m.kind == NU_MATERIAL_TRANSPARENT)) {
    const glm::vec3 facing = front ? n : -n;
    out += extra.reflectance * radiance(p + facing * eps, glm::reflect(dir, facing), depth + 1, light_side, rng);
  }
  return out;
}

glm::vec3 WhittedTracer::pixel(int x, int y) const {
  Pcg32 rng(options_.seed, pixel_stream(x, y, options_.width));
  const auto n = std::uint32_t(std::max(1, options_.supersampling));
  const int light_side = int(std::ceil(std::sqrt(double(std::max(1, options_.light_samples))) - 1e-9));
  glm::vec3 sum(0.0f);
  for (std::uint32_t k = 0; k < n * n; ++k) {
    const glm::vec2 u = stratified(k, n, rng);
    sum += radiance(camera_.position, camera_.direction(x + u.x, y + u.y, options_.width, options_.height), 0,
                    light_side, rng);
  }
  return sum / float(n * n);
}

glm::vec3 WhittedTracer::preview(int x, int y) const {
  Pcg32 rng(options_.seed, pixel_stream(x, y, options_.width));
  const int light_side = std::max(1, int(std::ceil(std::sqrt(double(std::max(1, options_.light_samples))) / 2)));
  return radiance(camera_.position, camera_.direction(x + 0.5f, y + 0.5f, options_.width, options_.height), 0,
                  light_side, rng);
}

Image WhittedTracer::render(const std::function<void(std::size_t, std::size_t)>& progress) const {
  Image image(options_.width, options_.height);
  const int tiles_x = (options_.width + kTile - 1) / kTile, tiles_y = (options_.height + kTile - 1) / kTile;
  for (int ty = 0; ty < tiles_y; ++ty) {
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x), [&](const tbb::blocked_range<int>& r) {
      for (int tx = r.begin(); tx != r.end(); ++tx)
        for (int y = ty * kTile; y < std::min(options_.height, (ty + 1) * kTile); ++y)
          for (int x = tx * kTile; x < std::min(options_.width, (tx + 1) * kTile); ++x) image.at(x, y) = pixel(x, y);
    });
    if (progress) progress(std::size_t(ty + 1), std::size_t(tiles_y));
  }
  return image;
}

}  // namespace nusselt::reference
