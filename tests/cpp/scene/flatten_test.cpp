// Flattening: world-space points and normals through nested TRS transforms, mirrored
// transforms keep the front counter-clockwise, material resolution by id, LOD tables.
#include <algorithm>
#include <cmath>
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/builtin_scenes.h"
#include "engine/scene/flatten.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_error.h"
#include "tests/cpp/scene/scene_test_util.h"

namespace nusselt::scene {
namespace {

Material diffuse(const std::string& id, float albedo) {
  Material m;
  m.id = id;
  m.albedo = glm::vec3(albedo);
  return m;
}

glm::vec3 face_normal(const FlatScene& f, const gpu::GpuTriangle& t) {
  return glm::normalize(glm::cross(f.points[t.b].position - f.points[t.a].position,
                                   f.points[t.c].position - f.points[t.a].position));
}

TEST(Flatten, NestedTransformsPlacePointsAndNormalsInWorldSpace) {
  Scene s;
  s.materials = {diffuse("m", 0.5f)};
  const std::size_t quad = s.add_generated_mesh("quad", "quad", ParamSet{{"material", std::string("m")}});
  Node parent;
  parent.name = "parent";
  parent.transform.translation = {10, 0, 0};
  parent.transform.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));  // +y -> -x
  Node child;
  child.name = "child";
  child.mesh = quad;
  child.transform.scale = {2, 5, 2};  // non-uniform: normals need the inverse transpose
  parent.children.push_back(child);
  s.nodes.push_back(parent);
  const FlatScene flat = flatten(s);
  ASSERT_EQ(flat.points.size(), 4u);
  for (const gpu::GpuPoint& p : flat.points) {
    EXPECT_NEAR(p.position.x, 10.0f, 1e-5f);  // the quad lies in y = 0, which the rotation maps to x = 10
    EXPECT_NEAR(p.normal.x, -1.0f, 1e-6f);
    EXPECT_NEAR(std::abs(p.position.z), 1.0f, 1e-6f);  // half-size 0.5 scaled by 2
  }
  for (const gpu::GpuTriangle& t : flat.triangles) EXPECT_GT(glm::dot(face_normal(flat, t), flat.points[t.a].normal), 0.99f);
}

TEST(Flatten, MirroringKeepsTheFrontCounterClockwise) {
  Scene s;
  s.materials = {diffuse("m", 0.5f)};
  s.add_instance(s.add_generated_mesh("sphere", "sphere", ParamSet{{"material", std::string("m")}, {"segments", 8.0}, {"rings", 4.0}}))
      .transform.scale = {-1, 1, 1};
  const FlatScene flat = flatten(s);
  for (const gpu::GpuTriangle& t : flat.triangles) EXPECT_GT(glm::dot(face_normal(flat, t), flat.points[t.a].normal), 0.5f);
}

TEST(Flatten, SceneMaterialsOverrideMeshMaterialsById) {
  Scene s;
  s.materials = {diffuse("paint", 0.25f)};
  auto mesh = std::make_shared<Mesh>(generate("quad", ParamSet{{"material", std::string("paint")}}));
  Material own = diffuse("own", 0.75f);
  mesh->materials.push_back(own);
  mesh->materials[0].albedo = glm::vec3(0.9f);  // the file's idea of 'paint'; the scene's wins
  mesh->points.materials[0] = 1;
  s.meshes.push_back(SceneMesh{"m", MeshFile{"m.numeta", {}}, mesh});
  s.add_instance(0);
  const FlatScene flat = flatten(s);
  EXPECT_THAT(flat.material_ids, ::testing::ElementsAre("paint", "own"));
  EXPECT_EQ(flat.materials[0].albedo, glm::vec3(0.25f));
  EXPECT_EQ(flat.materials[1].albedo, glm::vec3(0.75f));
  EXPECT_EQ(flat.points[0].material, 1u);
  EXPECT_EQ(flat.points[1].material, 0u);
}

