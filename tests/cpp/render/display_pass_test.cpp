// The display pass against closed forms: a surface of known radiance comes out as
// sRGB(ACES(exposure x L)); a transparent sheet of opacity a in front of it as the blend
// (1 - a) L_behind + a L_sheet; a cloud box of extinction s and depth h as exp(-s h) of what is
// behind plus its own radiance times the rest; an opaque layer hides it.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/gl/buffer.h"
#include "tests/cpp/gl_test_context.h"
#include "engine/render/display_pass.h"
#include "engine/scene/flatten.h"
#include "engine/scene/scene.h"

namespace nusselt::render {
namespace {

double aces(double x) { return std::clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }
double srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055; }
double expected_byte(double radiance, double exposure) { return 255.0 * srgb(aces(radiance * exposure)); }

scene::Material material(const std::string& id, scene::MaterialKind kind, float param) {
  scene::Material m;
  m.id = id;
  m.albedo = glm::vec3(0.5f);
  m.kind = kind;
  m.param = param;
  return m;
}

// A wall at z = -10 (radiance 2), and, over the left half of the view, a layer in front of it.
struct Layered {
  scene::FlatScene flat;
  std::vector<glm::vec4> radiance;
};

// The box layer spans z from `box_near` to `box_far` (in front of the wall).
Layered layered(const scene::Material& layer_material, bool box, float box_near = -4, float box_far = -6) {
  scene::Scene s;
  s.background = glm::vec3(0.25f);
  s.materials = {material("wall", scene::MaterialKind::Diffuse, 0), layer_material};
  const std::size_t wall = s.add_generated_mesh(
      "wall", "quad",
      scene::ParamSet{{"p0", glm::vec3(-20, -20, -10)}, {"p1", glm::vec3(20, -20, -10)}, {"p2", glm::vec3(20, 20, -10)},
                      {"p3", glm::vec3(-20, 20, -10)}, {"material", std::string("wall")}});
  const std::size_t layer =
      box ? s.add_generated_mesh("layer", "box",
                                 scene::ParamSet{{"min", glm::vec3(-30, -30, box_far)}, {"max", glm::vec3(0, 30, box_near)},
                                                 {"material", layer_material.id}})
          : s.add_generated_mesh("layer", "quad",
                                 scene::ParamSet{{"p0", glm::vec3(-30, -30, -5)}, {"p1", glm::vec3(0, -30, -5)},
                                                 {"p2", glm::vec3(0, 30, -5)}, {"p3", glm::vec3(-30, 30, -5)},
                                                 {"material", layer_material.id}});
  s.add_instance(wall);
  s.add_instance(layer);
  Layered out{scene::flatten(s), {}};
  const scene::FlatInstance& w = *scene::find_instance(out.flat, "wall");
  for (std::uint32_t i = 0; i < out.flat.points.size(); ++i)
    out.radiance.emplace_back(i >= w.first_point && i < w.first_point + w.point_count ? glm::vec4(2.0f) : glm::vec4(0.5f));
  return out;
}

class Display : public ::testing::Test {
 protected:
  void SetUp() override { context_ = test::debug_context(gl::Backend::Egl); }
  std::unique_ptr<gl::Context> context_;

