// The LOD builder (content/lod) on generated meshes: closed ones (sphere, torus) through OpenVDB,
// open ones (a terrain-like grid, foliage cards) and thin ones through simplification; every
// result passes check_lod (total and unique parents, coarse levels on finest points), budgets
// hold, errors shrink towards the source and refinement distances follow them; several meshes
// merge into one hierarchy; OBJ + MTL emission arrives.
#include <cmath>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "content/import/mesh_import.h"
#include "content/lod/lod_builder.h"
#include "content/lod/lod_check.h"
#include "content/lod/mesh_merge.h"
#include "engine/scene/procedural.h"
#include "tests/cpp/scene/scene_test_util.h"

namespace nusselt::content {
namespace {

constexpr float kPi = 3.14159265358979f;

scene::Mesh torus(int nu, int nv, float major = 1.0f, float minor = 0.35f) {
  scene::Mesh m;
  m.name = "torus";
  scene::Material clay;
  clay.id = "clay";
  m.materials = {clay};
  m.levels.resize(1);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const float u = 2 * kPi * i / nu, v = 2 * kPi * j / nv;
      const glm::vec3 n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
      m.points.add(glm::vec3((major + minor * std::cos(v)) * std::cos(u), (major + minor * std::cos(v)) * std::sin(u),
                             minor * std::sin(v)),
                   n, 0);
    }
  auto at = [&](int i, int j) { return std::uint32_t((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.levels[0].triangles.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1)}, 0});
      m.levels[0].triangles.push_back({{at(i, j), at(i + 1, j + 1), at(i, j + 1)}, 0});
    }
  return m;
}

void expect_sound(const scene::Mesh& m, const LodReport& report, std::size_t levels, float budget_ratio) {
  const LodCheck check = check_lod(m);
  EXPECT_THAT(check.problems, ::testing::IsEmpty());
  ASSERT_EQ(m.levels.size(), levels);
  for (std::size_t l = 0; l + 1 < m.levels.size(); ++l) {
    const double budget = double(m.levels.back().triangles.size()) / std::pow(budget_ratio, double(levels - 1 - l));
    EXPECT_LE(m.levels[l].triangles.size(), std::size_t(budget) + 1) << "level " << l;
    EXPECT_GT(m.levels[l].geometric_error, 0.0f);
    EXPECT_FLOAT_EQ(m.levels[l].distance_threshold, scene::distance_threshold_for(m.levels[l].geometric_error));
    if (l > 0) {
      EXPECT_LT(m.levels[l].geometric_error, m.levels[l - 1].geometric_error) << "finer levels are closer";
    }
  }
  EXPECT_EQ(report.triangles.size(), levels);
}

TEST(LodBuilder, ClosedMeshesGoThroughTheLevelSet) {
  for (const scene::Mesh& source :
       {torus(96, 48), scene::generate("sphere", scene::ParamSet{{"segments", 96.0}, {"rings", 48.0},
                                                                  {"material", std::string("stone")}})}) {
    ASSERT_TRUE(is_closed(source.levels[0].triangles, source.points.positions));
    LodReport report;
    const scene::Mesh m = build_lod(source, LodOptions{}, &report);
    EXPECT_EQ(report.path, LodPath::LevelSet) << report.why;
    expect_sound(m, report, 4, 4.0f);
    // The source is kept as the finest level, only reordered.
    EXPECT_EQ(m.levels.back().triangles.size(), source.levels[0].triangles.size());
    EXPECT_EQ(m.points.positions, source.points.positions);
    // A remeshed level of a torus of minor radius 0.35 stays within a few voxels of it.
    EXPECT_LT(m.levels[0].geometric_error, 0.35f);
  }
}

