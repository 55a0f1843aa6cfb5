// The update scheduler's change detection per region (gi/change_regions.h): a change far from a
// set of points leaves them idle; a change they see wakes them; the staleness bound grows with
// distance when asked; a budget in milliseconds takes the views the measured time allows.
#include <algorithm>
#include <cstring>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "gi/change_regions.h"
#include "gi/update_scheduler.h"
#include "tests/cpp/gl_test_context.h"
#include "engine/scene/flatten.h"
#include "engine/scene/procedural.h"

namespace nusselt::gi {
namespace {

scene::ParamSet quad(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, const char* material) {
  return scene::ParamSet{{"p0", p0}, {"p1", p1}, {"p2", p2}, {"p3", p3}, {"subdivisions", 8.0},
                         {"material", std::string(material)}};
}

scene::ParamSet lamp(glm::vec3 centre, glm::vec3 normal) {
  return scene::ParamSet{{"centre", centre}, {"normal", normal},           {"radius", 0.5},
                         {"segments", 12.0}, {"rings", 1.0}, {"material", std::string("lamp")}};
}

// Two corners of a world that never see each other: a floor with a lamp above it (y >= 0, the
// floor facing up) and, 10 m below, a ceiling with a lamp under it (the ceiling facing down).
// Each one's hemispheres hold none of the other's bounds, so no view walks into the other.
scene::Scene two_corners() {
  scene::Scene s;
  s.name = "two_corners";
  scene::Material grey, light;
  grey.id = "grey";
  grey.albedo = glm::vec3(0.5f);
  light.id = "lamp";
  light.albedo = glm::vec3(0.0f);  // emits only: not a receiver
  light.emission = glm::vec3(1.0f);
  s.materials = {grey, light};
  s.add_instance(s.add_generated_mesh(
      "floor", "quad", quad({-2, 0, 2}, {2, 0, 2}, {2, 0, -2}, {-2, 0, -2}, "grey")));
  s.add_instance(s.add_generated_mesh("lamp_above", "disk", lamp({0, 1, 0}, {0, -1, 0})));
  s.add_instance(s.add_generated_mesh(
      "ceiling", "quad", quad({-2, -10, -2}, {2, -10, -2}, {2, -10, 2}, {-2, -10, 2}, "grey")));
  s.add_instance(s.add_generated_mesh("lamp_below", "disk", lamp({0, -11, 0}, {0, 1, 0})));
  s.cameras.push_back(scene::Camera{"side", glm::vec3(0, -5, 8), glm::vec3(0, -5, 0), {0, 1, 0}, 90.0f});
  return s;
}

FrameInput frame_input(const scene::Scene& s, std::uint32_t budget) {
  const scene::Camera& c = s.cameras.at(0);
  FrameInput in;
  in.camera = c.position;
  in.view_projection = glm::perspective(glm::radians(c.vertical_fov_deg), 16.0f / 9.0f, 0.1f, 1e4f) *
                       glm::lookAt(c.position, c.target, c.up);
  in.budget = budget;
  return in;
}

// The instance's points, moved by `offset`.
std::vector<gpu::GpuPoint> moved(const scene::FlatScene& flat, const char* instance, glm::vec3 offset) {
  const scene::FlatInstance& inst = *scene::find_instance(flat, instance);
  std::vector<gpu::GpuPoint> points(flat.points.begin() + inst.first_point,
                                    flat.points.begin() + inst.first_point + inst.point_count);
  for (gpu::GpuPoint& p : points) p.position += offset;
  return points;
}

// Frames with a budget for every point until the queue is empty.
void settle(UpdateScheduler& scheduler, const scene::Scene& s, std::uint32_t n) {
  for (int frame = 0; frame < 40; ++frame)
    if (scheduler.update(frame_input(s, n)).queued == 0) return;
  FAIL() << "the bounces did not settle within 40 frames";
}

// Of the points of `instance`, how many were relit after frame `since`.
std::uint32_t relit_since(const UpdateScheduler& scheduler, const scene::FlatScene& flat, const char* instance,
                          std::uint32_t since) {
  const scene::FlatInstance& inst = *scene::find_instance(flat, instance);
  const std::vector<gpu::GpuPointState> states = scheduler.read_states();
  std::uint32_t n = 0;
  for (std::uint32_t p = inst.first_point; p < inst.first_point + inst.point_count; ++p)
    n += states[p].lit_frame > since ? 1 : 0;
  return n;
}

// Every test lights the two corners with views of 8 x 8.
class RegionalChange : public ::testing::Test {
 protected:
  void SetUp() override { context_ = test::debug_context(gl::Backend::Egl); }
  static SchedulerConfig config() {
    SchedulerConfig c;
    c.resolution = 8;
    return c;
  }
  std::unique_ptr<gl::Context> context_;
  const scene::Scene s = two_corners();
  const scene::FlatScene flat = scene::flatten(s);
  const std::uint32_t n = static_cast<std::uint32_t>(flat.points.size());
};

TEST_F(RegionalChange, TheTwoCornersAreRegionsThatNeverSeeEachOther) {
  ASSERT_FALSE(flat.cluster_tree.empty());
  const ChangeRegions regions = build_change_regions(flat, build_lighting_lod(flat));
  const scene::FlatInstance& floor = *scene::find_instance(flat, "floor");
  const scene::FlatInstance& ceiling = *scene::find_instance(flat, "ceiling");
  glm::uvec2 above(0u), below(0u);
  for (std::uint32_t p = floor.first_point; p < floor.first_point + floor.point_count; ++p)
    above |= regions.shown[p];
  for (std::uint32_t p = ceiling.first_point; p < ceiling.first_point + ceiling.point_count; ++p)
    below |= regions.shown[p];
  EXPECT_NE(above, glm::uvec2(0u));
  EXPECT_NE(below, glm::uvec2(0u));
  EXPECT_EQ(above & below, glm::uvec2(0u)) << "the floor's and the ceiling's clusters share no region";
}

// The lamp above moves: the floor is relit, frame after frame until it settles, and the ceiling
// never; then the lamp below moves and the ceiling is relit. Saying that everything changed
// wakes both (so the ceiling's idleness was the regions' doing).
TEST_F(RegionalChange, AChangeFarAwayLeavesPointsIdleAndOneTheySeeWakesThem) {
  UpdateScheduler scheduler(flat, config());
  settle(scheduler, s, n);
  const std::uint32_t floor_points = scene::find_instance(flat, "floor")->point_count;
  const std::uint32_t ceiling_points = scene::find_instance(flat, "ceiling")->point_count;

  std::uint32_t before = scheduler.frame();
  scheduler.set_points(scene::find_instance(flat, "lamp_above")->first_point, moved(flat, "lamp_above", {0.3f, 0, 0}));
  scheduler.update(frame_input(s, n));
  EXPECT_EQ(relit_since(scheduler, flat, "floor", before), floor_points) << "the lamp's light moved on the whole floor";
  settle(scheduler, s, n);
  EXPECT_EQ(relit_since(scheduler, flat, "floor", before), floor_points);
  EXPECT_EQ(relit_since(scheduler, flat, "ceiling", before), 0u) << "a change the ceiling cannot see";

  before = scheduler.frame();
  scheduler.set_points(scene::find_instance(flat, "lamp_below")->first_point, moved(flat, "lamp_below", {0, 0, 0.3f}));
  settle(scheduler, s, n);
  EXPECT_EQ(relit_since(scheduler, flat, "ceiling", before), ceiling_points);
  EXPECT_EQ(relit_since(scheduler, flat, "floor", before), 0u);

  before = scheduler.frame();
  FrameInput everything = frame_input(s, n);
  everything.lights_moved = true;
  scheduler.update(everything);
  EXPECT_EQ(relit_since(scheduler, flat, "floor", before), floor_points);
  EXPECT_EQ(relit_since(scheduler, flat, "ceiling", before), ceiling_points);
}

// Without the kernel's LOD the views walk from triangle ranges, not from the view hierarchy's
// nodes: they stand in no regions and report them all, so a change anywhere wakes every point, as
// before regions.
TEST_F(RegionalChange, ViewsThatWalkNoHierarchySeeEveryRegion) {
  SchedulerConfig config = RegionalChange::config();
  config.lod = false;
  UpdateScheduler scheduler(flat, config);
  settle(scheduler, s, n);
  const std::uint32_t before = scheduler.frame();
  scheduler.set_points(scene::find_instance(flat, "lamp_above")->first_point, moved(flat, "lamp_above", {0.3f, 0, 0}));
  scheduler.update(frame_input(s, n));
  EXPECT_EQ(relit_since(scheduler, flat, "floor", before), scene::find_instance(flat, "floor")->point_count);
  EXPECT_EQ(relit_since(scheduler, flat, "ceiling", before), scene::find_instance(flat, "ceiling")->point_count);
}

// A lamp that moves from below the floor's plane to above it: no floor view walked into it before,
// and the floor wakes because it is now above the floor's horizon.
TEST_F(RegionalChange, MovedPointsWakeThoseThatNowHaveThemAboveTheirHorizon) {
  UpdateScheduler scheduler(flat, config());
  // The lamp below starts under the floor...
  settle(scheduler, s, n);
  const std::uint32_t before = scheduler.frame();
  // ... and rises 12 m: 1 m above the floor, beside the lamp above.
  scheduler.set_points(scene::find_instance(flat, "lamp_below")->first_point, moved(flat, "lamp_below", {1.5f, 12, 0}));
  scheduler.update(frame_input(s, n));
  EXPECT_EQ(relit_since(scheduler, flat, "floor", before), scene::find_instance(flat, "floor")->point_count);
}

// A budget of 0 views: only the overdue points are taken, each first in the frame it reaches its
// staleness bound. With a wait distance, that is max_wait frames within it and max_wait * d /
// wait_distance beyond: near points first, far ones frames later, each at its own bound.
TEST_F(RegionalChange, TheStalenessBoundGrowsWithDistance) {
  SchedulerConfig config = RegionalChange::config();
  config.max_wait = 2;
  config.wait_distance = 2.0f;
  UpdateScheduler scheduler(flat, config);
  FrameInput in = frame_input(s, 0);
  in.camera = glm::vec3(-2.0f, -0.5f, 2.0f);  // beside a corner of the floor: 0.5 to 11 m from the points
  const LightingLod lod = build_lighting_lod(flat);
  std::vector<std::uint32_t> first_lit(flat.points.size(), 0);
  for (std::uint32_t frame = 1; frame <= 12; ++frame) {
    scheduler.update(in);
    const std::vector<gpu::GpuPointState> states = scheduler.read_states();
    for (std::uint32_t p = 0; p < states.size(); ++p)
      if (first_lit[p] == 0 && states[p].flags & NU_POINT_LIT) first_lit[p] = frame;
  }
  // The bound from the distance, a little nearer and a little farther (the GPU's rounding).
  auto bound = [&](float d) {
    return d <= config.wait_distance ? config.max_wait
                                     : std::uint32_t(float(config.max_wait) * d / config.wait_distance);
  };
  std::uint32_t near = 0, far = 0;
  for (std::uint32_t p = 0; p < flat.points.size(); ++p) {
    if (!(lod.points[p].flags & NU_POINT_RECEIVER)) continue;
    const float d = glm::length(flat.points[p].position - in.camera);
    const std::uint32_t lo = bound(d * (1 - 1e-5f)), hi = bound(d * (1 + 1e-5f));
    EXPECT_TRUE(first_lit[p] >= lo && first_lit[p] <= hi) << "point " << p << " at " << d << " m: lit first in frame "
                                                          << first_lit[p] << ", its bound " << lo;
    ++(hi == config.max_wait ? near : far);
  }
  EXPECT_GT(near, 10u);
  EXPECT_GT(far, 100u);
}

// A budget in milliseconds: once the time per view is known, a budget far below one view takes one
// view a frame, and one far above the view budget takes the view budget; the time budget replaces
// the staleness bound (no point is overdue), which a view budget alone keeps.
TEST_F(RegionalChange, ABudgetInMillisecondsTakesTheViewsItsTimeAllows) {
  SchedulerConfig config = RegionalChange::config();
  config.max_wait = 2;
  UpdateScheduler scheduler(flat, config);
  FrameInput in = frame_input(s, 20);
  in.lights_moved = true;  // every point always waiting
  in.budget_ms = 1e-6;
  EXPECT_EQ(scheduler.update(in).budget, 20u) << "no time per view measured yet: the view budget";
  for (int frame = 0; frame < 3; ++frame) {
    const FrameStats stats = scheduler.update(in);
    EXPECT_EQ(stats.budget, 1u);
    EXPECT_EQ(stats.queued, 1u);
    EXPECT_EQ(stats.overdue, 0u);
  }
  in.budget_ms = 1e6;
  FrameStats stats = scheduler.update(in);
  EXPECT_EQ(stats.budget, 20u);
  EXPECT_EQ(stats.queued, 20u);
  in.budget_ms = 0;
  stats = scheduler.update(in);
  EXPECT_GT(stats.overdue, 20u) << "the points that waited through the time budget's frames";
  EXPECT_EQ(stats.queued, stats.overdue) << "the overdue ones beyond the view budget";
}

}  // namespace
}  // namespace nusselt::gi
