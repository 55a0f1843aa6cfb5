// Several suns of different colours (the valley_two_suns built-in): each sun's light reaches the
// terrain, the foliage, the clouds and the atmosphere shell with the sun's own colour, the
// atmosphere then glows in each, and the light of both is the sum of each one's.
#include <map>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "gi/irradiance_solver.h"
#include "tests/cpp/gl_test_context.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/flatten.h"

namespace nusselt::gi {
namespace {

class TwoSuns : public ::testing::Test {
 protected:
  void SetUp() override { context_ = test::debug_context(gl::Backend::Egl); }
  std::unique_ptr<gl::Context> context_;
};

// Within 1e-4 of each other, channel by channel, relative to the larger.
void expect_close(const glm::vec3& a, const glm::vec3& b, const std::string& what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(a[c], b[c], 1e-4f * std::max(std::abs(a[c]), std::abs(b[c])) + 1e-30f) << what << " channel " << c;
}

TEST_F(TwoSuns, EachSunLightsTheWorldInItsColour) {
  const scene::Scene both = scene::make_builtin_scene("valley_two_suns");
  ASSERT_EQ(both.suns.size(), 2u);
  ASSERT_GT(both.suns[0].direction_at(0).y, 0.2f);  // both well up at time 0
  ASSERT_GT(both.suns[1].direction_at(0).y, 0.2f);
  EXPECT_NE(both.suns[0].direction_at(100), both.suns[1].direction_at(100)) << "different orbits";
  // One sun alone: the other left out (suns flatten last, so every other point keeps its index).
  const auto alone = [&](std::size_t k) {
    scene::Scene s = both;
    s.suns = {both.suns[k]};
    return scene::flatten(s);
  };
  const scene::FlatScene flat = scene::flatten(both), lit_by[2] = {alone(0), alone(1)};

  // Probes: about 60 points of each lit instance, fronts and backs of cards alike.
  const char* instances[] = {"terrain", "foliage", "clouds", "atmosphere"};
  SolveOptions options;  // B = 0: what the suns send directly
  std::vector<std::pair<std::string, std::uint32_t>> probes;
  for (const char* name : instances) {
    const scene::FlatInstance& inst = *scene::find_instance(flat, name);
    const std::uint32_t step = std::max(1u, inst.point_count / 60);
    for (std::uint32_t p = inst.first_point; p < inst.first_point + inst.point_count; p += step) {
      options.views.push_back(p);
      probes.emplace_back(name, p);
    }
  }
  const Solution sum = solve_irradiance(flat, options);
  const Solution each[2] = {solve_irradiance(lit_by[0], options), solve_irradiance(lit_by[1], options)};

  const std::uint32_t air = scene::find_instance(flat, "atmosphere")->first_point;
  const glm::vec3 atmosphere_albedo = flat.materials[flat.points[air].material].albedo;
  for (int k = 0; k < 2; ++k) {
    const glm::vec3 colour = both.suns[k].radiance / both.suns[k].radiance.y;
    std::map<std::string, int> lit;
    for (const auto& [name, p] : probes) {
      const glm::vec3 e = each[k].irradiance[p];
      if (!(e.y > 0)) continue;
      ++lit[name];
      // Its colour: the sun's (what lies between, air and cloud, takes the same share of each channel).
      expect_close(e / e.y, colour, fmt::format("{} point {} under sun {}", name, p, both.suns[k].name));
      if (std::string(name) == "atmosphere")  // it glows in the sun's light, tinted by its albedo
        expect_close(each[k].radiance[p], atmosphere_albedo * e * float(1 / 3.14159265358979), "atmosphere glow");
    }
    for (const char* name : instances) EXPECT_GT(lit[name], 0) << name << " gets no light from " << both.suns[k].name;
  }
  // Both suns: the sum of each one's light.
  for (const auto& [name, p] : probes)
    expect_close(sum.irradiance[p], each[0].irradiance[p] + each[1].irradiance[p],
                 fmt::format("{} point {}", name, p));
}

}  // namespace
}  // namespace nusselt::gi
