// Flat patches refined by their radiance: even light (black, uniform or linear across the patch)
// lets every coarse triangle stay coarse; a point that departs from its interpolation refines the
// triangles above it, at their full shading distance, and only those.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "gi/radiance_refinement.h"
#include "engine/scene/flatten.h"
#include "engine/scene/scene.h"

namespace nusselt::gi {
namespace {

// One floor quad of 8 x 8 cells with four levels (1, 2, 4 and 8 cells per side).
scene::FlatScene patch() {
  scene::Scene s;
  s.name = "patch";
  scene::Material floor;
  floor.id = "floor";
  floor.albedo = glm::vec3(0.5f);
  s.materials = {floor};
  s.add_instance(s.add_generated_mesh("floor", "quad",
                                      scene::ParamSet{{"p0", glm::vec3(-2, 0, 2)}, {"p1", glm::vec3(2, 0, 2)},
                                                      {"p2", glm::vec3(2, 0, -2)}, {"p3", glm::vec3(-2, 0, -2)},
                                                      {"subdivisions", 8.0}, {"levels", 4.0},
                                                      {"material", std::string("floor")}}));
  return scene::flatten(s);
}

std::vector<glm::vec4> lit(const scene::FlatScene& flat, float (*radiance)(const glm::vec3&)) {
  std::vector<glm::vec4> out;
  for (const gpu::GpuPoint& p : flat.points) out.emplace_back(radiance(p.position), 0.5f * radiance(p.position), 0.0f, 0.0f);
  return out;
}

TEST(RadianceRefinement, TheFlattenerRecordsEveryCoarseTriangleOfAPatchWithThePointsBelowIt) {
  const scene::FlatScene flat = patch();
  // The coarse levels' triangles: 2 + 8 + 32.
  ASSERT_EQ(flat.shaded_refinements.size(), 42u);
  for (const scene::ShadedRefinement& r : flat.shaded_refinements) {
    EXPECT_EQ(r.geometric_distance, 0.0f) << "a flat patch has no geometric error";
    EXPECT_GT(r.shading_distance, 0.0f);
    EXPECT_EQ(flat.children[r.triangle].distance_threshold, r.shading_distance) << "the static rule";
    // A triangle over k x k finest cells holds the (k + 1)(k + 2) / 2 grid points of its half.
    std::uint32_t k = 1;
    while ((k + 1) * (k + 2) / 2 < r.sample_count) ++k;
    EXPECT_EQ((k + 1) * (k + 2) / 2, r.sample_count) << "triangle " << r.triangle;
    for (std::uint32_t s = r.first_sample; s < r.first_sample + r.sample_count; ++s) {
      const glm::vec3 w = flat.shading_samples[s].weights;
      EXPECT_NEAR(w.x + w.y + w.z, 1.0f, 1e-6f);
    }
  }
}

TEST(RadianceRefinement, EvenLightKeepsEveryCoarseTriangleCoarse) {
  const scene::FlatScene flat = patch();
  std::vector<gpu::GpuChildRange> children = flat.children;
  refine_by_radiance(flat, lit(flat, [](const glm::vec3&) { return 0.0f; }), children);
  for (const scene::ShadedRefinement& r : flat.shaded_refinements) EXPECT_EQ(children[r.triangle].distance_threshold, 0.0f);
  refine_by_radiance(flat, lit(flat, [](const glm::vec3&) { return 3.0f; }), children);
  for (const scene::ShadedRefinement& r : flat.shaded_refinements) EXPECT_EQ(children[r.triangle].distance_threshold, 0.0f);
  // Linear light is interpolated exactly, up to float rounding (1e-6 of the light against the
  // tolerance of 1e-2: a ten-thousandth of the shading distance at most).
  refine_by_radiance(flat, lit(flat, [](const glm::vec3& x) { return 2.0f + 0.4f * x.x - 0.3f * x.z; }), children);
  for (const scene::ShadedRefinement& r : flat.shaded_refinements)
    EXPECT_LE(children[r.triangle].distance_threshold, 1e-4f * r.shading_distance);
}

TEST(RadianceRefinement, APointThatDepartsRefinesTheTrianglesAboveIt) {
  const scene::FlatScene flat = patch();
  // A bright spot at a finest grid point of odd indices, a vertex of no coarse level.
  const glm::vec3 spot(-1.5f, 0.0f, 1.5f);  // grid (1, 1)
  auto at_spot = [&](const glm::vec3& x) { return glm::length(x - spot) < 1e-3f; };
  std::vector<glm::vec4> light(flat.points.size(), glm::vec4(1.0f, 0.5f, 0.0f, 0.0f));
  std::uint32_t spots = 0;
  for (std::size_t i = 0; i < flat.points.size(); ++i)
    if (at_spot(flat.points[i].position)) light[i] = glm::vec4(2.0f, 1.0f, 0.0f, 0.0f), ++spots;
  ASSERT_EQ(spots, 1u);
  std::vector<gpu::GpuChildRange> children = flat.children;
  refine_by_radiance(flat, light, children);
  std::uint32_t refined = 0;
  for (const scene::ShadedRefinement& r : flat.shaded_refinements) {
    bool above = false;
    for (std::uint32_t s = r.first_sample; s < r.first_sample + r.sample_count; ++s)
      above = above || at_spot(flat.points[flat.shading_samples[s].point].position);
    // Above it the departure is half the brightest radiance, 50 x the tolerance: full distance.
    EXPECT_EQ(children[r.triangle].distance_threshold, above ? r.shading_distance : 0.0f) << "triangle " << r.triangle;
    refined += above ? 1 : 0;
  }
  EXPECT_GE(refined, 3u) << "at least one triangle per coarse level";
}

}  // namespace
}  // namespace nusselt::gi
