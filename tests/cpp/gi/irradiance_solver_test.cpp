// The C++ GI path end to end: built-in scenes flattened, the kernel dispatched in chunks, bounce
// iteration, against the closed forms of docs/reference.md, and the output table.
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include <fmt/format.h>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gi/irradiance_solver.h"
#include "engine/scene/point_table.h"
#include "tests/cpp/gl_test_context.h"
#include "engine/io/atomic_file.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/flatten.h"
#include "tests/cpp/scene/scene_test_util.h"

namespace nusselt::gi {
namespace {

constexpr double kPi = 3.14159265358979323846;

class Solver : public ::testing::Test {
 protected:
  void SetUp() override { context_ = test::debug_context(gl::Backend::Egl); }
  std::unique_ptr<gl::Context> context_;
};

// Lambert's closed form: irradiance at the origin (normal +y) from a polygon of radiance 1.
double polygon_irradiance(const std::vector<glm::dvec3>& polygon) {
  double total = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3 a = glm::normalize(polygon[i]), b = glm::normalize(polygon[(i + 1) % polygon.size()]);
    const glm::dvec3 g = glm::cross(a, b);
    total += std::atan2(glm::length(g), glm::dot(a, b)) * glm::normalize(g).y;
  }
  return std::abs(total) / 2;
}

// The index of the point at `position` with normal `normal`.
std::size_t find_point(const scene::FlatScene& flat, glm::vec3 position, glm::vec3 normal) {
  for (std::size_t i = 0; i < flat.points.size(); ++i)
    if (glm::length(flat.points[i].position - position) < 1e-6f && glm::dot(flat.points[i].normal, normal) > 0.999f)
      return i;
  ADD_FAILURE() << "no such point";
  return 0;
}

TEST_F(Solver, FurnaceFollowsTheGeometricSeriesAtEveryPoint) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("furnace"));  // Le = 1, albedo 0.5
  for (int bounces : {0, 1, 3}) {
    SolveOptions options;
    options.bounces = bounces;
    options.chunk = 100;  // several dispatches per pass
    const Solution s = solve_irradiance(flat, options);
    ASSERT_EQ(s.passes.size(), std::size_t(bounces + 1));
    double expected = 0;
    for (int k = 0; k <= bounces; ++k) expected += kPi * std::pow(0.5, k);
    // Every point, edges and corners included: those see the adjacent face through the view
    // origin's nudge instead of looking along its plane.
    for (std::size_t i = 0; i < flat.points.size(); ++i) ASSERT_NEAR(s.irradiance[i].x, expected, 1e-5 * expected) << i;
    for (std::size_t k = 2; k < s.passes.size(); ++k) EXPECT_LT(s.passes[k].relative_change, s.passes[k - 1].relative_change);
  }
}

TEST_F(Solver, InPlaceIterationConvergesInFewerPasses) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("furnace"));
  SolveOptions options;
  options.bounces = 60;
  options.tolerance = 1e-4;
  options.chunk = 50;
  const Solution jacobi = solve_irradiance(flat, options);
  options.mode = BounceMode::InPlace;
  const Solution in_place = solve_irradiance(flat, options);
  ASSERT_TRUE(jacobi.converged && in_place.converged);
  EXPECT_LT(in_place.passes.size(), jacobi.passes.size());
  // Both approach pi Le / (1 - albedo) = 2 pi.
  EXPECT_NEAR(jacobi.irradiance[0].x, 2 * kPi, 1e-3 * 2 * kPi);
  EXPECT_NEAR(in_place.irradiance[0].x, 2 * kPi, 1e-3 * 2 * kPi);
}

