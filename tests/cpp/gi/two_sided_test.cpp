// Two-sided cards: every card vertex is a front point and a back point, each rendered as its own
// view, and each side sends out Le + albedo / pi * (E_this_side + transmission * E_other_side).
// Held against Lambert's closed form for a lamp that lights the card from behind only.
#include <cmath>

#include <gtest/gtest.h>

#include "gi/irradiance_solver.h"
#include "gi/lighting_lod.h"
#include "tests/cpp/gl_test_context.h"
#include "reference/irradiance_reference.h"
#include "engine/scene/flatten.h"
#include "engine/scene/scene_json.h"
#include "engine/scene/two_sided_points.h"

namespace nusselt::gi {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kAlbedo = 0.6f, kTransmission = 0.5f, kLamp = 2.0f;

// A card (0.2 m square at the origin, facing +y) above a 1 m square lamp facing it from 0.5 m
// below: the lamp lights only the card's back. Above it, 0.3 m up and facing down, a small black
// sensor that sees only the card's front (and reflects nothing).
const char* kCardOverLamp = R"({
  "format": "nusselt-scene", "version": 1, "name": "card_over_lamp",
  "materials": [
    {"id": "leaf", "kind": "card", "albedo": [0.6, 0.6, 0.6], "transmission": 0.5},
    {"id": "lamp", "emission": [2, 2, 2], "albedo": [0, 0, 0]},
    {"id": "sensor", "albedo": [0, 0, 0]}
  ],
  "meshes": [
    {"name": "card", "generator": "quad", "params": {"subdivisions": 2, "material": "leaf"}},
    {"name": "lamp", "generator": "quad", "params": {"subdivisions": 1, "material": "lamp"}},
    {"name": "sensor", "generator": "quad", "params": {"subdivisions": 2, "material": "sensor"}}
  ],
  "nodes": [
    {"name": "card", "mesh": "card", "scale": [0.2, 1, 0.2]},
    {"name": "lamp", "mesh": "lamp", "translation": [0, -0.5, 0]},
    {"name": "sensor", "mesh": "sensor", "translation": [0, 0.3, 0], "rotation": [1, 0, 0, 0], "scale": [0.1, 1, 0.1]}
  ]
})";

// Lambert's closed form: the irradiance at the origin, normal -y, from a polygon of radiance 1.
double polygon_irradiance_below(const std::vector<glm::dvec3>& polygon) {
  double total = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3 a = glm::normalize(polygon[i]), b = glm::normalize(polygon[(i + 1) % polygon.size()]);
    const glm::dvec3 g = glm::cross(a, b);
    total += std::atan2(glm::length(g), glm::dot(a, b)) * -glm::normalize(g).y;
  }
  return std::abs(total) / 2;
}

scene::FlatScene card_over_lamp() { return scene::flatten(scene::parse_scene_json(kCardOverLamp, "card_over_lamp")); }

TEST(TwoSidedPoints, EveryCardVertexIsFollowedByItsBack) {
  const scene::FlatScene flat = card_over_lamp();
  const scene::FlatInstance& card = *scene::find_instance(flat, "card");
  const scene::FlatInstance& lamp = *scene::find_instance(flat, "lamp");
  ASSERT_EQ(card.point_count, 2u * 9u);  // a 2 x 2 quad's 9 vertices, two sides each
  EXPECT_EQ(lamp.point_count, 4u);       // one-sided
  for (std::uint32_t p = card.first_point; p < card.first_point + card.point_count; p += 2) {
    const gpu::GpuPoint &front = flat.points[p], &back = flat.points[p + 1];
    EXPECT_EQ(front.flags, NU_SIDE_FRONT);
    EXPECT_EQ(back.flags, NU_SIDE_BACK);
    EXPECT_EQ(front.position, back.position);
    EXPECT_EQ(back.normal, -front.normal);
    EXPECT_EQ(front.material, back.material);
    EXPECT_EQ(flat.view_nudges[p], flat.view_nudges[p + 1]);
    EXPECT_EQ(scene::other_side(flat, p), p + 1);
    EXPECT_EQ(scene::other_side(flat, p + 1), p);
    EXPECT_FLOAT_EQ(scene::let_through(flat, p), kTransmission);
  }
  for (std::uint32_t p = lamp.first_point; p < lamp.first_point + lamp.point_count; ++p) {
    EXPECT_EQ(flat.points[p].flags, 0u);
    EXPECT_EQ(scene::other_side(flat, p), p);
    EXPECT_EQ(scene::let_through(flat, p), 0.0f);
  }
  // The triangles index the fronts only: a back face shows the corners' next points.
  for (const gpu::GpuTriangle& t : flat.finest_triangles())
    for (const std::uint32_t v : {t.a, t.b, t.c}) EXPECT_EQ(flat.points[v].flags & NU_SIDE_BACK, 0u);
  // A back takes its front's lighting sources, each corner's back in its place.
  const LightingLod lod = build_lighting_lod(flat);
  for (std::uint32_t p = card.first_point; p < card.first_point + card.point_count; p += 2) {
    const gpu::GpuPointSource& f = lod.sources[lod.points[p].first_source];
    const gpu::GpuPointSource& b = lod.sources[lod.points[p + 1].first_source];
    EXPECT_EQ(glm::uvec3(b.a, b.b, b.c), glm::uvec3(f.a, f.b, f.c) + 1u);
    EXPECT_EQ(b.direct, f.direct);
  }
}

