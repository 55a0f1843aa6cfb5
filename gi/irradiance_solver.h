// Per-point irradiance of a flattened scene: the hemisphere kernel over every point, iterated
// for bounces (docs/bounces.md). Pass 0 sees the emitters only; pass k sees the radiance
// L = Le + albedo * E / pi of pass k - 1, so "B bounces" takes B + 1 passes.
// - Jacobi: every view of a pass reads the previous pass's radiance (two buffers, ping-pong):
//   reproducible bounce counts.
// - In place: after each chunk of views the new radiance replaces the old, so later chunks of
//   the same pass already see it ("infinite bounces" converge in fewer passes). Deterministic
//   for a given chunk size.
// The relative change of the radiance, sum |L_k - L_k-1| / sum |L_k| over points and channels,
// is reported per pass; iteration stops early once it falls below the tolerance.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "gi/hemisphere_kernel.h"
#include "engine/scene/flatten.h"

namespace nusselt::gi {

enum class BounceMode { Jacobi, InPlace };

inline KernelConfig with_sun_light() {
  KernelConfig config;
  config.sun_light = true;
  return config;
}

struct SolveOptions {
  // Its `transmittance` is chosen from the scene by solve_irradiance, and its `sun_light` holds
  // only where the scene has suns: true (the default here) lights every point from them with the
  // sun pass, exact at every elevation (gi/sun_light_pass.h); false, from the views' pixels.
  KernelConfig kernel = with_sun_light();
  int bounces = 0;                     // B >= 0
  BounceMode mode = BounceMode::Jacobi;
  double tolerance = 0.0;              // stop when the relative change is below it (0: never)
  std::uint32_t chunk = 1024;          // views per dispatch
  float origin_offset = kDefaultOriginOffset;
  bool lod = true;  // select triangles per view by LOD; false: every view draws the finest levels
  // Flat patches refine by the radiance each pass reads (gi/radiance_refinement.h); false: by
  // their levels' shading error alone, whatever the light.
  bool radiance_refinement = true;
  // The points to report (empty: all): a probe of a few points in a large scene. The others get
  // no irradiance (zero) and their emission as radiance in the solution. With bounces, every
  // pass but the last still renders every point, since the light a probe receives is reflected
  // by all of them; only the last renders the probes (at B = 0 that is the only pass).
  std::vector<std::uint32_t> views;
};

struct PassStats {
  int pass = 0;
  std::uint32_t views = 0;       // points this pass rendered
  double relative_change = 1.0;  // 1 for pass 0 (everything is new)
  double gpu_ms = 0.0;
  double triangles_visited_per_view = 0.0;     // tested against LOD thresholds
  double triangles_rasterized_per_view = 0.0;  // drawn and above the horizon
  double triangles_culled_per_view = 0.0;      // coarsest-level triangles under culled tree nodes
  double triangles_recorded_per_view = 0.0;    // triangles of the recorded cut (one walk per view)
  // Pass 0 only: the sun pass (its time is in gpu_ms too) and the finest triangles it tested its
  // rays against, per view.
  double sun_gpu_ms = 0.0;
  double sun_triangles_tested_per_view = 0.0;
  std::uint32_t views_walked_again = 0;        // views whose cut overflowed the record: every pass walked
  std::uint64_t queue_overflows = 0;
};

struct Solution {
  std::vector<glm::vec3> irradiance;  // E per point (zero for points not rendered)
  std::vector<glm::vec3> radiance;    // L = Le + albedo * E / pi per point
  std::vector<PassStats> passes;
  std::uint32_t finest_triangles = 0;  // what every view would draw without LOD
  bool converged = false;                // the tolerance stopped the iteration
};

// Needs a current GL 4.3 context. Throws std::invalid_argument for bad options and
// std::runtime_error if the kernel ever produced a non-finite value (it must not).
Solution solve_irradiance(const scene::FlatScene& scene, const SolveOptions& options);

}  // namespace nusselt::gi