TEST_F(Solver, CoaxialDiskAndItsHalfOccludedTwin) {
  const scene::FlatScene disk = scene::flatten(scene::make_builtin_scene("coaxial_disk"));
  const scene::FlatScene half = scene::flatten(scene::make_builtin_scene("half_occluded_disk"));
  const Solution full_solution = solve_irradiance(disk, {});
  const Solution half_solution = solve_irradiance(half, {});
  const std::size_t centre = find_point(disk, glm::vec3(0), glm::vec3(0, 1, 0));
  // Unit disk of radiance 1 at height 1 (pi/2 for a true disk), as the generator's 128-gon.
  std::vector<glm::dvec3> polygon;
  for (int s = 0; s < 128; ++s) polygon.emplace_back(std::cos(2 * kPi * s / 128), 1.0, std::sin(2 * kPi * s / 128));
  const double exact = polygon_irradiance(polygon);
  EXPECT_NEAR(exact, kPi / 2, 1e-3);
  EXPECT_NEAR(full_solution.irradiance[centre].x, exact, 1e-4 * exact);
  const std::size_t half_centre = find_point(half, glm::vec3(0), glm::vec3(0, 1, 0));
  EXPECT_NEAR(half_solution.irradiance[half_centre].x, exact / 2, 1e-4 * exact);
  // The receiver is black: L = Le + 0 * E = 0 there.
  EXPECT_EQ(full_solution.radiance[centre], glm::vec3(0.0f));
}

TEST_F(Solver, SameInputGivesBitIdenticalOutputWhateverTheChunking) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("cornell"));
  SolveOptions options;
  options.bounces = 1;
  options.kernel.resolution = 16;
  const Solution a = solve_irradiance(flat, options);
  options.chunk = 97;
  const Solution b = solve_irradiance(flat, options);
  ASSERT_EQ(a.irradiance.size(), b.irradiance.size());
  EXPECT_EQ(std::memcmp(a.irradiance.data(), b.irradiance.data(), a.irradiance.size() * sizeof(glm::vec3)), 0);
  EXPECT_EQ(std::memcmp(a.radiance.data(), b.radiance.data(), a.radiance.size() * sizeof(glm::vec3)), 0);
  // Light reaches every point of the walls after one bounce; only the ceiling right above the
  // light (which sees the light's back) and the floor under the blocks stay dark.
  std::size_t dark = 0;
  for (std::size_t i = 0; i < flat.points.size(); ++i) {
    const glm::vec3 n = flat.points[i].normal, e = a.irradiance[i];
    if (std::abs(n.y) < 0.5f && flat.points[i].position.y > 0.0f && flat.points[i].position.y < 0.5488f &&
        (flat.points[i].position.x < 0.001f || flat.points[i].position.x > 0.549f || flat.points[i].position.z > 0.559f)) {
      EXPECT_GT(e.x + e.y + e.z, 0.0f) << i;
    }
    dark += e.x + e.y + e.z == 0.0f;
  }
  EXPECT_LT(dark, flat.points.size() / 50);
}

// A CPU rasterizer's workgroups render several views each, a GPU's one (KernelConfig::
// views_per_group): each view is its workgroup's alone, so the split changes no bit.
TEST_F(Solver, SameInputGivesBitIdenticalOutputWhateverTheViewsPerWorkgroup) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("cornell"));
  SolveOptions options;
  options.bounces = 1;
  options.kernel.resolution = 16;
  options.chunk = 500;
  options.kernel.views_per_group = 1;
  const Solution one = solve_irradiance(flat, options);
  for (int views : {3, int(NU_MAX_VIEWS_PER_GROUP)}) {
    options.kernel.views_per_group = views;
    const Solution more = solve_irradiance(flat, options);
    ASSERT_EQ(one.irradiance.size(), more.irradiance.size());
    EXPECT_EQ(std::memcmp(one.irradiance.data(), more.irradiance.data(), one.irradiance.size() * sizeof(glm::vec3)), 0)
        << views;
    EXPECT_EQ(std::memcmp(one.radiance.data(), more.radiance.data(), one.radiance.size() * sizeof(glm::vec3)), 0)
        << views;
  }
  options.kernel.views_per_group = int(NU_MAX_VIEWS_PER_GROUP) + 1;
  EXPECT_THROW(solve_irradiance(flat, options), std::invalid_argument);
  options.kernel.views_per_group = -1;
  EXPECT_THROW(solve_irradiance(flat, options), std::invalid_argument);
  // R = 64 views may take most of llvmpipe's loop budget alone (gi::max_views_per_group).
  options.kernel.resolution = 64;
  options.kernel.views_per_group = 2;
  EXPECT_THROW(solve_irradiance(flat, options), std::invalid_argument);
}

