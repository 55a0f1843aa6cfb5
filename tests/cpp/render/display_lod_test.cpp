// Display levels of detail (render/display_lod.h) on a rough heightfield of six levels: the cut
// is a cut (every finest triangle in view under exactly one drawn one), it spans levels and draws
// fewer triangles than the finest level, and it refines to the finest level as the error allowed
// goes to zero. Drawn, no pixel of the terrain shows the background (its skirts close the cracks,
// which without them are there), the surface each pixel shows lies within the error allowed of
// the finest level's, and at a vanishing error the frame is the finest level's, byte for byte.
// The cut's bounds follow points that move (a sun).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/gl/buffer.h"
#include "tests/cpp/gl_test_context.h"
#include "engine/render/display_lod.h"
#include "engine/render/display_pass.h"
#include "engine/scene/flatten.h"
#include "engine/scene/scene.h"

namespace nusselt::render {
namespace {

constexpr int kWidth = 256, kHeight = 144;
constexpr float kFovDeg = 60.0f;
constexpr int kFineCells = 128;  // per side
constexpr double kSize = 800;    // metres
const glm::vec3 kEye(0, 140, -60);

scene::FlatScene terrain() {
  scene::Scene s;
  s.background = glm::vec3(0.0f);
  scene::Material ground;
  ground.id = "ground";
  ground.albedo = glm::vec3(0.5f);
  s.materials = {ground};
  // 4 * 2^5 = 128 cells per side at the finest level (32,768 triangles), rough at every scale.
  s.add_instance(s.add_generated_mesh(
      "terrain", "heightfield",
      scene::ParamSet{{"size", kSize}, {"amplitude", 40.0}, {"valley_depth", 30.0}, {"feature_size", 250.0},
                      {"base_cells", 4.0}, {"levels", 6.0}, {"material", std::string("ground")}}));
  return scene::flatten(s);
}

// Looking down at 63 degrees from 140 m up: the terrain fills the frame, 95 to 450 m away.
glm::mat4 camera() {
  return glm::perspective(glm::radians(kFovDeg), float(kWidth) / kHeight, 1.0f, 5000.0f) *
         glm::lookAt(kEye, glm::vec3(0, 0, 10), glm::vec3(0, 1, 0));
}
float focal() { return 0.5f * kHeight / std::tan(glm::radians(kFovDeg / 2)); }

// The level of each triangle, and its parent (~0u for roots).
struct Hierarchy {
  std::vector<std::uint32_t> level, parent;
};
Hierarchy hierarchy(const scene::FlatScene& flat) {
  const std::size_t n = flat.triangles.size();
  Hierarchy h{std::vector<std::uint32_t>(n), std::vector<std::uint32_t>(n, ~0u)};
  for (std::uint32_t l = 0; l < flat.levels.size(); ++l) {
    const gpu::GpuLodLevel& level = flat.levels[l];
    for (std::uint32_t t = level.first_triangle; t < level.first_triangle + level.triangle_count; ++t) {
      h.level[t] = l;
      for (std::uint32_t k = 0; k < flat.children[t].count; ++k) h.parent[flat.children[t].first + k] = t;
    }
  }
  return h;
}

class DisplayLodCut : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { flat_ = new scene::FlatScene(terrain()); }
  static void TearDownTestSuite() { delete flat_; }
  static scene::FlatScene* flat_;
};
scene::FlatScene* DisplayLodCut::flat_ = nullptr;

TEST_F(DisplayLodCut, EveryFinestTriangleInViewIsUnderExactlyOneDrawnTriangle) {
  const scene::FlatScene& flat = *flat_;
  ASSERT_EQ(flat.levels.size(), 6u);
  DisplayLod lod(flat);
  DisplayCut cut;
  lod.cut(camera(), focal(), 2.0f, cut);
  const Hierarchy h = hierarchy(flat);
  std::set<std::uint32_t> drawn(cut.triangles.begin(), cut.triangles.end());
  ASSERT_EQ(drawn.size(), cut.triangles.size()) << "a triangle drawn twice";
  ASSERT_EQ(cut.elements.size(), 3 * cut.triangles.size());
  // Finest triangles with a corner on screen must be covered; none may be covered twice.
  const gpu::GpuLodLevel& finest = flat.levels.back();
  const glm::mat4 vp = camera();
  std::size_t on_screen = 0;
  for (std::uint32_t t = finest.first_triangle; t < finest.first_triangle + finest.triangle_count; ++t) {
    int covering = 0;
    for (std::uint32_t a = t; a != ~0u; a = h.parent[a]) covering += int(drawn.count(a));
    ASSERT_LE(covering, 1) << "finest triangle " << t;
    const gpu::GpuTriangle& tri = flat.triangles[t];
    bool visible = false;
    for (std::uint32_t p : {tri.a, tri.b, tri.c}) {
      const glm::vec4 c = vp * glm::vec4(flat.points[p].position, 1.0f);
      visible = visible || (c.w > 0 && std::abs(c.x) < c.w && std::abs(c.y) < c.w);
    }
    if (!visible) continue;
    ++on_screen;
    EXPECT_EQ(covering, 1) << "finest triangle " << t << " is on screen and not drawn";
  }
  std::map<std::uint32_t, std::size_t> per_level;
  for (std::uint32_t t : cut.triangles) ++per_level[h.level[t]];
  EXPECT_GE(per_level.size(), 3u) << "the cut should span levels";
  EXPECT_LT(cut.triangles.size(), on_screen / 2) << "coarser levels should draw fewer triangles";
  EXPECT_GT(cut.skirts.size(), 0u);
  EXPECT_EQ(cut.skirts.size() % 6, 0u);
}

TEST_F(DisplayLodCut, AVanishingErrorDrawsTheFinestLevel) {
  DisplayLod lod(*flat_);
  DisplayCut cut;
  lod.cut(camera(), focal(), 1e-4f, cut);
  const gpu::GpuLodLevel& finest = flat_->levels.back();
  for (std::uint32_t t : cut.triangles) ASSERT_GE(t, finest.first_triangle) << "a coarse triangle drawn";
  // The frustum drops some: the frame sees part of the terrain.
  EXPECT_GT(cut.culled, 0u);
  EXPECT_LT(cut.triangles.size(), finest.triangle_count);
}

TEST_F(DisplayLodCut, ACutIsTheSameEveryTime) {
  DisplayLod lod(*flat_);
  DisplayCut first, again;
  lod.cut(camera(), focal(), 2.0f, first);
  lod.cut(camera(), focal(), 8.0f, again);  // another cut in between
  lod.cut(camera(), focal(), 2.0f, again);
  EXPECT_EQ(first.triangles, again.triangles);
  EXPECT_EQ(first.skirts, again.skirts);
}

// A sun's points move every frame: the cut's bounds follow them when told (refit).
TEST(DisplayLodBounds, FollowPointsThatMoved) {
  scene::Scene s;
  scene::Material lamp;
  lamp.id = "lamp";
  s.materials = {lamp};
  // Behind the camera, then moved to halfway along its view axis.
  s.add_instance(s.add_generated_mesh(
      "lamp", "quad",
      scene::ParamSet{{"p0", glm::vec3(-1, 139, -200)}, {"p1", glm::vec3(1, 139, -200)},
                      {"p2", glm::vec3(1, 141, -200)}, {"p3", glm::vec3(-1, 141, -200)},
                      {"material", std::string("lamp")}}));
  scene::FlatScene flat = scene::flatten(s);
  DisplayLod lod(flat);
  DisplayCut cut;
  lod.cut(camera(), focal(), 1.0f, cut);
  EXPECT_TRUE(cut.triangles.empty()) << "the lamp is behind the camera";
  for (gpu::GpuPoint& p : flat.points) p.position += glm::vec3(0, 70, -25) - glm::vec3(0, 140, -200);
  lod.refit(flat, flat.instances.front());
  lod.cut(camera(), focal(), 1.0f, cut);
  EXPECT_EQ(cut.triangles.size(), 2u) << "the lamp moved into view";
}

class DisplayLodFrame : public DisplayLodCut {
 protected:
  void SetUp() override {
    context_ = test::debug_context(gl::Backend::Egl);
    points_ = gl::Buffer::from(flat_->points);
    // Radiance 1 to 2 varying over the terrain, so that a coarse level's shading differs a little.
    std::vector<glm::vec4> radiance;
    for (const gpu::GpuPoint& p : flat_->points) {
      const float wave = std::sin(p.position.x / 17.0f) * std::cos(p.position.z / 23.0f);
      radiance.emplace_back(glm::vec3(1.5f + 0.5f * wave), 0);
    }
    radiance_ = gl::Buffer::from(radiance);
    pass_ = std::make_unique<DisplayPass>(*flat_, points_, radiance_, kWidth, kHeight);
  }
  std::vector<std::uint8_t> render() {
    ExposureSettings exposure;
    exposure.fixed = 0.5f;
    return pass_->render_to_pixels(camera(), kEye, 0.0, exposure);
  }
  // Pixels that show the background (radiance 0: black; the terrain's is at least 1).
  static int background_pixels(const std::vector<std::uint8_t>& rgb) {
    int n = 0;
    for (std::size_t i = 0; i < rgb.size(); i += 3) n += rgb[i] < 40;
    return n;
  }
  std::unique_ptr<gl::Context> context_;
  gl::Buffer points_, radiance_;
  std::unique_ptr<DisplayPass> pass_;
};

TEST_F(DisplayLodFrame, SkirtsCloseTheCracksBetweenLevels) {
  pass_->set_lod_error(0.0f);
  ASSERT_EQ(background_pixels(render()), 0) << "the finest level fills the frame";
  pass_->set_lod_error(8.0f, false);
  const int open = background_pixels(render());
  EXPECT_GT(open, 0) << "the cut should leave cracks open without skirts (or the test shows nothing)";
  pass_->set_lod_error(8.0f);
  EXPECT_EQ(background_pixels(render()), 0) << open << " crack pixels without skirts";
  EXPECT_GT(pass_->draw_stats().skirts, 0u);
}

// The height of the finest level's surface at (x, z): its grid's triangles (the heightfield's
// split of each cell: scene/procedural.cpp).
double finest_height(const scene::FlatScene& flat, double x, double z) {
  const double cell = kSize / kFineCells, fx = (x + kSize / 2) / cell, fz = (z + kSize / 2) / cell;
  const int i = std::clamp(int(fx), 0, kFineCells - 1), j = std::clamp(int(fz), 0, kFineCells - 1);
  auto h = [&](int a, int b) { return double(flat.points[std::size_t(b) * (kFineCells + 1) + a].position.y); };
  const double u = fx - i, v = fz - j, h00 = h(i, j), h11 = h(i + 1, j + 1);
  return u >= v ? h00 + u * (h(i + 1, j) - h00) + v * (h11 - h(i + 1, j))
                : h00 + v * (h(i, j + 1) - h00) + u * (h11 - h(i, j + 1));
}

// The largest vertical distance, over the frame, of the point each pixel shows from the finest
// surface, over that pixel's view depth (the heightfield's errors are vertical distances).
double worst_height_error(const scene::FlatScene& flat, const std::vector<float>& distances) {
  const glm::mat4 vp = camera(), inverse = glm::inverse(vp);
  double worst = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const float d = distances[std::size_t(y) * kWidth + x];
      if (!(d < 1e6f)) return INFINITY;  // the background
      const glm::vec2 ndc((x + 0.5f) / kWidth * 2 - 1, (y + 0.5f) / kHeight * 2 - 1);
      const glm::vec4 far = inverse * glm::vec4(ndc, 1, 1);
      const glm::vec3 p = kEye + glm::normalize(glm::vec3(far) / far.w - kEye) * d;
      const double depth = (vp * glm::vec4(p, 1)).w;
      worst = std::max(worst, std::abs(p.y - finest_height(flat, p.x, p.z)) / depth);
    }
  return worst;
}

