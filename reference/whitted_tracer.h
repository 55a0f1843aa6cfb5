// The offline renderer of the reference (the second source write-up, on Embree): Whitted ray
// tracing of a flattened scene through a pinhole camera.
// - Diffuse surfaces: emission plus albedo (times its texture) / pi times the direct irradiance
//   from emissive triangles and quads (the only lights, as everywhere in Nusselt), estimated with
//   stratified samples on the emitters and shadow rays that pass through see-through surfaces:
//   a sheet lets 1 - opacity through (times 1 - Fresnel reflectance if it refracts), a volume
//   exp(-extinction * length), so overlapping shadows multiply and stay plausible.
// - Mirrors: reflectance times the reflected ray. Transparent materials: their opacity shows the
//   diffuse shading, the rest is refracted by Snell's law with exact dielectric Fresnel weights
//   (total internal reflection included), or passes straight on when ior = 1.
// - Cards: each side shows Le + albedo / pi * (E_this_side + transmission * E_other_side). Clouds and atmospheres
//   absorb (and emit) along the ray; they do not scatter light in the image.
// - Triangles shade with interpolated (Phong) normals; n x n jittered samples per pixel; tiles
//   on TBB's thread pool. Every pixel is a pure function of (seed, pixel), so an image is
//   bit-identical whatever the thread count or the order tiles are rendered in.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "reference/emitter_sampler.h"
#include "engine/io/image.h"
#include "engine/raycast/ray_scene.h"
#include "reference/sampling.h"
#include "reference/texture_sampler.h"
#include "engine/scene/scene.h"

namespace nusselt::reference {

struct TraceOptions {
  int width = 640, height = 360;
  int supersampling = 2;   // n x n jittered samples per pixel
  int light_samples = 16;  // emitter samples per diffuse shading point (rounded up to a square)
  int max_depth = 8;       // reflections and refractions followed
  std::uint64_t seed = 1;
};

// A pinhole camera from the scene's camera description.
struct PinholeCamera {
  glm::vec3 position, forward, right, up;  // right and up scaled to the image plane at distance 1
  PinholeCamera(const scene::Camera& camera, int width, int height);
  // Direction through image point (x, y) in pixels (origin top-left).
  glm::vec3 direction(float x, float y, int width, int height) const;
};

class WhittedTracer {
 public:
  // `scene` (and its flat scene and materials) must outlive the tracer.
  WhittedTracer(const raycast::RayScene& scene, const scene::Camera& camera, const TraceOptions& options);

  // The whole image; `progress(done, total)` is called from the calling thread as rows of tiles finish.
  io::Image render(const std::function<void(std::size_t, std::size_t)>& progress = {}) const;
  // One pixel at full quality (what render() puts there).
  glm::vec3 pixel(int x, int y) const;
  // A cheap preview of pixel (x, y): one sample through its centre, a quarter of the light samples.
  glm::vec3 preview(int x, int y) const;

  void set_camera(const scene::Camera& camera);
  const TraceOptions& options() const { return options_; }

  // Radiance arriving at `origin` from `direction`, `depth` reflections deep.
  glm::vec3 radiance(const glm::vec3& origin, const glm::vec3& direction, int depth, int light_side, Pcg32& rng) const;

 private:
  glm::vec3 shading_normal(const raycast::Hit& hit) const;
  glm::vec3 albedo_at(std::uint32_t material, const glm::vec3& p) const;

  const raycast::RayScene& scene_;
  TraceOptions options_;
  PinholeCamera camera_;
  TextureSampler textures_;
  EmitterSampler lights_;
};

}  // namespace nusselt::reference