  // Pixel (x, y) of a 64 x 32 frame looking down -z from the origin, exposure 0.5.
  // Clouds exact by default (no blur, no feather): the closed forms hold to the pixel.
  std::vector<std::uint8_t> render(const Layered& s, const CloudLook& look = CloudLook{0.0f, 0.0f, 1.0f}) {
    const gl::Buffer points = gl::Buffer::from(s.flat.points);
    const gl::Buffer radiance = gl::Buffer::from(s.radiance);
    DisplayPass pass(s.flat, points, radiance, 64, 32);
    pass.set_cloud_look(look);
    const glm::mat4 vp = glm::perspective(glm::radians(60.0f), 2.0f, 0.1f, 100.0f) *
                         glm::lookAt(glm::vec3(0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    ExposureSettings exposure;
    exposure.fixed = 0.5f;
    return pass.render_to_pixels(vp, glm::vec3(0), 0.0, exposure);
  }
  static double at(const std::vector<std::uint8_t>& rgb, int x, int y) { return rgb[(y * 64 + x) * 3 + 1]; }
};

TEST_F(Display, ASheetBlendsByItsOpacity) {
  const double a = 0.3;
  const Layered s = layered(material("glass", scene::MaterialKind::Transparent, float(a)), false);
  const auto rgb = render(s);
  EXPECT_NEAR(at(rgb, 48, 16), expected_byte(2.0, 0.5), 1.0) << "the bare wall";
  EXPECT_NEAR(at(rgb, 16, 16), expected_byte((1 - a) * 2.0 + a * 0.5, 0.5), 1.0) << "the wall through the sheet";
}

TEST_F(Display, ACloudAttenuatesByItsOpticalDepthAndGlows) {
  const double extinction = 0.4, depth = 2.0;  // the box is 2 m deep along the view axis
  const Layered s = layered(material("cloud", scene::MaterialKind::Cloud, float(extinction)), true);
  const auto rgb = render(s);
  const double through = std::exp(-extinction * depth);
  // Near the view axis the rays cross the box's front and back faces; off-axis rays are longer
  // by 1 / cos, under 2 % at this pixel.
  EXPECT_NEAR(at(rgb, 28, 16), expected_byte(through * 2.0 + (1 - through) * 0.5, 0.5), 2.0);
  EXPECT_NEAR(at(rgb, 48, 16), expected_byte(2.0, 0.5), 1.0);
}

TEST_F(Display, AnOpaqueLayerHidesTheWall) {
  const Layered s = layered(material("stone", scene::MaterialKind::Diffuse, 0), false);
  const auto rgb = render(s);
  EXPECT_NEAR(at(rgb, 16, 16), expected_byte(0.5, 0.5), 1.0);
  EXPECT_NEAR(at(rgb, 48, 16), expected_byte(2.0, 0.5), 1.0);
}

// The clouds' blur and feather (CloudLook): the edge of a cloud softens over a fixed size in metres
// at its distance, so over fewer pixels when it is farther; the interior keeps its exact value; the
// noise moves only the softened silhouette; every pixel stays between the cloud's interior and the
// bare wall (bounded); and the same frame comes out bit for bit twice.
TEST_F(Display, CloudEdgesSoftenByDepthAndStayBounded) {
  const double extinction = 0.4;
  const scene::Material cloud = material("cloud", scene::MaterialKind::Cloud, float(extinction));
  const Layered near = layered(cloud, true), far = layered(cloud, true, -8, -9.5f);
  // On row 16, across the edge at x = 32: the pixels a look changes from the exact clouds, and
  // whether each stays within the range of the exact row (the interior's 1 / cos-varying values
  // and the bare wall).
  const auto changed = [&](const std::vector<std::uint8_t>& exact, const std::vector<std::uint8_t>& rgb,
                           bool& bounded) {
    double lo = 255, hi = 0;
    for (int x = 0; x < 64; ++x) lo = std::min(lo, at(exact, x, 16)), hi = std::max(hi, at(exact, x, 16));
    int count = 0;
    bounded = true;
    for (int x = 0; x < 64; ++x) {
      count += std::abs(at(rgb, x, 16) - at(exact, x, 16)) > 1;
      bounded = bounded && at(rgb, x, 16) >= lo - 1 && at(rgb, x, 16) <= hi + 1;
    }
    return count;
  };
  const CloudLook blur{1.0f, 0.0f, 1.0f};  // 1 m is 6.9 pixels of this 64 x 32 view at 4 m, 3.5 at 8
  const auto exact_near = render(near), exact_far = render(far);
  const auto blurred = render(near, blur);
  bool bounded_near = false, bounded_far = false, bounded_noisy = false;
  const int soft_near = changed(exact_near, blurred, bounded_near);
  const int soft_far = changed(exact_far, render(far, blur), bounded_far);
  EXPECT_TRUE(bounded_near);
  EXPECT_TRUE(bounded_far);
  EXPECT_GE(soft_near, 4) << "the near cloud's edge spreads over its blur radius";
  RecordProperty("softened_near", soft_near);
  RecordProperty("softened_far", soft_far);
  EXPECT_LT(soft_far, soft_near) << "the same softness in metres spans fewer pixels farther away";
  EXPECT_GE(soft_far, 1);
  EXPECT_EQ(at(blurred, 4, 16), at(exact_near, 4, 16)) << "inside the cloud nothing changes";
  EXPECT_EQ(at(blurred, 60, 16), at(exact_near, 60, 16)) << "far from it neither";

  const CloudLook feathered{1.0f, 1.0f, 0.05f};
  const auto noisy = render(near, feathered);
  changed(exact_near, noisy, bounded_noisy);
  EXPECT_TRUE(bounded_noisy);
  EXPECT_NE(noisy, blurred) << "the noise moves the silhouette";
  EXPECT_EQ(at(noisy, 4, 16), at(exact_near, 4, 16));
  EXPECT_EQ(noisy, render(near, feathered)) << "bit for bit";
}

// The automatic exposure (exposure.h) on a frame of known luminance: the left half sees a wall of
// radiance 2, the right half a black sky, which is left out: the exposure is the key over 2, not
// over the mean of the whole frame.
TEST(DisplayExposure, MapsTheLitPixelsMeanToTheKey) {
  const std::unique_ptr<gl::Context> context = test::debug_context(gl::Backend::Egl);
  scene::Scene s;
  s.background = glm::vec3(0.0f);
  s.materials = {material("wall", scene::MaterialKind::Diffuse, 0)};
  s.add_instance(s.add_generated_mesh(
      "wall", "quad",
      scene::ParamSet{{"p0", glm::vec3(-20, -20, -10)}, {"p1", glm::vec3(20, -20, -10)}, {"p2", glm::vec3(20, 20, -10)},
                      {"p3", glm::vec3(-20, 20, -10)}, {"material", std::string("wall")}}));
  const scene::FlatScene flat = scene::flatten(s);
  const gl::Buffer points = gl::Buffer::from(flat.points);
  const gl::Buffer radiance = gl::Buffer::from(std::vector<glm::vec4>(flat.points.size(), glm::vec4(2.0f)));
  DisplayPass pass(flat, points, radiance, 64, 32);
  const glm::vec3 eye(20, 0, 0);  // the wall's right edge runs down the middle of the view
  const glm::mat4 vp = glm::perspective(glm::radians(60.0f), 2.0f, 0.1f, 100.0f) *
                       glm::lookAt(eye, eye + glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
  const std::vector<std::uint8_t> rgb = pass.render_to_pixels(vp, eye, 0.0, ExposureSettings{});
  EXPECT_EQ(rgb[(16 * 64 + 60) * 3 + 1], 0) << "the sky is black";
  EXPECT_FLOAT_EQ(pass.exposure(), kDisplayKey / 2.0f);
  EXPECT_NEAR(rgb[(16 * 64 + 4) * 3 + 1], expected_byte(2.0, kDisplayKey / 2.0), 1.0);
}

}  // namespace
}  // namespace nusselt::render
