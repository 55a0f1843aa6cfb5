// The sun pass (gi/sun_light_pass.h): a low sun behind a wall against its closed form, at every
// view resolution, for elevations where the views alone cannot tell the wall's top from the sun
// (at R = 16 the views' outermost pixel ring spans 0 to 29 degrees); the same bits run to run.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "engine/scene/flatten.h"
#include "engine/scene/scene_json.h"
#include "gi/irradiance_solver.h"
#include "gi/update_scheduler.h"
#include "tests/cpp/gl_test_context.h"

namespace nusselt::gi {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The scene: a grey ground (z from 1 to 61 m, a vertex every 2 m) beside a black wall 10 m high
// along the x axis at z = 0, the sun behind the wall going down by 1 degree a second from 30.
scene::Scene low_sun_wall() { return scene::read_scene_json(NUSSELT_TEST_DATA "/scenes/low_sun_wall.json"); }
constexpr double kWallTop = 10.0;

// What a sun of radiance 1, centre `c` and radius `r` gives a point at view origin `o` with normal
// `n`: the cosine-weighted solid angle of the part of its disk above the plane through `o` and the
// wall's top edge (every direction below it towards the wall meets the wall). The disk is small
// (0.0046 rad), so it is taken flat in its tangent plane: a chord at offset s from the centre,
// towards the edge's plane normal, has length 2 sqrt(b^2 - s^2), and the cosine is linear in s
// over it (its part across the chord cancels): E = int 2 sqrt(b^2 - s^2) (n.a + s n.e) ds over the
// visible s, in closed form. Relative error O(b^2), about 1e-5.
double disk_above_edge(const glm::dvec3& o, const glm::dvec3& n, const glm::dvec3& c, double r, bool occluded) {
  const glm::dvec3 to_sun = c - o;
  const glm::dvec3 a = glm::normalize(to_sun);
  const double b = std::asin(r / glm::length(to_sun));
  // The plane through o and the edge (the line y = kWallTop, z = 0), its normal upwards.
  glm::dvec3 m = glm::normalize(glm::cross(glm::dvec3(1, 0, 0), glm::dvec3(0, kWallTop, 0) - o));
  if (m.y < 0) m = -m;
  const double sin_delta = glm::dot(m, a);  // the centre's angular height above the plane
  glm::dvec3 e = m - sin_delta * a;
  e /= glm::length(e);
  const double s0 = occluded ? std::clamp(-sin_delta / std::sqrt(1 - sin_delta * sin_delta), -b, b) : -b;
  const double w0 = std::sqrt(std::max(0.0, b * b - s0 * s0));
  const double chords = b * b * kPi / 2 - s0 * w0 - b * b * std::asin(s0 / b);  // int 2 sqrt(b^2 - s^2) ds
  const double moment = 2.0 / 3.0 * w0 * w0 * w0;                               // int 2 s sqrt(b^2 - s^2) ds
  return glm::dot(n, a) * chords + glm::dot(n, e) * moment;
}

class SunLight : public ::testing::Test {
 protected:
  void SetUp() override { context_ = test::debug_context(gl::Backend::Egl); }
  std::unique_ptr<gl::Context> context_;
};

struct WallErrors {
  double mean = 0, max = 0;  // of |E - exact| over the points, relative to each one's unoccluded E
  int shadowed = 0, shadowed_exact = 0;  // points below half their unoccluded E
};

WallErrors wall_errors(const scene::FlatScene& flat, const Solution& solution) {
  const scene::FlatInstance& ground = *scene::find_instance(flat, "ground");
  const scene::Sun& sun = flat.suns.at(0);
  const glm::dvec3 centre = glm::dvec3(sun.centre) + sun.distance * glm::dvec3(sun.direction_at(flat.time));
  WallErrors out;
  for (std::uint32_t p = ground.first_point; p < ground.first_point + ground.point_count; ++p) {
    const gpu::GpuPoint& point = flat.points[p];
    const glm::dvec3 n(point.normal);
    const glm::dvec3 o = glm::dvec3(point.position) + glm::dvec3(glm::vec3(flat.view_nudges[p])) +
                         double(kDefaultOriginOffset) * n;
    const double open = disk_above_edge(o, n, centre, sun.radius(), false) * sun.radiance.y;
    const double exact = disk_above_edge(o, n, centre, sun.radius(), true) * sun.radiance.y;
    const double e = solution.irradiance[p].y;
    const double error = std::abs(e - exact) / open;
    out.mean += error;
    out.max = std::max(out.max, error);
    out.shadowed += e < 0.5 * open;
    out.shadowed_exact += exact < 0.5 * open;
  }
  out.mean /= ground.point_count;
  return out;
}

SolveOptions ground_views(const scene::FlatScene& flat, int resolution) {
  SolveOptions options;  // B = 0: the sun's light alone (the wall is black, the sky too)
  options.kernel.resolution = resolution;
  const scene::FlatInstance& ground = *scene::find_instance(flat, "ground");
  for (std::uint32_t p = ground.first_point; p < ground.first_point + ground.point_count; ++p) options.views.push_back(p);
  return options;
}

// The issue's own check: 22, 16, 10 and 6 degrees at R = 8, 16 and 32 (and 64 at the lowest),
// within 0.5 % mean and 5 % at worst of the unoccluded E. The sun pass's 256 rays over the disk
// leave about 0.4 % of it per ray row at the edge's crossing; the rest is the closed form's 1e-5.
TEST_F(SunLight, ALowSunBehindAWallCastsItsExactShadowAtEveryResolution) {
  const scene::Scene scene = low_sun_wall();
  const double times[] = {8, 14, 20, 24};  // 22, 16, 10, 6 degrees
  for (double t : times) {
    const scene::FlatScene flat = scene::flatten(scene, t);
    for (int r : {8, 16, 32, 64}) {
      if (r == 64 && t != 24) continue;  // R = 64 once: the kernel's slowest variant
      const Solution solution = solve_irradiance(flat, ground_views(flat, r));
      const WallErrors err = wall_errors(flat, solution);
      const std::string at = fmt::format("t = {} s ({:.0f} degrees), R = {}", t,
                                         std::asin(flat.suns[0].direction_at(t).y) * 180 / kPi, r);
      EXPECT_LE(err.mean, 0.005) << at;
      EXPECT_LE(err.max, 0.05) << at;
      EXPECT_EQ(err.shadowed, err.shadowed_exact) << at;
    }
  }
}

// The sun 2 degrees up, below the wall's top for every point: not a glimmer of it.
TEST_F(SunLight, ASunBehindTheWallForEveryPointGivesNoLight) {
  const scene::FlatScene flat = scene::flatten(low_sun_wall(), 28);
  const Solution solution = solve_irradiance(flat, ground_views(flat, 16));
  const scene::FlatInstance& ground = *scene::find_instance(flat, "ground");
  for (std::uint32_t p = ground.first_point; p < ground.first_point + ground.point_count; ++p)
    ASSERT_EQ(solution.irradiance[p].y, 0.0f) << "point " << p;
}

// Two runs give the same bits: the walk's order (atomic appends) changes no ray's outcome.
TEST_F(SunLight, RunsAreBitIdentical) {
  const scene::FlatScene flat = scene::flatten(low_sun_wall(), 14);
  SolveOptions options = ground_views(flat, 16);
  options.views.clear();  // every point, the wall's too
  const Solution a = solve_irradiance(flat, options), b = solve_irradiance(flat, options);
  ASSERT_EQ(a.irradiance.size(), b.irradiance.size());
  EXPECT_EQ(std::memcmp(a.irradiance.data(), b.irradiance.data(), a.irradiance.size() * sizeof(glm::vec3)), 0);
  EXPECT_GT(a.passes[0].sun_triangles_tested_per_view, 0.0);
}

// The game's way: the scheduler relights points with the sun where the game last placed it
// (set_points of its mesh, set_sun_time), and the shadow is the closed form's there too.
TEST_F(SunLight, TheSchedulerLightsWithTheSunWhereTheGameMovedIt) {
  const scene::Scene scene = low_sun_wall();
  scene::FlatScene flat = scene::flatten(scene, 8);  // 22 degrees
  UpdateScheduler scheduler(flat, SchedulerConfig{});
  FrameInput in;
  in.budget = std::uint32_t(flat.points.size());  // every point a frame
  in.camera = glm::vec3(0, 40, 90);
  const auto solution_now = [&] {
    Solution s;
    for (const glm::vec4& e : scheduler.read_irradiance()) s.irradiance.push_back(glm::vec3(e));
    return s;
  };
  scheduler.update(in);
  const WallErrors at_22 = wall_errors(flat, solution_now());
  EXPECT_LE(at_22.max, 0.05);
  EXPECT_EQ(at_22.shadowed, at_22.shadowed_exact);

  const double later = 20;  // 10 degrees
  const scene::Sun& sun = flat.suns[0];
  const scene::FlatInstance& mesh = *scene::find_instance(flat, sun.name);
  const std::vector<gpu::GpuPoint> moved = scene::sun_points(flat, sun, later);
  std::copy(moved.begin(), moved.end(), flat.points.begin() + mesh.first_point);
  flat.time = later;
  scheduler.set_points(mesh.first_point, moved);
  scheduler.set_sun_time(later);
  const FrameStats stats = scheduler.update(in);
  EXPECT_GT(stats.queued, 900u) << "the sun's move wakes every point that sees it";
  const WallErrors at_10 = wall_errors(flat, solution_now());
  EXPECT_LE(at_10.mean, 0.005);
  EXPECT_LE(at_10.max, 0.05);
  EXPECT_EQ(at_10.shadowed, at_10.shadowed_exact);
  EXPECT_GT(at_10.shadowed_exact, at_22.shadowed_exact + 400) << "the shadow grew";
}

}  // namespace
}  // namespace nusselt::gi