TEST_F(DisplayLodFrame, TheSurfaceShownStaysWithinTheErrorAllowed) {
  pass_->set_lod_error(0.0f);
  render();
  const std::uint32_t finest_triangles = pass_->draw_stats().triangles;
  EXPECT_LT(worst_height_error(*flat_, pass_->read_eye_distances()), 1e-4) << "the finest level is its own surface";
  const float pixels = 4.0f;
  pass_->set_lod_error(pixels);
  render();
  EXPECT_LT(pass_->draw_stats().triangles, finest_triangles / 4);
  // A drawn triangle is within pixels * z / focal of the finest surface; a skirt seen through a
  // crack hangs twice that below its edge, which is within that of the finest surface.
  const double worst = worst_height_error(*flat_, pass_->read_eye_distances());
  EXPECT_LE(worst, 3 * pixels / focal());
  EXPECT_GT(worst, 0.1 * pixels / focal()) << "coarser levels are drawn";
}

TEST_F(DisplayLodFrame, AVanishingErrorGivesTheFinestLevelsFrame) {
  pass_->set_lod_error(0.0f);
  const std::vector<std::uint8_t> finest = render();
  pass_->set_lod_error(1e-4f);
  EXPECT_EQ(render(), finest);
  EXPECT_THROW(pass_->set_lod_error(-1.0f), std::invalid_argument);
  EXPECT_THROW(pass_->set_lod_error(std::nanf("")), std::invalid_argument);
}

}  // namespace
}  // namespace nusselt::render
