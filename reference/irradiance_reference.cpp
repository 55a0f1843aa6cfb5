// Monte Carlo estimation per point, bounce passes, threads (see irradiance_reference.h).
#include "reference/irradiance_reference.h"

#include <atomic>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/vec4.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "reference/emitter_sampler.h"
#include "reference/sampling.h"
#include "engine/scene/two_sided_points.h"

namespace nusselt::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Independent stratified sample sets per point: the standard error comes from their spread.
constexpr std::uint32_t kReplicas = 16;

struct Sampling {
  std::uint32_t replicas, side;  // replicas x side^2 samples
};

struct Estimate {
  glm::vec3 irradiance{0.0f}, standard_error{0.0f};
  std::uint64_t rays = 0;
};

// E = pi * mean of the incoming radiance over cosine-weighted directions (plus, with a light
// sampler, the emitters' direct irradiance by as many emitter samples). The samples form
// `replicas` independent stratified sets of side^2 jittered strata each; the standard error is
// that of the replicas' means (an honest error for a stratified estimate, which the spread of
// single samples would overstate many times over).
Estimate estimate(const scene::FlatScene& scene, const IncomingRadiance& incoming, const EmitterSampler* lights,
                  std::uint32_t point, const Sampling& sampling, int depth, Pcg32& rng, float origin_offset) {
  const Frame frame(scene.points[point].normal);
  const glm::vec3 origin = view_origin(scene, point, origin_offset);
  const std::uint32_t per_replica = sampling.side * sampling.side;
  glm::dvec3 sum(0.0), sum_sq(0.0);
  Estimate e;
  for (std::uint32_t r = 0; r < sampling.replicas; ++r) {
    glm::dvec3 replica(0.0);
    for (std::uint32_t k = 0; k < per_replica; ++k) {
      const glm::vec3 d = frame.to_world(cosine_weighted(stratified(k, sampling.side, rng)));
      replica += glm::dvec3(incoming(origin, d, depth, rng, e.rays, &frame.n));
    }
    replica /= double(per_replica);
    if (lights) replica += glm::dvec3(lights->direct_irradiance(origin, frame.n, sampling.side, rng, true)) / kPi;
    sum += replica;
    sum_sq += replica * replica;
  }
  const double n = sampling.replicas;
  const glm::dvec3 mean = sum / n;
  const glm::dvec3 variance = n > 1 ? glm::max(glm::dvec3(0.0), (sum_sq - n * mean * mean) / (n - 1)) : glm::dvec3(0.0);
  e.irradiance = glm::vec3(kPi * mean);
  e.standard_error = glm::vec3(kPi * glm::sqrt(variance / n));
  return e;
}

}  // namespace

glm::vec3 view_origin(const scene::FlatScene& scene, std::uint32_t point, float origin_offset) {
  const gpu::GpuPoint& p = scene.points[point];
  return p.position + p.normal * origin_offset + glm::vec3(scene.view_nudges[point]);
}

ReferenceSolution reference_irradiance(const scene::FlatScene& scene, const ReferenceOptions& options) {
  if (options.bounces < 0) throw std::invalid_argument("bounces must be >= 0");
  if (options.samples == 0) throw std::invalid_argument("samples must be at least 1");
  const auto point_count = static_cast<std::uint32_t>(scene.points.size());
  for (std::uint32_t v : options.views)
    if (v >= point_count) throw std::invalid_argument(fmt::format("view point {} beyond the {} points", v, point_count));
  // A two-sided view's radiance needs its other side's irradiance: that side is estimated too.
  std::vector<std::uint32_t> views = scene::with_other_sides(scene, options.views), every(point_count);
  std::iota(every.begin(), every.end(), 0u);
  if (views.empty()) views = every;

  ReferenceSolution out;
  Sampling sampling;
  sampling.replicas = std::min<std::uint32_t>(kReplicas, options.samples);
  sampling.side = static_cast<std::uint32_t>(std::ceil(std::sqrt(double(options.samples) / sampling.replicas) - 1e-9));
  out.samples = sampling.replicas * sampling.side * sampling.side;
  out.irradiance.assign(point_count, glm::vec3(0.0f));
  out.radiance = out.irradiance;
  out.standard_error = out.irradiance;
  if (point_count == 0) return out;

  const raycast::RayScene rays(scene);
  const EmitterSampler lights(rays);
  const EmitterSampler* light_sampler = options.light_sampling && !lights.empty() ? &lights : nullptr;
  IncomingRadiance incoming(rays, options.model);
  incoming.set_light_sampler(light_sampler);
  std::vector<glm::vec3> emission(point_count);
  for (std::uint32_t i = 0; i < point_count; ++i) emission[i] = scene.materials[scene.points[i].material].emission;

  // The passes: consistent, B passes over every point, then the views; physical, the views once.
  const bool consistent = options.model == Model::Consistent;
  const int passes = consistent ? options.bounces + 1 : 1;
  std::size_t total = 0, done = 0;
  for (int pass = 0; pass < passes; ++pass) total += pass + 1 < passes ? every.size() : views.size();

  std::vector<glm::vec3> radiance_in = emission;
  std::vector<Estimate> estimates(point_count);
  std::atomic<std::uint64_t> ray_count{0};
  for (int pass = 0; pass < passes; ++pass) {
    const std::vector<std::uint32_t>& points = pass + 1 < passes ? every : views;
    incoming.set_vertex_radiance(&radiance_in);
    const int depth = consistent ? 0 : options.bounces;
    // Chunks of ~1 % so progress is reported from this thread; each chunk runs in parallel.
    const std::size_t chunk = std::max<std::size_t>(1, points.size() / 100);
    for (std::size_t first = 0; first < points.size(); first += chunk) {
      const std::size_t last = std::min(points.size(), first + chunk);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(first, last), [&](const tbb::blocked_range<std::size_t>& r) {
        std::uint64_t local = 0;
        for (std::size_t k = r.begin(); k != r.end(); ++k) {
          const std::uint32_t p = points[k];
          Pcg32 rng(options.seed, std::uint64_t(p) * std::uint64_t(passes) + std::uint64_t(pass));
          estimates[p] = estimate(scene, incoming, light_sampler, p, sampling, depth, rng, options.origin_offset);
          local += estimates[p].rays;
        }
        ray_count += local;
      });
      done += last - first;
      if (options.progress) options.progress(done, total);
    }
    std::vector<glm::vec3> radiance_out = emission;
    for (std::uint32_t p : points) {
      const gpu::GpuMaterial& m = scene.materials[scene.points[p].material];
      // A card's side adds what it lets through of its other side's light (scene/two_sided_points.h).
      const glm::vec3 e = estimates[p].irradiance +
                          scene::let_through(scene, p) * estimates[scene::other_side(scene, p)].irradiance;
      radiance_out[p] = m.emission + m.albedo * e / float(kPi);
    }
    radiance_in = std::move(radiance_out);
  }
  for (std::uint32_t p : options.views.empty() ? views : options.views) {
    out.irradiance[p] = estimates[p].irradiance;
    out.standard_error[p] = estimates[p].standard_error;
    out.radiance[p] = radiance_in[p];
  }
  out.rays = ray_count;
  return out;
}

}  // namespace nusselt::reference