TEST(LodBuilder, OpenAndCardMeshesAreSimplifiedOnTheirOwnVertices) {
  const scene::Mesh grid = scene::generate("heightfield", scene::ParamSet{{"size", 100.0}, {"base_cells", 64.0}, {"levels", 1.0},
                                                                          {"material", std::string("ground")}});
  const scene::Mesh cards = scene::generate("foliage", scene::ParamSet{{"count", 400.0}, {"material", std::string("leaves")}});
  for (const scene::Mesh* source : {&grid, &cards}) {
    ASSERT_FALSE(is_closed(source->levels[0].triangles, source->points.positions));
    LodReport report;
    const scene::Mesh m = build_lod(*source, LodOptions{}, &report);
    EXPECT_EQ(report.path, LodPath::Simplification) << report.why;
    EXPECT_THAT(report.why, ::testing::HasSubstr("open edges"));
    EXPECT_THAT(check_lod(m).problems, ::testing::IsEmpty());
    EXPECT_GE(m.levels.size(), 2u);
  }
}

TEST(LodBuilder, ThinClosedMeshesFallBackToSimplification) {
  // A closed slab 1 mm thick: OpenVDB still finds its surface at voxels of 14 cm (the level set
  // follows both faces to a micrometre), so it stays on the level-set path and stays close.
  const scene::Mesh slab = scene::generate("box", scene::ParamSet{{"min", glm::vec3(0, 0, 0)}, {"max", glm::vec3(2, 0.001f, 2)},
                                                                   {"subdivisions", 24.0}, {"material", std::string("sheet")}});
  ASSERT_TRUE(is_closed(slab.levels[0].triangles, slab.points.positions));
  LodReport report;
  scene::Mesh m = build_lod(slab, LodOptions{}, &report);
  EXPECT_EQ(report.path, LodPath::LevelSet);
  EXPECT_THAT(check_lod(m).problems, ::testing::IsEmpty());
  ASSERT_GE(m.levels.size(), 2u);
  EXPECT_LT(m.levels[m.levels.size() - 2].geometric_error, 0.2f);  // about a voxel at most
  // Voxels far larger than the object leave no surface: simplification takes over, and says why.
  const scene::Mesh pebble = scene::generate("sphere", scene::ParamSet{{"radius", 0.05}, {"segments", 48.0}, {"rings", 24.0},
                                                                        {"material", std::string("stone")}});
  LodOptions coarse;
  coarse.voxel_size = 1.0f;
  m = build_lod(pebble, coarse, &report);
  EXPECT_EQ(report.path, LodPath::Simplification);
  EXPECT_THAT(report.why, ::testing::HasSubstr("thin for the level set"));
  EXPECT_THAT(check_lod(m).problems, ::testing::IsEmpty());
}

TEST(LodBuilder, MeshesMergeIntoOneHierarchy) {
  const scene::Mesh a = build_lod(torus(48, 24), LodOptions{});
  LodOptions two;
  two.levels = 2;
  const scene::Mesh b = build_lod(scene::generate("sphere", scene::ParamSet{{"segments", 32.0}, {"rings", 16.0},
                                                                             {"material", std::string("clay")}}),
                                  two);
  const scene::Mesh merged = merge_meshes({a, b});
  EXPECT_THAT(check_lod(merged).problems, ::testing::IsEmpty());
  ASSERT_EQ(merged.levels.size(), a.levels.size());
  EXPECT_EQ(merged.points.size(), a.points.size() + b.points.size());
  EXPECT_EQ(merged.materials.size(), 1u);  // both call theirs "clay", with the same definition
  EXPECT_EQ(merged.levels.back().triangles.size(), a.levels.back().triangles.size() + b.levels.back().triangles.size());
  scene::Mesh other = b;
  other.materials[0].albedo = glm::vec3(0.9f);
  EXPECT_THAT([&] { merge_meshes({a, other}); },
              ::testing::ThrowsMessage<scene::SceneError>(::testing::HasSubstr("material 'clay' is defined differently")));
}