// The kernel reads its point, triangle, radiance, material and child-range tables as buffer
// textures (KernelConfig::texel_tables) or as storage buffers: the same bits, on the box with a
// bounce (the second pass fetches the radiance the first one wrote) and on valley probes
// (see-through sky and clouds, two-sided cards, the sun).
TEST_F(Solver, TexelTablesGiveTheBitsOfStorageBuffers) {
  const auto same = [](const Solution& a, const Solution& b) {
    return a.irradiance.size() == b.irradiance.size() &&
           std::memcmp(a.irradiance.data(), b.irradiance.data(), a.irradiance.size() * sizeof(glm::vec3)) == 0 &&
           std::memcmp(a.radiance.data(), b.radiance.data(), a.radiance.size() * sizeof(glm::vec3)) == 0;
  };
  SolveOptions box;
  box.bounces = 1;
  box.kernel.resolution = 16;
  const scene::FlatScene cornell = scene::flatten(scene::make_builtin_scene("cornell"));
  const Solution texels = solve_irradiance(cornell, box);
  box.kernel.texel_tables = false;
  EXPECT_TRUE(same(texels, solve_irradiance(cornell, box)));

  const scene::FlatScene valley = scene::flatten(scene::make_builtin_scene("valley"));
  SolveOptions probes;
  for (std::uint32_t p = 0; p < valley.points.size(); p += 4000) probes.views.push_back(p);
  const Solution valley_texels = solve_irradiance(valley, probes);
  probes.kernel.texel_tables = false;
  EXPECT_TRUE(same(valley_texels, solve_irradiance(valley, probes)));
  double lit = 0;
  for (const glm::vec3& e : valley_texels.irradiance) lit += e.x > 0 ? 1 : 0;
  EXPECT_GT(lit, 0.5 * probes.views.size());  // most probes see the sky: the comparison is not of zeros
}

TEST_F(Solver, RejectsBadOptions) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("furnace"));
  SolveOptions options;
  options.kernel.resolution = 24;
  EXPECT_THROW(solve_irradiance(flat, options), std::invalid_argument);
  options.kernel.resolution = 32;
  options.bounces = -1;
  EXPECT_THROW(solve_irradiance(flat, options), std::invalid_argument);
}

TEST_F(Solver, TablesAreWrittenAsNpyAndCsv) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("furnace"));
  const Solution s = solve_irradiance(flat, {});
  test::TempDir dir;
  scene::write_point_table(dir.path() / "e.npy", flat, {s.irradiance, s.radiance});
  scene::write_point_table(dir.path() / "e64.npy", flat, {s.irradiance, s.radiance}, scene::Precision::Float64);
  scene::write_point_table(dir.path() / "e.csv", flat, {s.irradiance, s.radiance});
  const std::string npy = io::read_file(dir.path() / "e.npy", 1 << 24);
  ASSERT_EQ(npy.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t header = std::uint8_t(npy[8]) | (std::uint8_t(npy[9]) << 8);
  EXPECT_EQ((10 + header) % 64, 0u);
  EXPECT_THAT(npy.substr(10, header), ::testing::HasSubstr(fmt::format("'descr': '<f4', 'fortran_order': False, 'shape': ({}, 12)", flat.points.size())));
  EXPECT_EQ(npy.size(), 10 + header + flat.points.size() * 12 * 4);
  float e0;
  std::memcpy(&e0, npy.data() + 10 + header + 6 * 4, 4);  // row 0, column Er
  EXPECT_EQ(e0, s.irradiance[0].x);
  EXPECT_EQ(io::read_file(dir.path() / "e64.npy", 1 << 24).size(), 10 + header + flat.points.size() * 12 * 8);
  std::ifstream csv(dir.path() / "e.csv");
  std::string first;
  std::getline(csv, first);
  EXPECT_EQ(first, scene::kPointColumns);
  EXPECT_THROW(scene::write_point_table(dir.path() / "e.txt", flat, {s.irradiance, s.radiance}), std::invalid_argument);
  // A non-finite value is refused whatever computed it, and nothing is written.
  std::vector<glm::vec3> bad = s.irradiance;
  bad[7].z = std::numeric_limits<float>::infinity();
  EXPECT_THAT([&] { scene::write_point_table(dir.path() / "bad.npy", flat, {bad, s.radiance}); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("point 7 has a non-finite value")));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad.npy"));
}

}  // namespace
}  // namespace nusselt::gi