TEST(Flatten, LodTablesLinkEachInstancesLevels) {
  Scene s;
  s.materials = {diffuse("ground", 0.3f)};
  const std::size_t terrain = s.add_generated_mesh(
      "terrain", "heightfield", ParamSet{{"size", 50.0}, {"base_cells", 2.0}, {"levels", 3.0}, {"material", std::string("ground")}});
  s.add_instance(terrain);
  s.add_instance(terrain).transform.scale = glm::vec3(2);
  const FlatScene flat = flatten(s);
  ASSERT_EQ(flat.levels.size(), 6u);
  const Mesh& mesh = *s.meshes[terrain].mesh;
  // The second instance's tables follow the first's, offsets shifted, distances scaled by 2.
  EXPECT_EQ(flat.levels[3].first_triangle, mesh.triangle_count());
  EXPECT_FLOAT_EQ(flat.levels[3].geometric_error, 2 * mesh.levels[0].geometric_error);
  // The coarsest level is in its clusters' order (scene/cluster_tree.h): its child ranges, in any
  // order, still tile the next level.
  std::uint32_t first_child = ~0u;
  for (std::uint32_t t = flat.levels[3].first_triangle; t < flat.levels[4].first_triangle; ++t)
    first_child = std::min(first_child, flat.children[t].first);
  EXPECT_EQ(first_child, flat.levels[4].first_triangle);
  EXPECT_EQ(flat.finest_triangles().size(), 2 * mesh.finest().triangles.size());
  EXPECT_EQ(flat.triangles[flat.levels[4].first_triangle].a, flat.instances[1].first_point + mesh.levels[1].triangles[0].v[0]);
}

// Each triangle with children carries its own refinement distance: 16 x the distance of every
// finest point below it from it, or below a triangle of its level sharing a corner with it, at
// most its level's distance (in world space: the scaled instance's are twice as long); on the
// terrain most are shorter than the level's, which is the largest over the level.
TEST(Flatten, EachTriangleRefinesAtItsOwnErrorAndNeighboursErrors) {
  Scene s;
  s.materials = {diffuse("ground", 0.3f)};
  const std::size_t terrain = s.add_generated_mesh(
      "terrain", "heightfield", ParamSet{{"size", 200.0}, {"base_cells", 4.0}, {"levels", 4.0}, {"material", std::string("ground")}});
  s.add_instance(terrain);
  s.add_instance(terrain).transform.scale = glm::vec3(2);
  const FlatScene flat = flatten(s);
  auto position = [&](std::uint32_t p) { return glm::dvec3(flat.points[p].position); };
  std::size_t shorter = 0, with_children = 0;
  for (std::size_t i = 0; i < flat.instances.size(); ++i) {
    const FlatInstance& inst = flat.instances[i];
    for (std::uint32_t l = inst.first_level; l + 1 < inst.first_level + inst.level_count; ++l) {
      const gpu::GpuLodLevel& level = flat.levels[l];
      for (std::uint32_t t = level.first_triangle; t < level.first_triangle + level.triangle_count; ++t) {
        const gpu::GpuChildRange& range = flat.children[t];
        ASSERT_GT(range.count, 0u);
        ++with_children;
        EXPECT_LE(range.distance_threshold, level.distance_threshold);
        if (range.distance_threshold < 0.9f * level.distance_threshold) ++shorter;
        const gpu::GpuTriangle& tri = flat.triangles[t];
        std::vector<std::uint32_t> stack{t};
        while (!stack.empty()) {
          const std::uint32_t u = stack.back();
          stack.pop_back();
          const gpu::GpuChildRange& below = flat.children[u];
          for (std::uint32_t k = 0; k < below.count; ++k) stack.push_back(below.first + k);
          if (below.count > 0) continue;
          const gpu::GpuTriangle& f = flat.triangles[u];
          for (const std::uint32_t v : {f.a, f.b, f.c})
            EXPECT_LE(16 * point_triangle_distance(position(v), position(tri.a), position(tri.b), position(tri.c)),
                      range.distance_threshold * (1 + 1e-5));
        }
      }
    }
  }
  EXPECT_GT(shorter, with_children / 2);
  // The scaled instance's distances are twice the first's, triangle by triangle.
  const std::uint32_t second = flat.levels[flat.instances[1].first_level].first_triangle;
  for (std::uint32_t t = 0; t < second; ++t)
    EXPECT_NEAR(flat.children[second + t].distance_threshold, 2 * flat.children[t].distance_threshold,
                1e-4f * flat.children[t].distance_threshold + 1e-6f);
}

