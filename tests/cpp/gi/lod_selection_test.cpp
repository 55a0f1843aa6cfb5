// LOD selection in the kernel: a terrain under an emitting dome lit with LOD on and off agrees
// to within the levels' geometric error, LOD visits fewer triangles, the walk is deterministic,
// and a full list overflows safely (the parent is drawn, the event counted) and keeps the
// refinements nearest the view point.
#include <algorithm>
#include <cstdio>
#include <cstring>

#include <gtest/gtest.h>

#include "tests/cpp/gi/emitting_shell.h"
#include "gi/irradiance_solver.h"
#include "tests/cpp/gl_test_context.h"
#include "engine/scene/flatten.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene.h"

namespace nusselt::gi {
namespace {

scene::Scene hills(double base_cells = 8) {
  scene::Scene s;
  scene::Material ground, sky;
  ground.id = "ground";
  ground.albedo = glm::vec3(0.3f);
  sky.id = "sky";
  sky.albedo = glm::vec3(0.0f);
  sky.emission = glm::vec3(1.0f);
  s.materials = {ground, sky};
  s.add_instance(s.add_generated_mesh("terrain", "heightfield",
                                      scene::ParamSet{{"size", 400.0}, {"amplitude", 30.0}, {"valley_depth", 20.0},
                                                      {"feature_size", 100.0}, {"base_cells", base_cells},
                                                      {"levels", 4.0}, {"material", std::string("ground")}}));
  s.add_instance(s.add_generated_mesh("dome", "sphere",
                                      scene::ParamSet{{"radius", 1000.0}, {"segments", 32.0}, {"rings", 16.0},
                                                      {"inward", true}, {"material", std::string("sky")}}));
  return s;
}

class Lod : public ::testing::Test {
 protected:
  void SetUp() override { context_ = test::debug_context(gl::Backend::Egl); }
  std::unique_ptr<gl::Context> context_;
};

// Every 5th point of the terrain (the first instance).
std::vector<std::uint32_t> terrain_probes(const scene::FlatScene& flat) {
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < flat.instances[0].point_count; i += 5) v.push_back(i);
  return v;
}

TEST_F(Lod, AgreesWithTheFullMeshToWithinItsGeometricError) {
  const scene::FlatScene flat = scene::flatten(hills());
  SolveOptions options;
  options.kernel.resolution = 16;
  options.views = terrain_probes(flat);
  const Solution with = solve_irradiance(flat, options);
  options.lod = false;
  const Solution without = solve_irradiance(flat, options);
  EXPECT_LT(with.passes[0].triangles_visited_per_view, 0.5 * without.passes[0].triangles_visited_per_view);
  EXPECT_EQ(with.passes[0].queue_overflows, 0u);
  // The terrain's points (the first instance): the coarse levels deviate from the surface by
  // about a pixel at the distance where they are drawn, so the irradiance moves by a few per
  // mille on average, and a few per cent at worst, where a nearby ridge is drawn coarser.
  std::vector<double> rel;
  for (std::uint32_t i : options.views)
    rel.push_back(std::abs(with.irradiance[i].x - without.irradiance[i].x) / std::max(without.irradiance[i].x, 1e-6f));
  std::sort(rel.begin(), rel.end());
  double mean = 0;
  for (double r : rel) mean += r / rel.size();
  EXPECT_LT(mean, 0.01);
  EXPECT_LT(rel[rel.size() * 99 / 100], 0.03);
  // The worst points sit in folds, or on the terrain's rim, where a coarse neighbour drawn beyond
  // its refinement distance passes a little above them: LOD's known worst case, bounded here so
  // that a regression shows. Relative to E it is largest where a point sees almost no sky (one
  // rim point of the 845 keeps 0.35 % of the open sky: 0.011 becomes 0.018 with per-triangle
  // refinement distances), so the relative bound holds over the points that see at least 5 % of
  // it (measured 2.7 %; about 1.9 % with the levels' distances) and the absolute one, in units
  // of the open sky's pi, over every point (measured 2.3 %; about 1.6 %).
  double worst_lit = 0, worst_absolute = 0;
  for (std::uint32_t i : options.views) {
    const double off = without.irradiance[i].x, change = std::abs(with.irradiance[i].x - off);
    if (off >= 0.05 * 3.14159265) worst_lit = std::max(worst_lit, change / off);
    worst_absolute = std::max(worst_absolute, change / 3.14159265);
  }
  EXPECT_LT(worst_lit, 0.05);
  EXPECT_LT(worst_absolute, 0.03);
  std::printf("LOD on vs off, terrain points: mean %.4f, p99 %.4f, max %.4f relative (%.4f where 5 %% of the sky shows), "
              "max %.4f of pi\n",
              mean, rel[rel.size() * 99 / 100], rel.back(), worst_lit, worst_absolute);
}

TEST_F(Lod, TheWalkIsDeterministic) {
  const scene::FlatScene flat = scene::flatten(hills());
  SolveOptions options;
  options.kernel.resolution = 16;
  options.views = terrain_probes(flat);
  const Solution a = solve_irradiance(flat, options);
  options.chunk = 333;
  const Solution b = solve_irradiance(flat, options);
  EXPECT_EQ(std::memcmp(a.irradiance.data(), b.irradiance.data(), a.irradiance.size() * sizeof(glm::vec3)), 0);
  EXPECT_EQ(a.passes[0].triangles_visited_per_view, b.passes[0].triangles_visited_per_view);
}

TEST_F(Lod, AFullListDrawsTheParentAndCountsTheOverflow) {
  // 24 x 24 x 2 coarsest triangles that all want refining: more child ranges than a list holds.
  // Only the coarsest level's: refining every level at any distance would draw the whole finest
  // level in every view, past llvmpipe's loop limit (NU_LOOP_PROBE_TRIPS), and the solver refuses
  // such views.
  scene::FlatScene flat = scene::flatten(hills(24));
  const gpu::GpuLodLevel& coarsest = flat.levels[flat.instances[0].first_level];
  for (std::uint32_t t = coarsest.first_triangle; t < coarsest.first_triangle + coarsest.triangle_count; ++t)
    if (flat.children[t].count > 0) flat.children[t].distance_threshold = 1e9f;
  ASSERT_GT(coarsest.triangle_count, NU_LOD_QUEUE_CAPACITY / 2);
  SolveOptions options;
  options.kernel.resolution = 8;
  options.views = {0, 1000, 20000, 37000};  // a few probes of the 37,731 points
  const Solution r = solve_irradiance(flat, options);
  EXPECT_GT(r.passes[0].queue_overflows, 0u);
  for (const glm::vec3& e : r.irradiance) {
    ASSERT_TRUE(std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.z));
    ASSERT_LE(e.x, 3.1416f);  // never more than the dome's pi
  }
}

// Inside an emitting sphere with levels every view sees pi, if the triangles around the view point
// are refined: a coarser level's chords lie in front of the finest surface and show the view
// their backs. Asking for 100 times the refinement at R = 64 (whose lists hold 192 entries; at
// R = 16 the neighbours' merged child ranges fit since the walk joins them) fills every list; when the refused items were
// the last in item order, the chords next to the view point were often among them and those views
// came out black (0.3 % of pi). With the round decided again at tighter distances they keep
// their refinement.
TEST_F(Lod, AnOverflowingListKeepsTheRefinementsNearestTheView) {
  const scene::Scene s = test::emitting_shell(0.0f);
  SolveOptions options;
  options.kernel.resolution = 64;
  options.kernel.lod_pixels = 0.01f;
  const scene::FlatScene flat = scene::flatten(s);
  for (std::uint32_t i = 0; i < flat.points.size(); i += 1500) options.views.push_back(i);
  const Solution r = solve_irradiance(flat, options);
  EXPECT_GT(r.passes[0].queue_overflows, 0u);
  for (std::uint32_t p : options.views) EXPECT_NEAR(r.irradiance[p].x, 3.14159265f, 0.003f) << "point " << p;
}

}  // namespace
}  // namespace nusselt::gi
