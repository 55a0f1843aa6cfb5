// Every built-in scene builds, validates, flattens, and round-trips exactly through JSON and
// through binary mesh sets; the analytic scenes have the geometry their closed forms assume.
#include <cmath>
#include <cstring>
#include <filesystem>

#include <gmock/gmock.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "engine/scene/builtin_scenes.h"
#include "engine/scene/flatten.h"
#include "engine/scene/mesh_format.h"
#include "engine/scene/scene_json.h"
#include "tests/cpp/scene/scene_test_util.h"

namespace nusselt::scene {
namespace {

class BuiltinScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinScene, ValidatesAndFlattensToConsistentTables) {
  const Scene s = make_builtin_scene(GetParam());
  EXPECT_EQ(validate(s), "");
  const FlatScene flat = flatten(s);
  ASSERT_FALSE(flat.points.empty());
  EXPECT_EQ(flat.point_colours.size(), flat.points.size());
  EXPECT_EQ(flat.children.size(), flat.triangles.size());
  EXPECT_EQ(flat.material_ids.size(), flat.materials.size());
  for (const gpu::GpuPoint& p : flat.points) {
    EXPECT_LT(p.material, flat.materials.size());
    EXPECT_NEAR(glm::length(p.normal), 1.0f, 1e-5f);
  }
  for (const gpu::GpuTriangle& t : flat.triangles) {
    EXPECT_LT(std::max({t.a, t.b, t.c}), flat.points.size());
    EXPECT_LT(t.material, flat.materials.size());
  }
  for (const FlatInstance& inst : flat.instances)
    for (std::uint32_t l = 0; l < inst.level_count; ++l) {
      const gpu::GpuLodLevel& level = flat.levels[inst.first_level + l];
      for (std::uint32_t t = level.first_triangle; t < level.first_triangle + level.triangle_count; ++t) {
        const gpu::GpuTriangle& tri = flat.triangles[t];
        for (std::uint32_t v : {tri.a, tri.b, tri.c}) {
          EXPECT_GE(v, inst.first_point);
          EXPECT_LT(v, inst.first_point + inst.point_count);
        }
        const gpu::GpuChildRange& c = flat.children[t];
        if (l + 1 == inst.level_count) {
          EXPECT_EQ(c.count, 0u);
        } else {
          const gpu::GpuLodLevel& next = flat.levels[inst.first_level + l + 1];
          EXPECT_GE(c.first, next.first_triangle);
          EXPECT_LE(c.first + c.count, next.first_triangle + next.triangle_count);
        }
      }
    }
}

TEST_P(BuiltinScene, RoundTripsThroughJsonExactly) {
  const Scene original = make_builtin_scene(GetParam());
  const std::string text = scene_to_json(original);
  const Scene again = parse_scene_json(text, GetParam() + ".json");
  EXPECT_EQ(scene_to_json(again), text);
  test::expect_same_flat_scene(flatten(original), flatten(again));
}

TEST_P(BuiltinScene, EveryMeshRoundTripsThroughTheBinaryFormat) {
  const Scene s = make_builtin_scene(GetParam());
  for (const SceneMesh& m : s.meshes) {
    const MeshSetBytes bytes = encode_mesh_set(*m.mesh, m.name);
    const Mesh back = decode_mesh_set(bytes, m.name);
    test::expect_same_mesh(*m.mesh, back);
  }
}

TEST_P(BuiltinScene, ExportsWithMeshSetsAndLoadsBackToTheSameBuffers) {
  test::TempDir dir;
  const Scene original = make_builtin_scene(GetParam());
  const auto file = dir.path() / (GetParam() + ".json");
  export_scene(original, file, /*mesh_sets=*/true);
  const Scene loaded = read_scene_json(file);
  for (const SceneMesh& m : loaded.meshes) EXPECT_TRUE(std::holds_alternative<MeshFile>(m.origin)) << m.name;
  test::expect_same_flat_scene(flatten(original), flatten(loaded));
}

INSTANTIATE_TEST_SUITE_P(All, BuiltinScene,
                         ::testing::Values("cornell", "coaxial_disk", "half_occluded_disk", "furnace", "valley"));

TEST(BuiltinScenes, UnknownNameListsTheKnownOnes) {
  EXPECT_THAT([] { make_builtin_scene("nope"); },
              ::testing::ThrowsMessage<SceneError>(::testing::HasSubstr("known: cornell, coaxial_disk")));
}

TEST(BuiltinScenes, ValleyMeetsItsBrief) {
  const Scene s = make_builtin_scene("valley");
  const Mesh& terrain = *s.meshes.at(*s.find_mesh("terrain")).mesh;
  EXPECT_GE(terrain.finest().triangles.size(), 250'000u);
  // A view's cut starts from a few dozen terrain triangles, not thousands.
  ASSERT_EQ(terrain.levels.size(), 7u);
  EXPECT_LE(terrain.levels[0].triangles.size(), 100u);
  for (std::size_t l = 0; l + 1 < terrain.levels.size(); ++l) {
    EXPECT_EQ(terrain.levels[l + 1].triangles.size(), 4 * terrain.levels[l].triangles.size());
    // Coarser levels are further from the source surface.
    EXPECT_GT(terrain.levels[l].geometric_error, terrain.levels[l + 1].geometric_error);
    EXPECT_FLOAT_EQ(terrain.levels[l].distance_threshold, distance_threshold_for(terrain.levels[l].geometric_error));
  }
  EXPECT_EQ(terrain.finest().geometric_error, 0.0f);
  auto kind_of = [&](const char* mesh) { return s.find_material(s.meshes.at(*s.find_mesh(mesh)).mesh->materials[0].id)->kind; };
  EXPECT_EQ(kind_of("foliage"), MaterialKind::Card);
  EXPECT_EQ(kind_of("clouds"), MaterialKind::Cloud);
  EXPECT_EQ(kind_of("atmosphere"), MaterialKind::Atmosphere);
  // The see-through layers have coarse levels too, refined by distance like the terrain.
  EXPECT_EQ(s.meshes.at(*s.find_mesh("atmosphere")).mesh->levels.size(), 4u);
  EXPECT_EQ(s.meshes.at(*s.find_mesh("clouds")).mesh->levels.size(), 3u);
  ASSERT_EQ(s.suns.size(), 1u);
  EXPECT_GT(s.suns[0].period_s, 0.0);
}

TEST(BuiltinScenes, CornellBoxFacesPointIntoTheRoomAndTheLightDown) {
  const Scene s = make_builtin_scene("cornell");
  const FlatScene flat = flatten(s);
  const glm::vec3 centre(0.278f, 0.274f, 0.280f);
  for (const FlatInstance& inst : flat.instances) {
    const gpu::GpuPoint& p = flat.points[inst.first_point];
    if (inst.name == "light") {
      EXPECT_NEAR(p.normal.y, -1.0f, 1e-6f);
    } else if (inst.name.find("block") == std::string::npos) {
      EXPECT_GT(glm::dot(p.normal, centre - p.position), 0.0f) << inst.name;
    }
  }
  // Both blocks stand on the floor (y = 0) and are 165 mm and 330 mm tall.
  EXPECT_FLOAT_EQ(flatten(s).bounds.max.y, 0.5488f);
}

TEST(BuiltinScenes, HalfOccludedDiskBlockerCoversHalfTheDiskFromTheCentre) {
  // The blocker spans x in [-0.6, 0] at y = 0.5, z in [-0.6, 0.6]: rays from the origin to the
  // disk's half x < 0 (radius 1 at y = 1) cross y = 0.5 at |x|, |z| <= 0.5, inside it.
  const Scene s = make_builtin_scene("half_occluded_disk");
  const Bounds b = s.meshes.at(*s.find_mesh("blocker")).mesh->bounds();
  EXPECT_FLOAT_EQ(b.max.x, 0.0f);
  EXPECT_LE(b.min.x, -0.5f);
  EXPECT_LE(b.min.z, -0.5f);
  EXPECT_GE(b.max.z, 0.5f);
  EXPECT_FLOAT_EQ(b.min.y, 0.5f);
}

TEST(BuiltinScenes, FurnaceIsClosedAndFacesInward) {
  const Scene s = make_builtin_scene("furnace");
  const FlatScene flat = flatten(s);
  for (const gpu::GpuPoint& p : flat.points) EXPECT_LT(glm::dot(p.normal, p.position), 0.0f);
  // Closed: every undirected edge is shared by exactly two triangles once coincident points
  // (the box's faces have their own points) are merged by position.
  EXPECT_TRUE(test::is_closed_surface(flat));
}

TEST(BuiltinScenes, SunMovesAlongItsOrbitAndKeepsItsAngularSize) {
  const Scene s = make_builtin_scene("valley");
  const Sun& sun = s.suns[0];
  const glm::vec3 d0 = sun.direction_at(0), d1 = sun.direction_at(sun.period_s / 4), d2 = sun.direction_at(sun.period_s);
  EXPECT_NEAR(glm::dot(d0, d2), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(d0 - glm::dot(d0, sun.axis) * sun.axis, d1 - glm::dot(d1, sun.axis) * sun.axis), 0.0f, 1e-4f);
  const Mesh m = sun.mesh(123.0);
  EXPECT_NEAR(sun.radius() / sun.distance, std::tan(sun.angular_diameter_deg * 3.14159265358979 / 360), 1e-12);
  // The polytope has the sphere's surface area (so its mean projected area is the sphere's), and
  // so lies a little outside the sphere: its poles by the scale, at most 1/cos(pi / segments).
  double area = 0.0;
  for (const MeshTriangle& t : m.finest().triangles) {
    const glm::dvec3 a(m.points.positions[t.v[0]]), b(m.points.positions[t.v[1]]), c(m.points.positions[t.v[2]]);
    area += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  EXPECT_NEAR(area / (4 * 3.14159265358979 * sun.radius() * sun.radius()), 1.0, 1e-5);
  const Bounds b = m.bounds();
  const double pole = 0.5 * (b.max.y - b.min.y) / sun.radius();
  EXPECT_GT(pole, 1.0);
  EXPECT_LT(pole, 1.0 / std::cos(3.14159265358979 / sun.segments));
  EXPECT_EQ(m.materials[0].emission, sun.radiance);
}

}  // namespace
}  // namespace nusselt::scene