// Moving a sun without flattening again gives its points exactly what flattening at that time
// gives them; the framing camera looks at the middle of the bounds from outside them.
TEST(Flatten, SunPointsAtATimeMatchFlatteningAtThatTime) {
  const Scene s = make_builtin_scene("valley");
  const FlatScene start = flatten(s, 0.0), later = flatten(s, 123.0);
  const FlatInstance& sun = *find_instance(later, "sun");
  const std::vector<gpu::GpuPoint> moved = sun_points(start, s.suns.at(0), 123.0);
  const std::vector<gpu::GpuPoint> expected(later.points.begin() + sun.first_point,
                                            later.points.begin() + sun.first_point + sun.point_count);
  EXPECT_TRUE(test::same_bytes(moved, expected));
  EXPECT_FALSE(test::same_bytes(moved, std::vector<gpu::GpuPoint>(start.points.begin() + sun.first_point,
                                                                   start.points.begin() + sun.first_point + sun.point_count)));
  EXPECT_EQ(find_instance(start, "no such mesh"), nullptr);
  Sun other = s.suns.at(0);
  other.name = "moon";
  EXPECT_THROW(sun_points(start, other, 0.0), SceneError);

  const Camera c = framing_camera(start);
  EXPECT_EQ(c.target, 0.5f * (start.bounds.min + start.bounds.max));
  EXPECT_GT(c.position.z, start.bounds.max.z);
}

TEST(Flatten, RefusesAnInvalidScene) {
  Scene s;
  s.materials = {diffuse("m", 1.0f)};
  EXPECT_THAT([&] { flatten(s); }, ::testing::ThrowsMessage<SceneError>(::testing::HasSubstr("albedo must lie in [0, 1)")));
}

// The coaxial disk (emitter triangles' median shortest edge 0.0245 m) far from the origin: at
// 1e5 m float32 rounds by 0.006 m, a quarter of that edge at 1.03e5 m; at 1e6 m by 0.06 m.
TEST(Flatten, RefusesAnInstanceFloat32CannotResolveWhereItLies) {
  for (const float offset : {0.0f, 1e5f, 1e6f}) {
    Scene s = make_builtin_scene("coaxial_disk");
    for (Node& n : s.nodes) n.transform.translation = glm::vec3(offset);
    if (offset < 1e6f) {
      EXPECT_NO_THROW(flatten(s)) << offset;
    } else {
      EXPECT_THAT([&] { flatten(s); },
                  ::testing::ThrowsMessage<SceneError>(::testing::AllOf(
                      ::testing::HasSubstr("instance 'emitter': its points lie up to 1e+06 m from the origin, where "
                                           "float32 rounds a position by up to 0.06 m"),
                      ::testing::HasSubstr("move the scene nearer the origin"))));
    }
  }
}

TEST(Generators, AreDeterministicAndValid) {
  for (const Generator& g : generators()) {
    const ParamSet params{{"material", std::string("x")}};
    ParamSet small = params;
    if (g.name == "heightfield") small = ParamSet{{"base_cells", 3.0}, {"levels", 3.0}, {"material", std::string("x")}};
    if (g.name == "foliage") small = ParamSet{{"count", 50.0}, {"material", std::string("x")}};
    const Mesh a = generate(g.name, small), b = generate(g.name, small);
    EXPECT_EQ(validate(a), "") << g.name;
    test::expect_same_mesh(a, b);
    EXPECT_GT(a.finest().triangles.size(), 0u) << g.name;
  }
}

