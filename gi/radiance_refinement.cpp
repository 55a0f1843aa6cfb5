// Flat patches refined by their radiance (gi/radiance_refinement.h). Float arithmetic in a
// fixed order, mirrored by the harness (harness/nusselt_harness/radiance_refinement.py).
#include "gi/radiance_refinement.h"

#include <algorithm>

namespace nusselt::gi {
namespace {

float max3(const glm::vec3& v) { return std::max(v.x, std::max(v.y, v.z)); }

}  // namespace

void refine_by_radiance(const scene::FlatScene& scene, const std::vector<glm::vec4>& radiance,
                        std::vector<gpu::GpuChildRange>& children) {
  float brightest = 0;
  for (const scene::ShadingSample& s : scene.shading_samples) brightest = std::max(brightest, max3(radiance[s.point]));
  for (const scene::ShadedRefinement& r : scene.shaded_refinements) {
    const gpu::GpuTriangle& tri = scene.triangles[r.triangle];
    const glm::vec3 la(radiance[tri.a]), lb(radiance[tri.b]), lc(radiance[tri.c]);
    float departure = 0;
    for (std::uint32_t k = r.first_sample; k < r.first_sample + r.sample_count; ++k) {
      const scene::ShadingSample& s = scene.shading_samples[k];
      const glm::vec3 shown = s.weights.x * la + s.weights.y * lb + s.weights.z * lc;
      departure = std::max(departure, max3(glm::abs(glm::vec3(radiance[s.point]) - shown)));
    }
    const float share = brightest > 0 ? std::min(1.0f, departure / (scene::kRadianceTolerance * brightest)) : 0.0f;
    children[r.triangle].distance_threshold = std::max(r.geometric_distance, share * r.shading_distance);
  }
}

}  // namespace nusselt::gi
