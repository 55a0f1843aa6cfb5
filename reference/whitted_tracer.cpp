// Whitted shading, emitter sampling, shadow transmittance and tiled rendering (see the header).
#include "reference/whitted_tracer.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace nusselt::reference {
namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr int kTile = 16;

std::uint32_t pixel_stream(int x, int y, int width) { return std::uint32_t(y) * std::uint32_t(width) + std::uint32_t(x); }

}  // namespace

PinholeCamera::PinholeCamera(const scene::Camera& c, int width, int height) : position(c.position) {
  forward = glm::normalize(c.target - c.position);
  // An up along the view direction says nothing about the roll (the scene reader takes it, and the
  // game, which looks by yaw and pitch, ignores it): then the world axis least along the view.
  glm::vec3 up_hint = c.up;
  if (glm::length(glm::cross(forward, glm::normalize(up_hint))) < 1e-4f) {
    const glm::vec3 a = glm::abs(forward);
    up_hint = a.y <= a.x && a.y <= a.z ? glm::vec3(0, 1, 0) : a.z <= a.x ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  }
  right = glm::normalize(glm::cross(forward, up_hint));
  up = glm::cross(right, forward);
  const float half = std::tan(glm::radians(c.vertical_fov_deg) / 2);
  up *= half;
  right *= half * float(width) / float(height);
}

glm::vec3 PinholeCamera::direction(float x, float y, int width, int height) const {
  const float sx = 2 * x / width - 1, sy = 1 - 2 * y / height;
  return glm::normalize(forward + sx * right + sy * up);
}

WhittedTracer::WhittedTracer(const raycast::RayScene& scene, const scene::Camera& camera, const TraceOptions& options)
    : scene_(scene), options_(options), camera_(camera, options.width, options.height), lights_(scene) {}

void WhittedTracer::set_camera(const scene::Camera& camera) { camera_ = PinholeCamera(camera, options_.width, options_.height); }

glm::vec3 WhittedTracer::shading_normal(const raycast::Hit& hit) const {
  if (hit.primitive != raycast::Primitive::Triangle) return hit.normal;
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

glm::vec3 WhittedTracer::radiance(const glm::vec3& origin, const glm::vec3& dir, int depth, int light_side,
                                  Pcg32& rng) const {
  const auto& flat = scene_.flat();
  if (depth > options_.max_depth) return glm::vec3(0.0f);
  const raycast::Hit hit = scene_.intersect(origin, dir, 0.0f);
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
    const raycast::Hit exit = front ? scene_.intersect(p + dir * eps, dir, 0.0f) : hit;
    const float length = exit ? exit.t : 0.0f;
    const float t = std::exp(-m.param * length);
    return (1 - t) * m.emission + t * radiance(p + dir * eps, dir, depth, light_side, rng);
  }
  glm::vec3 out(0.0f);
  auto diffuse = [&](const glm::vec3& normal, const glm::vec3& from) {
    return m.emission + albedo_at(material, p) / kPi * lights_.direct_irradiance(from, normal, std::uint32_t(light_side), rng);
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
  } else if (front || m.kind == NU_MATERIAL_CARD) {
    // The side seen (a card's back too); a card also sends out what it lets through of the light
    // on its other side: Le + albedo / pi * (E_this_side + transmission * E_other_side).
    const glm::vec3 seen = front ? n : -n, lift = front ? hit.normal : -hit.normal;
    out += diffuse(seen, p + lift * eps);
    if (m.kind == NU_MATERIAL_CARD && m.param > 0.0f) out += m.param * (diffuse(-seen, p - lift * eps) - m.emission);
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

io::Image WhittedTracer::render(const std::function<void(std::size_t, std::size_t)>& progress) const {
  io::Image image(options_.width, options_.height);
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
