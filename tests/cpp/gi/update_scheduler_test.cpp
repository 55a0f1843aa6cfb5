// The GPU update scheduler: with a budget for every point it is the Jacobi bounce iteration, bit
// for bit; with a small budget it keeps the budget and the staleness bound; coarse-level lighting
// interpolates through its sources; when nothing moves, nothing is relit; runs are bit-identical.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <variant>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tests/cpp/gi/emitting_shell.h"
#include "gi/irradiance_solver.h"
#include "gi/lighting_lod.h"
#include "gi/update_scheduler.h"
#include "tests/cpp/gl_test_context.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/flatten.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_json.h"

namespace nusselt::gi {
namespace {

scene::Scene hillside() { return scene::read_scene_json(NUSSELT_TEST_DATA "/scenes/hillside.json"); }

FrameInput looking_from(const scene::Camera& camera, std::uint32_t budget) {
  FrameInput in;
  in.camera = camera.position;
  in.view_projection = glm::perspective(glm::radians(camera.vertical_fov_deg), 16.0f / 9.0f, 0.1f, 1e5f) *
                       glm::lookAt(camera.position, camera.target, camera.up);
  in.budget = budget;
  return in;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(LightingLod, SourcesAreVerticesOrClosestPointsOfCoarserTriangles) {
  const scene::FlatScene flat = scene::flatten(hillside());
  const LightingLod lod = build_lighting_lod(flat);
  ASSERT_EQ(lod.points.size(), flat.points.size());
  std::size_t interpolated = 0;
  for (const scene::FlatInstance& inst : flat.instances)
    for (std::uint32_t p = inst.first_point; p < inst.first_point + inst.point_count; ++p) {
      const gpu::GpuPointLod& pl = lod.points[p];
      ASSERT_EQ(pl.level_count, inst.level_count);
      const gpu::GpuPointSource& finest = lod.sources[pl.first_source + pl.level_count - 1];
      EXPECT_EQ(finest.direct, 1u) << "every point is a vertex of its finest level";
      for (std::uint32_t l = 0; l < pl.level_count; ++l) {
        const gpu::GpuPointSource& s = lod.sources[pl.first_source + l];
        EXPECT_EQ(s.level, inst.first_level + l);
        const glm::vec3 w = s.weight;
        EXPECT_NEAR(w.x + w.y + w.z, 1.0f, 1e-6f);
        EXPECT_TRUE(w.x >= 0 && w.y >= 0 && w.z >= 0);
        if (s.direct) {
          EXPECT_EQ(s.a, p);
          continue;
        }
        ++interpolated;
        // The weighted corners are a point of the coarse surface within its level's geometric error.
        const glm::vec3 q = w.x * flat.points[s.a].position + w.y * flat.points[s.b].position +
                            w.z * flat.points[s.c].position;
        EXPECT_LE(glm::length(q - flat.points[p].position), flat.levels[s.level].geometric_error * 1.001f + 1e-4f)
            << "point " << p << " level " << l;
      }
    }
  EXPECT_GT(interpolated, 500u) << "the terrain's coarse levels interpolate most of its points";
}

// A stand of foliage with three stand-in levels over the cards (500 cards on 400 m, the generator's
// default lighting angle).
scene::Scene foliage_stand() {
  scene::Scene s;
  scene::Material leaves;
  leaves.id = "leaves";
  leaves.kind = scene::MaterialKind::Card;
  leaves.albedo = glm::vec3(0.2f, 0.35f, 0.1f);
  leaves.param = 0.4f;
  s.materials = {leaves};
  s.add_instance(s.add_generated_mesh("foliage", "foliage",
                                      scene::ParamSet{{"size", 400.0}, {"count", 500.0}, {"margin", 0.0},
                                                      {"levels", 4.0}, {"material", std::string("leaves")}}));
  return s;
}

// On a stand-in level each side of a card takes the stand-in's side that faces its way (within 90
// degrees), its back the other sides of its front's: stand-ins turn at random, and the light on a
// card follows the way it faces.
TEST(LightingLod, CardSidesTakeTheStandInSideThatFacesTheirWay) {
  const scene::FlatScene flat = scene::flatten(foliage_stand());
  const LightingLod lod = build_lighting_lod(flat);
  std::size_t same_side = 0, other_side = 0;
  for (std::uint32_t p = 0; p < flat.points.size(); ++p) {
    const gpu::GpuPointLod& pl = lod.points[p];
    for (std::uint32_t l = 0; l + 1 < pl.level_count; ++l) {
      const gpu::GpuPointSource& s = lod.sources[pl.first_source + l];
      if (s.direct) continue;
      for (const std::uint32_t v : {s.a, s.b, s.c}) {
        EXPECT_GE(glm::dot(flat.points[v].normal, flat.points[p].normal), 0.0f) << "point " << p << " level " << l;
        ((flat.points[v].flags ^ flat.points[p].flags) == 0u ? same_side : other_side) += 1;
      }
    }
  }
  EXPECT_GT(same_side, 1000u);
  EXPECT_GT(other_side, 1000u);
}

TEST(LightingLod, ClosestPointWeightsOfEveryRegion) {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  auto near = [](glm::vec3 x, glm::vec3 y) { return glm::length(x - y) < 1e-6f; };
  EXPECT_TRUE(near(scene::closest_point_weights({0.25f, 0.25f, 3}, a, b, c), {0.5f, 0.25f, 0.25f}));  // face
  EXPECT_TRUE(near(scene::closest_point_weights({-1, -1, 0}, a, b, c), {1, 0, 0}));                   // vertex a
  EXPECT_TRUE(near(scene::closest_point_weights({2, -1, 0}, a, b, c), {0, 1, 0}));                    // vertex b
  EXPECT_TRUE(near(scene::closest_point_weights({0.5f, -1, 0}, a, b, c), {0.5f, 0.5f, 0}));           // edge ab
  EXPECT_TRUE(near(scene::closest_point_weights({1, 1, 0}, a, b, c), {0, 0.5f, 0.5f}));               // edge bc
  EXPECT_TRUE(near(scene::closest_point_weights({0, 0, 0}, a, a, a), {1, 0, 0}));                     // degenerate
}

class Scheduler : public ::testing::Test {
 protected:
  void SetUp() override { context_ = test::debug_context(gl::Backend::Egl); }
  std::unique_ptr<gl::Context> context_;
};

// Every point of the Cornell box (one level) relit every frame, nothing blended: frame f is the
// Jacobi iteration's pass f - 1, to the bit (the same kernel reading the same radiance), however
// the views are dealt to workgroups.
// The Cornell box with every quad at one level: the scheduler lights a mesh with levels through
// the points its chosen level needs (FarMeshesAreLitOnACoarseLevelAndInterpolated), the solver
// every point, so the two agree point by point only where each mesh has one level.
scene::Scene one_level_cornell() {
  scene::Scene s = scene::make_builtin_scene("cornell");
  for (scene::SceneMesh& m : s.meshes) {
    auto& call = std::get<scene::GeneratorCall>(m.origin);
    call.params.set("levels", 1.0);
    auto mesh = std::make_shared<scene::Mesh>(scene::generate(call.generator, call.params));
    mesh->name = m.name;
    m.mesh = std::move(mesh);
  }
  return s;
}

// Frames 1 .. `frames` of the one-level Cornell box against the solver's passes 0 .. frames - 1,
// to the bit, with the kernel variant `sharp_emitters` in both; the scheduler's kernel renders
// `views_per_group` views a workgroup (0: as the device wants), the solver's as the device wants.
void expect_the_jacobi_iteration(int frames, bool sharp_emitters, int views_per_group = 0) {
  const scene::Scene s = one_level_cornell();
  const scene::FlatScene flat = scene::flatten(s);
  SchedulerConfig config;
  config.resolution = 16;
  config.blend_time_s = 0;
  config.tolerance = 0;
  config.sharp_emitters = sharp_emitters;
  config.views_per_group = views_per_group;
  UpdateScheduler scheduler(flat, config);
  const auto n = static_cast<std::uint32_t>(flat.points.size());
  for (int frame = 1; frame <= frames; ++frame) {
    const FrameStats stats = scheduler.update(looking_from(s.cameras.at(0), n));
    std::uint32_t receivers = 0;
    for (const auto& p : flat.points) receivers += glm::length(flat.materials[p.material].albedo) > 0 ? 1 : 0;
    EXPECT_EQ(stats.queued, receivers) << "frame " << frame;
    EXPECT_EQ(stats.overdue, 0u);
    // More views than a dispatch has workgroups: the scheduler's workgroups loop over views
    // (the count read from its counters on the GPU), the solver's over its chunks' views.
    EXPECT_GT(stats.queued, NU_KERNEL_GROUPS);
    SolveOptions options;
    options.kernel.resolution = 16;
    options.kernel.sharp_emitters = sharp_emitters;
    options.bounces = frame - 1;
    const Solution solution = solve_irradiance(flat, options);
    const std::vector<glm::vec4> e = scheduler.read_irradiance();
    std::vector<glm::vec4> expected(n);
    for (std::uint32_t i = 0; i < n; ++i)
      expected[i] = glm::length(flat.materials[flat.points[i].material].albedo) > 0 ? glm::vec4(solution.irradiance[i], 0)
                                                                                      : glm::vec4(0);
    EXPECT_TRUE(same_bits(e, expected)) << "frame " << frame;
    if (sharp_emitters && frame == 1) {  // and the variant is not the default one under another name
      options.kernel.sharp_emitters = false;
      const Solution pixels = solve_irradiance(flat, options);
      std::vector<glm::vec4> lattice(n, glm::vec4(0));
      for (std::uint32_t i = 0; i < n; ++i)
        if (glm::length(flat.materials[flat.points[i].material].albedo) > 0) lattice[i] = glm::vec4(pixels.irradiance[i], 0);
      EXPECT_FALSE(same_bits(e, lattice));
    }
  }
}

TEST_F(Scheduler, WithABudgetForEveryPointItIsTheJacobiIteration) { expect_the_jacobi_iteration(3, false); }

// One view a workgroup (a GPU's split) against the solver's split for this device (a CPU's: four).
TEST_F(Scheduler, OneViewPerWorkgroupIsTheSameJacobiIteration) { expect_the_jacobi_iteration(1, false, 1); }

// The game's --sharp-emitters: the scheduler's kernel takes the variant the solver takes.
TEST_F(Scheduler, WithSharpEmittersItIsTheirJacobiIteration) { expect_the_jacobi_iteration(1, true); }

// More views than one slice holds: the kernel's dispatches are slices of NU_KERNEL_SLICE_VIEWS
// views, so that no workgroup loops over more than NU_MAX_VIEWS_PER_GROUP views (llvmpipe leaves
// every loop of an invocation after 65,535 iterations in all; see gpu_layout.h); a frame that
// takes every point is still the Jacobi pass, bit for bit, the last slice partly filled.
TEST_F(Scheduler, AFrameOfSeveralSlicesIsTheJacobiIteration) {
  scene::Scene s;
  s.name = "slices";
  scene::Material floor, lamp;
  floor.id = "floor";
  floor.albedo = glm::vec3(0.5f);
  lamp.id = "lamp";
  lamp.emission = glm::vec3(1.0f);
  s.materials = {floor, lamp};
  s.add_instance(s.add_generated_mesh("floor", "quad",
                                      scene::ParamSet{{"p0", glm::vec3(-2, 0, 2)}, {"p1", glm::vec3(2, 0, 2)},
                                                      {"p2", glm::vec3(2, 0, -2)}, {"p3", glm::vec3(-2, 0, -2)},
                                                      {"subdivisions", 64.0}, {"material", std::string("floor")}}));
  s.add_instance(s.add_generated_mesh("lamp", "disk",
                                      scene::ParamSet{{"centre", glm::vec3(0, 1, 0)}, {"normal", glm::vec3(0, -1, 0)},
                                                      {"radius", 0.5}, {"segments", 16.0}, {"rings", 1.0},
                                                      {"material", std::string("lamp")}}));
  s.cameras.push_back(scene::Camera{"above", glm::vec3(0, 3, 3), glm::vec3(0), {0, 1, 0}, 60.0f});
  const scene::FlatScene flat = scene::flatten(s);
  const auto n = static_cast<std::uint32_t>(flat.points.size());
  SchedulerConfig config;
  config.resolution = 8;
  config.blend_time_s = 0;
  config.tolerance = 0;
  UpdateScheduler scheduler(flat, config);
  const FrameStats stats = scheduler.update(looking_from(s.cameras.at(0), n));
  EXPECT_EQ(stats.queued, n);  // every point has albedo
  EXPECT_GT(stats.queued, NU_KERNEL_SLICE_VIEWS);
  SolveOptions options;
  options.kernel.resolution = 8;
  options.bounces = 0;
  const Solution solution = solve_irradiance(flat, options);
  const std::vector<glm::vec4> e = scheduler.read_irradiance();
  std::vector<glm::vec4> expected(n);
  for (std::uint32_t i = 0; i < n; ++i) expected[i] = glm::vec4(solution.irradiance[i], 0);
  EXPECT_TRUE(same_bits(e, expected));
  // Every floor point sees the lamp: every slice's views were rendered.
  std::uint32_t lit_floor = 0;
  for (std::uint32_t i = 0; i < n; ++i) lit_floor += flat.points[i].normal.y > 0.5f && e[i].x > 0.0f ? 1 : 0;
  EXPECT_EQ(lit_floor, 65u * 65u);
}

// R = 64 views whose lists overflow decide their rounds again and may take more than half of
// llvmpipe's loop budget each (gi::max_views_per_group), so at R = 64 a slice holds one view per
// workgroup. Inside an emitting sphere every view sees pi; a frame of more views than a slice
// holds lit every one (with four views a workgroup, views after the first of a workgroup came
// out black).
TEST_F(Scheduler, OverflowingR64ViewsAreEachLitInAFrameOfSeveralSlices) {
  scene::Scene s = test::emitting_shell(0.5f);
  s.cameras.push_back(scene::Camera{"inside", glm::vec3(0), glm::vec3(0, 0, -1), {0, 1, 0}, 60.0f});
  const scene::FlatScene flat = scene::flatten(s);
  const auto n = static_cast<std::uint32_t>(flat.points.size());
  SchedulerConfig config;
  config.resolution = 64;
  config.lod_pixels = 0.01f;  // lists overflow (Lod.AnOverflowingListKeepsTheRefinementsNearestTheView)
  config.blend_time_s = 0;
  config.tolerance = 0;
  config.lod_scale = 1e3f;  // every point lit from its finest level: more views than a slice
  UpdateScheduler scheduler(flat, config);
  FrameInput in = looking_from(s.cameras.at(0), n);
  in.budget = NU_KERNEL_GROUPS + 64;  // two slices at R = 64
  const FrameStats stats = scheduler.update(in);
  ASSERT_GT(stats.queued, NU_KERNEL_GROUPS);
  const std::vector<glm::vec4> e = scheduler.read_irradiance();
  std::uint32_t lit = 0, dark = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (e[i].x == 0.0f) continue;  // not queued this frame
    ++lit;
    if (std::abs(e[i].x - 3.14159265f) > 0.003f) ++dark;
  }
  EXPECT_EQ(lit, stats.queued);
  EXPECT_EQ(dark, 0u);
}

// A small budget and a staleness bound: every frame renders at most the budget plus the overdue
// points, no point waits the bound or longer, and every needed point is lit within the bound.
TEST_F(Scheduler, KeepsTheBudgetAndTheStalenessBound) {
  const scene::Scene s = hillside();
  const scene::FlatScene flat = scene::flatten(s);
  SchedulerConfig config;
  config.resolution = 8;
  config.max_wait = 6;
  UpdateScheduler scheduler(flat, config);
  const std::uint32_t budget = 40;
  std::uint32_t overdue_frames = 0;
  for (int frame = 1; frame <= 14; ++frame) {
    FrameInput in = looking_from(s.cameras.at(0), budget);
    in.lights_moved = true;  // the sun moves every frame: everything is always waiting
    const FrameStats stats = scheduler.update(in);
    EXPECT_LE(stats.queued, std::max(budget, stats.overdue)) << "frame " << frame;
    if (stats.overdue > 0) ++overdue_frames;
    EXPECT_GT(stats.needed, budget);
    for (const gpu::GpuPointState& state : scheduler.read_states()) EXPECT_LT(state.wait, config.max_wait);
    if (frame >= int(config.max_wait)) {
      // Everything needed was lit within the last max_wait frames.
      const std::vector<gpu::GpuPointState> states = scheduler.read_states();
      for (std::uint32_t p = 0; p < states.size(); ++p)
        if (states[p].flags & NU_POINT_DIRTY && states[p].wait > 0) {
          EXPECT_GE(states[p].lit_frame + config.max_wait, scheduler.frame()) << "point " << p;
        }
    }
  }
  EXPECT_GT(overdue_frames, 0u) << "the budget is too small for the bound alone: the bound must have acted";
}

// With a budget far below the needed points, the first frame takes the points in the view
// frustum first, and among those the ones whose lighting covers most of the screen (footprint
// 4^levels-above-finest over squared distance): more of the lit points are visible than of those
// left waiting, and of the visible ones the five of largest footprint are lit, the five of
// smallest are not (they differ by many octaves of priority).
TEST_F(Scheduler, VisibleAndNearPointsComeFirst) {
  const scene::Scene s = hillside();
  const scene::FlatScene flat = scene::flatten(s);
  SchedulerConfig config;
  config.resolution = 8;
  config.near_distance = 20;
  UpdateScheduler scheduler(flat, config);
  const FrameStats stats = scheduler.update(looking_from(s.cameras.at(0), 60));
  ASSERT_EQ(stats.queued, 60u);
  ASSERT_GT(stats.needed, 300u);
  const std::vector<gpu::GpuPointState> states = scheduler.read_states();
  const LightingLod lod = build_lighting_lod(flat);
  std::uint32_t lit = 0, lit_visible = 0, waiting = 0, waiting_visible = 0;
  std::vector<std::pair<double, bool>> visible_points;  // (footprint, lit)
  for (std::uint32_t p = 0; p < states.size(); ++p) {
    const bool is_lit = states[p].flags & NU_POINT_LIT, visible = states[p].flags & NU_POINT_VISIBLE;
    const gpu::GpuPointSource& src = lod.sources[lod.points[p].first_source + states[p].level];
    if (!is_lit && !(src.direct && states[p].flags & NU_POINT_DIRTY && lod.points[p].flags & NU_POINT_RECEIVER)) continue;
    (is_lit ? lit : waiting) += 1;
    (is_lit ? lit_visible : waiting_visible) += visible;
    if (visible) {
      const double d = glm::length(flat.points[p].position - s.cameras.at(0).position);
      const int step = int(lod.points[p].level_count - 1 - states[p].level);
      visible_points.emplace_back(std::pow(4.0, step) / (400.0 + d * d), is_lit);
    }
  }
  ASSERT_EQ(lit, 60u);
  EXPECT_GT(double(lit_visible) / lit, double(waiting_visible) / waiting);
  std::sort(visible_points.begin(), visible_points.end());
  ASSERT_GE(visible_points.size(), 100u);
  ASSERT_GT(visible_points.back().first, 16 * visible_points.front().first);
  for (int k = 0; k < 5; ++k) {
    EXPECT_FALSE(visible_points[k].second) << "footprint " << visible_points[k].first;
    EXPECT_TRUE(visible_points[visible_points.size() - 1 - k].second)
        << "footprint " << visible_points[visible_points.size() - 1 - k].first;
  }
}

// The sun stops: after the last change settles, the queue stays empty and every table keeps its
// bits, frame after frame.
TEST_F(Scheduler, NothingIsRelitWhenNothingMoves) {
  const scene::Scene s = hillside();
  const scene::FlatScene flat = scene::flatten(s);
  SchedulerConfig config;
  config.resolution = 8;
  config.tolerance = 1e-3f;
  config.blend_time_s = 0.05f;
  UpdateScheduler scheduler(flat, config);
  const auto n = static_cast<std::uint32_t>(flat.points.size());
  int settled_at = -1;
  for (int frame = 1; frame <= 40 && settled_at < 0; ++frame) {
    const FrameStats stats = scheduler.update(looking_from(s.cameras.at(0), n));
    if (stats.queued == 0) settled_at = frame;
  }
  ASSERT_GT(settled_at, 1) << "the bounces settle within 40 full frames";
  const std::vector<glm::vec4> e = scheduler.read_irradiance();
  for (int frame = 0; frame < 30; ++frame) {
    const FrameStats stats = scheduler.update(looking_from(s.cameras.at(0), n));
    EXPECT_EQ(stats.queued, 0u);
    EXPECT_EQ(stats.waiting, 0u);
  }
  EXPECT_TRUE(same_bits(scheduler.read_irradiance(), e));
  const std::vector<glm::vec4> shown = scheduler.read_display();
  scheduler.update(looking_from(s.cameras.at(0), n));
  EXPECT_TRUE(same_bits(scheduler.read_display(), shown)) << "the blend has settled too";
  // The sun moves once: the scheduler wakes up (set_points says what moved).
  scheduler.set_points(find_instance(flat, "sun")->first_point, sun_points(flat, s.suns.at(0), 5.0));
  EXPECT_GT(scheduler.update(looking_from(s.cameras.at(0), n)).queued, 0u);
}

// Far from the camera the terrain is lit on its coarse level: only that level's vertices get
// views, and every other point is its source triangle's weighted corners.
TEST_F(Scheduler, FarMeshesAreLitOnACoarseLevelAndInterpolated) {
  const scene::Scene s = hillside();
  const scene::FlatScene flat = scene::flatten(s);
  SchedulerConfig config;
  config.resolution = 8;
  config.blend_time_s = 0;
  UpdateScheduler scheduler(flat, config);
  scene::Camera far = s.cameras.at(0);
  far.position = glm::vec3(0, 5000, 0);
  far.target = glm::vec3(0, 0, 0);
  far.up = glm::vec3(0, 0, -1);
  const auto n = static_cast<std::uint32_t>(flat.points.size());
  const FrameStats stats = scheduler.update(looking_from(far, n));
  const LightingLod lod = build_lighting_lod(flat);
  const scene::FlatInstance& terrain = *find_instance(flat, "terrain");
  std::uint32_t coarse_vertices = 0;
  for (std::uint32_t p = terrain.first_point; p < terrain.first_point + terrain.point_count; ++p)
    coarse_vertices += lod.sources[lod.points[p].first_source].direct;
  const std::vector<gpu::GpuPointState> states = scheduler.read_states();
  const std::vector<glm::vec4> e = scheduler.read_irradiance();
  std::uint32_t lit_terrain = 0;
  for (std::uint32_t p = terrain.first_point; p < terrain.first_point + terrain.point_count; ++p) {
    EXPECT_EQ(states[p].level, 0u);
    const gpu::GpuPointSource& src = lod.sources[lod.points[p].first_source];
    if (states[p].flags & NU_POINT_LIT) {
      ++lit_terrain;
      EXPECT_EQ(src.direct, 1u) << "only coarse vertices get views";
    } else {
      const glm::vec3 expected = src.weight.x * glm::vec3(e[src.a]) + src.weight.y * glm::vec3(e[src.b]) +
                                 src.weight.z * glm::vec3(e[src.c]);
      EXPECT_LE(glm::length(glm::vec3(e[p]) - expected), 1e-4f * glm::length(expected) + 1e-6f);
    }
  }
  EXPECT_EQ(lit_terrain, coarse_vertices);
  EXPECT_LT(stats.queued, n / 2);
  // Lit: the sun is up and reaches the terrain.
  float brightest = 0;
  for (std::uint32_t p = terrain.first_point; p < terrain.first_point + terrain.point_count; ++p)
    brightest = std::max(brightest, e[p].y);
  EXPECT_GT(brightest, 10.0f);
}

// Foliage takes its light from a stand-in level nearer than its geometry refines: 300 m above the
// stand, every card is lit on the coarsest level whose lighting distance it is beyond, coarser than
// the level whose geometry a view there draws, and far fewer views are needed than card points.
TEST_F(Scheduler, FoliageIsLitFromStandInsWhereItsCardsAreStillDrawn) {
  const scene::FlatScene flat = scene::flatten(foliage_stand());
  SchedulerConfig config;
  config.resolution = 8;
  UpdateScheduler scheduler(flat, config);
  scene::Camera above;
  above.position = glm::vec3(0, 300, 0);
  above.target = glm::vec3(0, 0, 0);
  above.up = glm::vec3(0, 0, -1);
  const FrameStats stats = scheduler.update(looking_from(above, 0));
  const std::vector<gpu::GpuPointState> states = scheduler.read_states();
  const scene::FlatInstance& foliage = *find_instance(flat, "foliage");
  const std::uint32_t finest = foliage.level_count - 1;
  std::uint32_t points = 0, lit_coarser = 0;
  for (std::uint32_t p = 0; p < flat.points.size(); ++p) {
    const float d = glm::length(flat.points[p].position - above.position);
    std::uint32_t lighting = finest, geometry = finest;
    for (std::uint32_t l = finest; l-- > 0;) {
      if (d >= flat.levels[foliage.first_level + l].lighting_distance) lighting = l;
      if (d >= flat.levels[foliage.first_level + l].distance_threshold) geometry = l;
    }
    EXPECT_EQ(states[p].level, lighting) << "point " << p << " at " << d << " m";
    ++points;
    lit_coarser += lighting < geometry;
  }
  EXPECT_EQ(lit_coarser, points) << "every point is lit coarser than the views draw it";
  EXPECT_LT(stats.needed, flat.points.size() / 8);
}

// A warm start that lights only what the frustum shows: every point in view shows, bit for bit,
// what it shows when every needed point is lit (each view sees the light as it was before the
// frame), from fewer views; a see-through shell, whose large triangles reach into view from
// corners far out of it, is lit whole; the next frame needs the rest.
TEST_F(Scheduler, AVisibleOnlyWarmStartShowsWhatAFullOneShows) {
  scene::Scene s = hillside();
  scene::Material air;
  air.id = "air";
  air.kind = scene::MaterialKind::Atmosphere;
  air.albedo = glm::vec3(0.35f, 0.55f, 0.9f);
  air.param = 1e-4f;
  s.materials.push_back(air);
  s.add_instance(s.add_generated_mesh("sky", "sphere",
                                      scene::ParamSet{{"radius", 400.0}, {"segments", 16.0}, {"rings", 8.0},
                                                      {"inward", true}, {"material", std::string("air")}}));
  const scene::FlatScene flat = scene::flatten(s);
  SchedulerConfig config;
  config.resolution = 8;
  config.blend_time_s = 0;
  const auto n = static_cast<std::uint32_t>(flat.points.size());
  UpdateScheduler full(flat, config), in_view(flat, config);
  FrameInput in = looking_from(s.cameras.at(0), n);
  const FrameStats all = full.update(in);
  in.visible_only = true;
  const FrameStats shown = in_view.update(in);
  EXPECT_EQ(all.queued, all.needed);
  EXPECT_EQ(shown.queued, shown.needed);
  EXPECT_LT(shown.needed, all.needed * 3 / 4) << all.needed;
  const std::vector<gpu::GpuPointState> states = in_view.read_states();
  const std::vector<glm::vec4> a = full.read_display(), b = in_view.read_display();
  std::uint32_t visible = 0, same = 0;
  for (std::uint32_t p = 0; p < n; ++p)
    if (states[p].flags & NU_POINT_VISIBLE) {
      ++visible;
      same += std::memcmp(&a[p], &b[p], sizeof(glm::vec4)) == 0;
    }
  EXPECT_GT(visible, 100u);
  EXPECT_EQ(same, visible);
  const scene::FlatInstance& sky = *find_instance(flat, "sky");
  std::uint32_t sky_out_of_view = 0;
  for (std::uint32_t p = sky.first_point; p < sky.first_point + sky.point_count; ++p) {
    EXPECT_TRUE(states[p].flags & NU_POINT_LIT) << "sky point " << p;
    sky_out_of_view += (states[p].flags & NU_POINT_VISIBLE) == 0u;
  }
  EXPECT_GT(sky_out_of_view, sky.point_count / 4);
  in.visible_only = false;
  in.budget = 0;
  const FrameStats next = in_view.update(in);
  EXPECT_EQ(next.needed, all.needed);
  EXPECT_GE(next.waiting, all.needed - shown.needed) << "the points out of view wait";
}

// The overlay's enlarged view: inside the furnace every disk pixel shows the radiance the walls
// send out now (their emission 1 before any frame, 1 + 0.5 x pi / pi after one), the corners of
// the square outside the disk are marked empty.
TEST_F(Scheduler, TheCapturedViewShowsWhatThePointSees) {
  const scene::Scene s = scene::make_builtin_scene("furnace");  // Le = 1, albedo 0.5 everywhere
  const scene::FlatScene flat = scene::flatten(s);
  SchedulerConfig config;
  config.resolution = 16;
  config.blend_time_s = 0;
  UpdateScheduler scheduler(flat, config);
  for (int frame = 0; frame < 2; ++frame) {
    const std::vector<glm::vec4> pixels = scheduler.capture_view(7);
    ASSERT_EQ(pixels.size(), 256u);
    std::uint32_t inside = 0;
    for (const glm::vec4& p : pixels) {
      if (p.w == 0) {
        EXPECT_EQ(glm::vec3(p), glm::vec3(0));
        continue;
      }
      ++inside;
      EXPECT_NEAR(p.y, frame == 0 ? 1.0f : 1.5f, 1e-5f);
    }
    EXPECT_EQ(inside, NU_DISK_PIXELS_16);
    scheduler.update(looking_from(scene::Camera{}, 100000));
  }
}

// The displayed radiance starts at the emission and moves 1 - exp(-dt / blend time) of the way
// towards the new radiance each frame; the radiance the views see is the new value at once.
TEST_F(Scheduler, TheDisplayBlendsTowardsNewLightingOverTheBlendTime) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("furnace"));  // Le = 1, albedo 0.5
  SchedulerConfig config;
  config.resolution = 8;
  config.blend_time_s = 0.5f;
  UpdateScheduler scheduler(flat, config);
  FrameInput in = looking_from(scene::Camera{}, 100000);
  in.dt_s = 0.25;
  const float step = 1.0f - std::exp(-0.5f);
  float expected = 1.0f;  // the emission
  for (int frame = 1; frame <= 3; ++frame) {
    scheduler.update(in);
    const std::vector<glm::vec4> e = scheduler.read_irradiance();
    const std::vector<glm::vec4> shown = scheduler.read_display();
    const float l = 1.0f + 0.5f * e[7].y / 3.14159265f;  // what the point sends out now
    expected += (l - expected) * step;
    EXPECT_NEAR(shown[7].y, expected, 1e-5f) << "frame " << frame;
    EXPECT_LT(shown[7].y, l - 1e-3f) << "still on its way";
  }
}

TEST_F(Scheduler, RunsAreBitIdentical) {
  const scene::Scene s = hillside();
  const scene::FlatScene flat = scene::flatten(s);
  SchedulerConfig config;
  config.resolution = 8;
  std::vector<glm::vec4> first_run;
  for (int run = 0; run < 2; ++run) {
    UpdateScheduler scheduler(flat, config);
    for (int frame = 1; frame <= 5; ++frame) {
      FrameInput in = looking_from(s.cameras.at(0), 64);
      scheduler.set_points(find_instance(flat, "sun")->first_point, sun_points(flat, s.suns.at(0), frame * 2.0));
      in.lights_moved = true;
      scheduler.update(in);
    }
    if (run == 0) first_run = scheduler.read_display();
    else EXPECT_TRUE(same_bits(scheduler.read_display(), first_run));
  }
}

}  // namespace
}  // namespace nusselt::gi