// A merged level lights from the farthest of its parts' lighting distances (a part's 0 being its
// geometry's), and says 0 again where that is the merged level's own refinement distance.
TEST(LodBuilder, MergedLevelsLightFromTheFarthestOfTheirParts) {
  auto stand = [](double seed, double angle) {
    return scene::generate("foliage", scene::ParamSet{{"size", 400.0}, {"count", 500.0}, {"levels", 3.0},
                                                      {"placement_seed", seed}, {"lighting_angle", angle},
                                                      {"material", std::string("leaves")}});
  };
  const scene::Mesh near = stand(1, 0.5), far = stand(2, 0.25), plain = stand(3, 0);
  const scene::Mesh lit = merge_meshes({near, far});
  const scene::Mesh mixed = merge_meshes({near, plain});
  for (std::size_t l = 0; l + 1 < lit.levels.size(); ++l) {
    ASSERT_GT(far.levels[l].lighting_distance, near.levels[l].lighting_distance);
    ASSERT_LT(far.levels[l].lighting_distance,
              std::max(near.levels[l].distance_threshold, far.levels[l].distance_threshold));
    EXPECT_EQ(lit.levels[l].lighting_distance, far.levels[l].lighting_distance) << "level " << l;
    // The plain part lights at its geometry's distance, farther than the near part's lighting.
    const float plain_light = plain.levels[l].distance_threshold;
    ASSERT_GT(plain_light, near.levels[l].lighting_distance);
    const float threshold = std::max(near.levels[l].distance_threshold, plain_light);
    EXPECT_EQ(mixed.levels[l].distance_threshold, threshold);
    EXPECT_EQ(mixed.levels[l].lighting_distance, plain_light < threshold ? plain_light : 0.0f) << "level " << l;
  }
  EXPECT_EQ(lit.levels.back().lighting_distance, 0.0f);
  for (const scene::LodLevel& level : merge_meshes({plain, stand(4, 0)}).levels)
    EXPECT_EQ(level.lighting_distance, 0.0f) << "parts that light at their geometry's merge into one that does";
}

TEST(LodBuilder, RefusesBadOptions) {
  const scene::Mesh t = torus(12, 6);
  LodOptions o;
  o.levels = 0;
  EXPECT_THROW(build_lod(t, o), std::invalid_argument);
  o = LodOptions{};
  o.adaptivity = 2;
  EXPECT_THROW(build_lod(t, o), std::invalid_argument);
  o = LodOptions{};
  o.budget_ratio = 1;
  EXPECT_THROW(build_lod(t, o), std::invalid_argument);
}

TEST(LodCheck, FindsOrphansAndForeignPoints) {
  scene::Mesh m = build_lod(torus(48, 24), LodOptions{});
  ASSERT_THAT(check_lod(m).problems, ::testing::IsEmpty());
  // A coarse corner moved to a point the finest level does not use.
  scene::Mesh foreign = m;
  foreign.points.add(glm::vec3(9.0f), glm::vec3(0, 1, 0), 0);
  foreign.levels[0].triangles[0].v[0] = std::uint32_t(foreign.points.size() - 1);
  EXPECT_THAT(check_lod(foreign).problems, ::testing::Contains(::testing::HasSubstr("points the finest level does not")));
  // A child range cut short leaves an orphan (validate(Mesh) itself names it).
  scene::Mesh orphan = m;
  scene::ChildRange& r = orphan.levels[0].children[0];
  if (r.count > 1) {
    --r.count;
    EXPECT_THAT(check_lod(orphan).problems, ::testing::Contains(::testing::HasSubstr("has no parent")));
  }
}

TEST(ObjImport, MtlDiffuseAndEmissionPerUsemtlGroup) {
  test::TempDir dir;
  std::ofstream(dir.path() / "lamp.mtl") << "newmtl glow\nKd 0.1 0.1 0.1\nKe 5 4 3\nnewmtl clay\nKd 0.6 0.4 0.2\n";
  std::ofstream(dir.path() / "lamp.obj") << "mtllib lamp.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
                                            "usemtl glow\nf 1 2 3 4\nusemtl clay\nf 2 5 6 3\n";
  const ImportResult r = import_mesh_file(dir.path() / "lamp.obj");
  ASSERT_EQ(r.mesh.materials.size(), 2u);
  EXPECT_EQ(r.mesh.materials[0].id, "glow");
  EXPECT_EQ(r.mesh.materials[0].emission, glm::vec3(5, 4, 3));
  EXPECT_EQ(r.mesh.materials[1].albedo, glm::vec3(0.6f, 0.4f, 0.2f));
  EXPECT_EQ(r.mesh.finest().triangles.size(), 4u);
}

}  // namespace
}  // namespace nusselt::content