class TwoSided : public ::testing::Test {
 protected:
  void SetUp() override { context_ = test::debug_context(gl::Backend::Egl); }
  std::unique_ptr<gl::Context> context_;
};

// Lit only from behind, the card's front shows albedo / pi * transmission * E_back, and its back
// E is Lambert's for the lamp (the kernel is exact for an unoccluded emitter: within 1e-3).
TEST_F(TwoSided, CardLitFromBehindGlowsOnItsFront) {
  const scene::FlatScene flat = card_over_lamp();
  const scene::FlatInstance& card = *scene::find_instance(flat, "card");
  const std::uint32_t front = card.first_point + 2 * 4, back = front + 1;  // the centre vertex
  ASSERT_EQ(flat.points[front].position, glm::vec3(0.0f));
  const double e_back = kLamp * polygon_irradiance_below({{-0.5, -0.5, 0.5}, {0.5, -0.5, 0.5}, {0.5, -0.5, -0.5},
                                                          {-0.5, -0.5, -0.5}});
  const Solution s = solve_irradiance(flat, SolveOptions{});
  EXPECT_EQ(s.irradiance[front], glm::vec3(0.0f)) << "only a black sensor is above the card";
  EXPECT_NEAR(s.irradiance[back].x, e_back, 1e-3 * e_back);
  const float glow = kAlbedo * float(1.0 / kPi) * kTransmission * s.irradiance[back].x;
  EXPECT_NEAR(s.radiance[front].x, glow, 1e-6f * glow);
  EXPECT_NEAR(s.radiance[back].x, kAlbedo / kPi * s.irradiance[back].x, 1e-6 * e_back);

  // A probe of the front alone: its back is rendered too (the radiance needs it), unreported.
  SolveOptions probe;
  probe.views = {front};
  const Solution p = solve_irradiance(flat, probe);
  EXPECT_EQ(p.radiance[front], s.radiance[front]);
  EXPECT_EQ(p.irradiance[back], glm::vec3(0.0f));
}

// The CPU reference under both models: the card's back E within three standard errors of
// Lambert's and its front's radiance the light let through; one bounce on, the sensor above sees
// the front's glow, the difference from no bounce (the lamp around the card, whose partial
// occlusion at the card's edges is the same in both and cancels). In the consistent model the
// kernel's glow agrees with the reference's to its accuracy and the reference's noise; in the
// physical model paths through the card give it within 5 % (interpolated vertex radiance against
// the continuous glow of a card whose back E varies by a few per cent across it).
TEST_F(TwoSided, ReferenceModelsSendTheLightThrough) {
  const scene::FlatScene flat = card_over_lamp();
  const scene::FlatInstance& card = *scene::find_instance(flat, "card");
  const scene::FlatInstance& sensor = *scene::find_instance(flat, "sensor");
  const std::uint32_t front = card.first_point + 2 * 4, above = sensor.first_point + 4;
  ASSERT_EQ(flat.points[above].position, glm::vec3(0.0f, 0.3f, 0.0f));
  const double e_back = kLamp * polygon_irradiance_below({{-0.5, -0.5, 0.5}, {0.5, -0.5, 0.5}, {0.5, -0.5, -0.5},
                                                          {-0.5, -0.5, -0.5}});
  const double glow = kAlbedo / kPi * kTransmission * e_back;
  const auto sensor_glow = [&](reference::Model model) {  // (glow, 3 standard errors)
    reference::ReferenceOptions options;
    options.model = model;
    options.samples = 65536;  // 3 standard errors of the glow: about 5 % of it
    options.views = {front, above};  // the card's back is estimated too, for the front's radiance
    const reference::ReferenceSolution direct = reference::reference_irradiance(flat, options);
    if (model == reference::Model::Consistent) {
      EXPECT_NEAR(direct.radiance[front].x, glow, 3 * 0.01 * glow);
    }
    options.bounces = 1;
    const reference::ReferenceSolution bounced = reference::reference_irradiance(flat, options);
    return std::pair(bounced.irradiance[above].x - direct.irradiance[above].x,
                     3 * (bounced.standard_error[above].x + direct.standard_error[above].x));
  };
  const auto [consistent, consistent_noise] = sensor_glow(reference::Model::Consistent);
  const auto [physical, physical_noise] = sensor_glow(reference::Model::Physical);
  SolveOptions solve;
  const float kernel_direct = solve_irradiance(flat, solve).irradiance[above].x;
  solve.bounces = 1;
  const float kernel = solve_irradiance(flat, solve).irradiance[above].x - kernel_direct;
  ASSERT_GT(consistent, 0.05f * kernel_direct) << "the card's front glows";
  EXPECT_NEAR(kernel, consistent, 0.01f * consistent + consistent_noise);
  EXPECT_NEAR(physical, consistent, 0.05f * consistent + physical_noise + consistent_noise);
}

}  // namespace
}  // namespace nusselt::gi