TEST(Generators, FrontFacesAgreeWithPointNormals) {
  for (const char* name : {"quad", "disk", "box", "sphere", "heightfield", "clouds"}) {
    ParamSet p{{"material", std::string("x")}};
    if (std::string(name) == "heightfield") p.set("base_cells", 4.0);
    Mesh m = generate(name, p);
    if (std::string(name) == "sphere") m = generate(name, ParamSet{{"material", std::string("x")}, {"inward", true}});
    for (const LodLevel& level : m.levels)
      for (const MeshTriangle& t : level.triangles) {
        const glm::vec3 a = m.points.positions[t.v[0]], b = m.points.positions[t.v[1]], c = m.points.positions[t.v[2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        ASSERT_GT(glm::dot(n, m.points.normals[t.v[0]] + m.points.normals[t.v[1]] + m.points.normals[t.v[2]]), 0.0f) << name;
      }
  }
}

TEST(Generators, TerrainLevelsShareItsPointsAndNestExactly) {
  const Mesh m = generate("heightfield", ParamSet{{"base_cells", 3.0}, {"levels", 4.0}, {"material", std::string("g")}});
  ASSERT_EQ(validate(m), "");
  // Every child lies inside its parent's footprint (x-z), the property the LOD links promise.
  for (std::size_t l = 0; l + 1 < m.levels.size(); ++l)
    for (std::size_t t = 0; t < m.levels[l].triangles.size(); ++t) {
      const MeshTriangle& parent = m.levels[l].triangles[t];
      auto xz = [&](std::uint32_t v) { return glm::dvec2(m.points.positions[v].x, m.points.positions[v].z); };
      const glm::dvec2 a = xz(parent.v[0]), b = xz(parent.v[1]), c = xz(parent.v[2]);
      auto edge = [](glm::dvec2 u, glm::dvec2 v, glm::dvec2 q) { return (v.x - u.x) * (q.y - u.y) - (v.y - u.y) * (q.x - u.x); };
      const double tolerance = 1e-5 * std::abs(edge(a, b, c));  // float positions, relative to the area
      auto inside = [&](glm::dvec2 p) {
        const double e0 = edge(a, b, p), e1 = edge(b, c, p), e2 = edge(c, a, p);
        return (e0 >= -tolerance && e1 >= -tolerance && e2 >= -tolerance) ||
               (e0 <= tolerance && e1 <= tolerance && e2 <= tolerance);
      };
      const ChildRange r = m.levels[l].children[t];
      for (std::uint32_t k = r.first; k < r.first + r.count; ++k)
        for (std::uint32_t v : m.levels[l + 1].triangles[k].v) ASSERT_TRUE(inside(xz(v))) << "level " << l << " triangle " << t;
    }
}

// A quad with levels: every level covers the patch exactly (the same area, the same plane), a
// coarse cell's two triangles hold exactly the four finer triangles each that lie inside them,
// the finest level is the plain patch's triangles (in parent order), and a level's shading
// error is its cell's diagonal times the generator's factor, halving level by level; flattened,
// every coarse triangle refines at that error's distance (its geometric error is 0).
TEST(Generators, QuadLevelsNestExactlyAndRefineByTheirCellSize) {
  const ParamSet params{{"p0", glm::vec3(0, 0, 2)}, {"p1", glm::vec3(2, 0, 2)}, {"p2", glm::vec3(2, 0, 0)},
                        {"p3", glm::vec3(0, 0, 0)}, {"subdivisions", 12.0}, {"levels", 3.0}, {"material", std::string("g")}};
  const Mesh m = generate("quad", params);
  ASSERT_EQ(validate(m), "");
  ASSERT_EQ(m.levels.size(), 3u);
  const Mesh plain = generate("quad", ParamSet{{"p0", glm::vec3(0, 0, 2)}, {"p1", glm::vec3(2, 0, 2)},
                                               {"p2", glm::vec3(2, 0, 0)}, {"p3", glm::vec3(0, 0, 0)},
                                               {"subdivisions", 12.0}, {"material", std::string("g")}});
  ASSERT_EQ(plain.levels.size(), 1u);
  EXPECT_TRUE(test::same_bytes(plain.points.positions, m.points.positions));
  auto sorted = [](std::vector<MeshTriangle> t) {
    std::sort(t.begin(), t.end(), [](const MeshTriangle& a, const MeshTriangle& b) { return a.v < b.v; });
    return t;
  };
  EXPECT_EQ(sorted(plain.levels[0].triangles), sorted(m.finest().triangles));
  auto area = [&](const MeshTriangle& t) {
    const glm::dvec3 a(m.points.positions[t.v[0]]), b(m.points.positions[t.v[1]]), c(m.points.positions[t.v[2]]);
    return 0.5 * glm::cross(b - a, c - a).y;  // > 0: the patch faces +y (counter-clockwise from above)
  };
  for (std::size_t l = 0; l < 3; ++l) {
    const std::size_t cells = std::size_t(12 >> (2 - l));
    EXPECT_EQ(m.levels[l].triangles.size(), 2 * cells * cells) << "level " << l;
    EXPECT_LT(m.levels[l].geometric_error, 1e-6f);  // flat: float rounding only
    double total = 0;
    for (const MeshTriangle& t : m.levels[l].triangles) total += area(t);
    EXPECT_NEAR(total, 4.0, 1e-5) << "level " << l;
    if (l + 1 == 3) break;
    const float diagonal = std::sqrt(8.0f) / float(cells);
    EXPECT_NEAR(m.levels[l].shading_error, 0.5f * diagonal, 1e-6f) << "level " << l;
    EXPECT_FLOAT_EQ(m.levels[l].distance_threshold, distance_threshold_for(m.levels[l].shading_error));
    for (std::size_t t = 0; t < m.levels[l].triangles.size(); ++t) {
      const ChildRange r = m.levels[l].children[t];
      ASSERT_EQ(r.count, 4u);
      double children = 0;
      for (std::uint32_t k = r.first; k < r.first + r.count; ++k) children += area(m.levels[l + 1].triangles[k]);
      EXPECT_NEAR(children, area(m.levels[l].triangles[t]), 1e-6) << "level " << l << " triangle " << t;
    }
  }
  EXPECT_EQ(m.levels.back().shading_error, 0.0f);
  // Flattened, each coarse triangle refines at its level's shading distance.
  Scene s;
  s.materials = {diffuse("g", 0.5f)};
  s.add_instance(s.add_generated_mesh("patch", "quad", params));
  const FlatScene flat = flatten(s);
  for (std::uint32_t l = 0; l < 2; ++l) {
    const gpu::GpuLodLevel& level = flat.levels[l];
    for (std::uint32_t t = level.first_triangle; t < level.first_triangle + level.triangle_count; ++t)
      EXPECT_FLOAT_EQ(flat.children[t].distance_threshold, m.levels[l].distance_threshold);
  }
  // A twisted patch's coarse levels are not exact in shape: they refine by the larger error.
  const Mesh twisted = generate("quad", ParamSet{{"p0", glm::vec3(0, 0, 2)}, {"p1", glm::vec3(2, 0, 2)},
                                                 {"p2", glm::vec3(2, 1, 0)}, {"p3", glm::vec3(0, 0, 0)},
                                                 {"subdivisions", 12.0}, {"levels", 3.0}, {"material", std::string("g")}});
  ASSERT_EQ(validate(twisted), "");
  for (std::size_t l = 0; l < 2; ++l) {
    EXPECT_GT(twisted.levels[l].geometric_error, 1e-3f) << "level " << l;
    EXPECT_EQ(twisted.levels[l].distance_threshold,
              distance_threshold_for(std::max(twisted.levels[l].geometric_error, twisted.levels[l].shading_error)));
  }
  // Levels the subdivisions cannot halve into are refused, saying why.
  ParamSet too_many = params;
  too_many.set("levels", 4.0);
  EXPECT_THAT([&] { generate("quad", too_many); },
              ::testing::ThrowsMessage<ParamError>(::testing::HasSubstr("subdivisions must be divisible by 8; 12 allows at most 3")));
}

// A latitude-longitude sphere with levels: each coarser level halves segments and rings, every
// level is closed and consistently oriented, children lie in their parent's part of the sphere,
// and the measured error shrinks level by level, below a sagitta bound; one level is the plain
// sphere.
TEST(Generators, SphereLevelsNestAndTheirErrorShrinks) {
  const Mesh m = generate("sphere", ParamSet{{"segments", 32.0}, {"rings", 16.0}, {"levels", 4.0}, {"radius", 2.0},
                                             {"material", std::string("g")}});
  ASSERT_EQ(validate(m), "");
  ASSERT_EQ(m.levels.size(), 4u);
  for (std::size_t l = 0; l < 4; ++l) {
    const int segments = 32 >> (3 - l), rings = 16 >> (3 - l);
    EXPECT_EQ(m.levels[l].triangles.size(), std::size_t(2 * segments * (rings - 1))) << "level " << l;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const MeshTriangle& t : m.levels[l].triangles)
      for (int k = 0; k < 3; ++k) ++directed[{t.v[k], t.v[(k + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "level " << l << ": an open edge";
    }
    if (l + 1 < 4) {
      EXPECT_GT(m.levels[l].geometric_error, m.levels[l + 1].geometric_error);
      EXPECT_EQ(m.levels[l].distance_threshold, distance_threshold_for(m.levels[l].geometric_error));
      // A finest point is no farther from a coarse facet than the sagitta of a great-circle arc
      // of twice the level's ring spacing: a loose bound that any measurement must meet.
      EXPECT_LT(m.levels[l].geometric_error, 2.0f * 2.0f * (1.0f - std::cos(3.14159265f / float(rings))));
    }
  }
  EXPECT_EQ(m.levels.back().geometric_error, 0.0f);
  // Children lie in their parent's part of the sphere: no farther (in angle) from the direction
  // of its centroid than its own corners are.
  for (std::size_t l = 0; l + 1 < m.levels.size(); ++l)
    for (std::size_t t = 0; t < m.levels[l].triangles.size(); ++t) {
      const MeshTriangle& parent = m.levels[l].triangles[t];
      glm::dvec3 centre(0.0);
      for (std::uint32_t v : parent.v) centre += glm::normalize(glm::dvec3(m.points.positions[v]));
      centre = glm::normalize(centre);
      double reach = 1.0;  // the smallest cosine of a corner's angle from the centre
      for (std::uint32_t v : parent.v) reach = std::min(reach, glm::dot(centre, glm::normalize(glm::dvec3(m.points.positions[v]))));
      const ChildRange r = m.levels[l].children[t];
      for (std::uint32_t k = r.first; k < r.first + r.count; ++k)
        for (std::uint32_t v : m.levels[l + 1].triangles[k].v)
          EXPECT_GE(glm::dot(centre, glm::normalize(glm::dvec3(m.points.positions[v]))), reach - 1e-6)
              << "level " << l << " triangle " << t;
    }
  const Mesh plain = generate("sphere", ParamSet{{"segments", 32.0}, {"rings", 16.0}, {"material", std::string("g")}});
  ASSERT_EQ(plain.levels.size(), 1u);
  EXPECT_EQ(plain.levels[0].triangles.size(), m.levels.back().triangles.size());
  EXPECT_THROW(generate("sphere", ParamSet{{"segments", 12.0}, {"rings", 6.0}, {"levels", 3.0}, {"material", std::string("g")}}),
               ParamError);
}

// Foliage with levels: every level covers the same card area (what a far view sees of it), each
// stand-in stays within its quadtree cell of what it stands for (the measured error is below the
// cell's diagonal plus a card), the finest level is the cards, and one level is the plain cards.
TEST(Generators, FoliageLevelsKeepTheCardAreaAndStayInTheirCells) {
  const ParamSet params{{"size", 400.0}, {"count", 500.0}, {"margin", 0.0}, {"levels", 4.0}, {"material", std::string("leaves")}};
  const Mesh m = generate("foliage", params);
  ASSERT_EQ(validate(m), "");
  ASSERT_EQ(m.levels.size(), 4u);
  EXPECT_EQ(m.finest().triangles.size(), 1000u);
  auto area_of = [](const Mesh& mesh, const LodLevel& level) {
    double sum = 0;
    for (const MeshTriangle& t : level.triangles) {
      const glm::dvec3 a(mesh.points.positions[t.v[0]]), b(mesh.points.positions[t.v[1]]), c(mesh.points.positions[t.v[2]]);
      sum += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return sum;
  };
  auto area = [&](const LodLevel& level) { return area_of(m, level); };
  const double cards = area(m.finest());
  for (std::size_t l = 0; l + 1 < m.levels.size(); ++l) {
    EXPECT_NEAR(area(m.levels[l]), cards, 1e-4 * cards) << "level " << l;
    EXPECT_LT(m.levels[l].triangles.size(), m.levels[l + 1].triangles.size());
    // Level l's cells: the level above the cards has about one per four cards (500 / 4 -> 8 x 8
    // of 50 m here), each coarser level half as many per side.
    const double cell = 400.0 / double(8 >> (2 - l));
    EXPECT_LT(m.levels[l].geometric_error, cell * std::sqrt(2.0) + 4.0) << "level " << l;
    EXPECT_GT(m.levels[l].geometric_error, m.levels[l + 1].geometric_error);
  }
  const Mesh plain = generate("foliage", ParamSet{{"size", 400.0}, {"count", 500.0}, {"margin", 0.0}, {"material", std::string("leaves")}});
  ASSERT_EQ(plain.levels.size(), 1u);
  EXPECT_EQ(plain.points.size(), 2000u);  // four corners per card, no stand-ins
  EXPECT_NEAR(area_of(plain, plain.levels[0]), cards, 1e-6 * cards);
}

// A stand-in level lights its cards from where its stand-ins (their mean spacing) are
// lighting_angle apart, nearer than its geometry refines; 0 lights them where the geometry refines.
// Flattened, every level's lighting distance is the nearer of the two, scaled like the geometry's.
TEST(Generators, FoliageStandInsLightTheirCardsFromNearerThanTheirGeometryRefines) {
  ParamSet params{{"size", 400.0}, {"count", 500.0}, {"margin", 0.0}, {"levels", 4.0}, {"lighting_angle", 0.5},
                  {"material", std::string("leaves")}};
  const Mesh m = generate("foliage", params);
  ASSERT_EQ(m.levels.size(), 4u);
  for (std::size_t l = 0; l + 1 < m.levels.size(); ++l) {
    const double spacing = 400.0 / std::sqrt(double(m.levels[l].triangles.size()));
    EXPECT_FLOAT_EQ(m.levels[l].lighting_distance, float(spacing / 0.5)) << "level " << l;
    EXPECT_LT(m.levels[l].lighting_distance, 0.5f * m.levels[l].distance_threshold) << "level " << l;
  }
  EXPECT_EQ(m.finest().lighting_distance, 0.0f);
  params.set("lighting_angle", 0.0);
  for (const LodLevel& level : generate("foliage", params).levels) EXPECT_EQ(level.lighting_distance, 0.0f);

  Scene s;
  Material leaves;
  leaves.id = "leaves";
  leaves.kind = MaterialKind::Card;
  s.materials = {leaves, Material{}};
  s.materials[1].id = "ground";
  params.set("lighting_angle", 0.5);
  s.add_instance(s.add_generated_mesh("foliage", "foliage", params),
                 Transform{glm::vec3(0.0f), glm::quat(1, 0, 0, 0), glm::vec3(2.0f)});
  s.add_instance(s.add_generated_mesh("terrain", "heightfield",
                                      ParamSet{{"size", 400.0}, {"levels", 3.0}, {"material", std::string("ground")}}));
  const FlatScene flat = flatten(s);
  const FlatInstance& foliage = *find_instance(flat, "foliage");
  for (std::uint32_t l = 0; l < foliage.level_count; ++l)
    EXPECT_FLOAT_EQ(flat.levels[foliage.first_level + l].lighting_distance, 2.0f * m.levels[l].lighting_distance);
  const FlatInstance& terrain = *find_instance(flat, "terrain");
  for (std::uint32_t l = terrain.first_level; l < terrain.first_level + terrain.level_count; ++l)
    EXPECT_EQ(flat.levels[l].lighting_distance, flat.levels[l].distance_threshold) << "level " << l;
}

TEST(Flatten, RefusesAVolumeTooDenseForTheKernelsOpticalDepth) {
  // A 100 m fog bank at 50 per metre is an optical depth of 5000 across: beyond the kernel's
  // fixed-point sum (NU_MAX_VOLUME_OPTICAL_DEPTH); at 5 per metre (500) it is accepted.
  for (const float extinction : {50.0f, 5.0f}) {
    Scene s;
    Material fog = diffuse("fog", 0.5f);
    fog.kind = MaterialKind::Cloud;
    fog.param = extinction;
    s.materials = {fog};
    s.add_instance(s.add_generated_mesh(
        "bank", "box", ParamSet{{"min", glm::vec3(0)}, {"max", glm::vec3(100, 10, 10)}, {"material", std::string("fog")}}));
    if (extinction > 10.0f)
      EXPECT_THAT([&] { flatten(s); }, ::testing::ThrowsMessage<SceneError>(::testing::HasSubstr(
                                           "material 'fog': extinction 50 per metre across the scene's 100.995 m is an optical depth of 5049.75")));
    else
      EXPECT_NO_THROW(flatten(s));
  }
}

}  // namespace
}  // namespace nusselt::scene
