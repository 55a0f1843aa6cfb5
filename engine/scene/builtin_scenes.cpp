// The built-in scenes.
#include "engine/scene/builtin_scenes.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "engine/scene/scene_error.h"

namespace nusselt::scene {
namespace {

Material diffuse(const std::string& id, const glm::vec3& albedo, const glm::vec3& emission = glm::vec3(0)) {
  Material m;
  m.id = id;
  m.albedo = albedo;
  m.emission = emission;
  return m;
}

// A quad's corners in the order that makes its front face `towards` (a point in front of it).
ParamSet quad_facing(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, const glm::vec3& towards, int subdivisions,
                     const std::string& material, int levels = 1) {
  const glm::vec3 normal = glm::cross(p2 - p0, p3 - p1);
  if (glm::dot(normal, towards - 0.25f * (p0 + p1 + p2 + p3)) < 0) std::swap(p1, p3);
  return ParamSet{{"p0", p0}, {"p1", p1}, {"p2", p2}, {"p3", p3},
                  {"subdivisions", double(subdivisions)}, {"levels", double(levels)}, {"material", material}};
}

// ---- Cornell box ----------------------------------------------------------------------------
// The geometry published by the Cornell Program of Computer Graphics ("Cornell Box Data"), in
// millimetres there and metres here. The reflectances are the usual RGB reductions of the
// measured spectra; the light's radiance is the usual (17, 12, 4).
Scene make_cornell() {
  Scene s;
  s.name = "cornell";
  s.materials = {diffuse("white", {0.725f, 0.71f, 0.68f}), diffuse("red", {0.63f, 0.065f, 0.05f}),
                 diffuse("green", {0.14f, 0.45f, 0.091f}), diffuse("light", {0.78f, 0.78f, 0.78f}, {17.0f, 12.0f, 4.0f})};
  auto mm = [](float x, float y, float z) { return glm::vec3(x, y, z) * 0.001f; };
  const glm::vec3 inside = mm(278, 274, 280);
  struct Face {
    const char* name;
    glm::vec3 p[4];
    const char* material;
    int subdivisions;
  };
  const Face room[] = {
      {"floor", {mm(552.8f, 0, 0), mm(0, 0, 0), mm(0, 0, 559.2f), mm(549.6f, 0, 559.2f)}, "white", 16},
      {"ceiling", {mm(556, 548.8f, 0), mm(556, 548.8f, 559.2f), mm(0, 548.8f, 559.2f), mm(0, 548.8f, 0)}, "white", 16},
      {"back_wall", {mm(549.6f, 0, 559.2f), mm(0, 0, 559.2f), mm(0, 548.8f, 559.2f), mm(556, 548.8f, 559.2f)}, "white", 16},
      {"right_wall", {mm(0, 0, 559.2f), mm(0, 0, 0), mm(0, 548.8f, 0), mm(0, 548.8f, 559.2f)}, "green", 16},
      {"left_wall", {mm(552.8f, 0, 0), mm(549.6f, 0, 559.2f), mm(556, 548.8f, 559.2f), mm(556, 548.8f, 0)}, "red", 16},
      // 0.5 mm below the ceiling, so that it never shares a depth with it.
      {"light", {mm(343, 548.3f, 227), mm(343, 548.3f, 332), mm(213, 548.3f, 332), mm(213, 548.3f, 227)}, "light", 4},
  };
  // The walls and blocks have coarser levels (their cells halved down to one per face, exact in
  // shape, coarser in lighting: see make_quad); the light keeps its 4 x 4 cells, because the kernel
  // resolves an emitter's partial occlusion per triangle: with the light coarse, B = 0 at R = 32
  // was 4.6 % off instead of 3.35 % (BENCHMARKS.md).
  for (const Face& f : room) {
    const bool light = std::string_view(f.name) == "light";
    s.add_instance(s.add_generated_mesh(f.name, "quad", quad_facing(f.p[0], f.p[1], f.p[2], f.p[3],
                                                                    light ? mm(278, 0, 280) : inside,
                                                                    f.subdivisions, f.material, light ? 1 : 5)));
  }
  struct Block {
    const char* name;
    float top;
    glm::vec3 corners[4];  // of the footprint, in order around it
  };
  const Block blocks[] = {
      {"short_block", 165, {mm(130, 0, 65), mm(82, 0, 225), mm(240, 0, 272), mm(290, 0, 114)}},
      {"tall_block", 330, {mm(423, 0, 247), mm(265, 0, 296), mm(314, 0, 456), mm(472, 0, 406)}},
  };
  for (const Block& b : blocks) {
    const glm::vec3 up(0, b.top * 0.001f, 0);
    glm::vec3 centre(0);
    for (const glm::vec3& c : b.corners) centre += 0.25f * c;
    centre += 0.5f * up;
    const std::string base(b.name);
    s.add_instance(s.add_generated_mesh(base + "_top", "quad",
                                        quad_facing(b.corners[0] + up, b.corners[1] + up, b.corners[2] + up,
                                                    b.corners[3] + up, centre + up, 4, "white", 3)));
    for (int k = 0; k < 4; ++k) {
      const glm::vec3 a = b.corners[k], c = b.corners[(k + 1) % 4];
      const glm::vec3 face_centre = 0.5f * (a + c) + 0.5f * up;
      const glm::vec3 outside = face_centre + (face_centre - centre);
      s.add_instance(s.add_generated_mesh(fmt::format("{}_side{}", base, k), "quad",
                                          quad_facing(a, c, c + up, a + up, outside, 4, "white", 3)));
    }
  }
  s.cameras.push_back(Camera{"front", mm(278, 273, -800), mm(278, 273, 0), {0, 1, 0}, 39.3f});
  return s;
}

// ---- Analytic cases -------------------------------------------------------------------------
// Receiver: a 4 m x 4 m floor at y = 0 facing up, its centre point at the origin.
std::size_t add_receiver(Scene& s) {
  return s.add_generated_mesh("receiver", "quad",
                              ParamSet{{"p0", glm::vec3(-2, 0, 2)}, {"p1", glm::vec3(2, 0, 2)},
                                       {"p2", glm::vec3(2, 0, -2)}, {"p3", glm::vec3(-2, 0, -2)},
                                       {"subdivisions", 8.0}, {"material", std::string("receiver")}});
}

Scene make_coaxial_disk() {
  Scene s;
  s.name = "coaxial_disk";
  s.materials = {diffuse("receiver", glm::vec3(0)), diffuse("emitter", glm::vec3(0), glm::vec3(1))};
  s.add_instance(add_receiver(s));
  s.add_instance(s.add_generated_mesh("emitter", "disk",
                                      ParamSet{{"centre", glm::vec3(0, 1, 0)}, {"normal", glm::vec3(0, -1, 0)},
                                               {"radius", 1.0}, {"segments", 128.0}, {"rings", 4.0},
                                               {"material", std::string("emitter")}}));
  return s;
}

Scene make_half_occluded_disk() {
  Scene s = make_coaxial_disk();
  s.name = "half_occluded_disk";
  s.materials.push_back(diffuse("blocker", glm::vec3(0)));
  // At half the disk's height, covering x < 0: from the receiver's centre it hides exactly half
  // of the disk (the plane x = 0 contains the view point and the disk's axis).
  s.add_instance(s.add_generated_mesh("blocker", "quad",
                                      ParamSet{{"p0", glm::vec3(-0.6f, 0.5f, -0.6f)}, {"p1", glm::vec3(0, 0.5f, -0.6f)},
                                               {"p2", glm::vec3(0, 0.5f, 0.6f)}, {"p3", glm::vec3(-0.6f, 0.5f, 0.6f)},
                                               {"subdivisions", 2.0}, {"material", std::string("blocker")}}));
  return s;
}

Scene make_furnace() {
  Scene s;
  s.name = "furnace";
  s.materials = {diffuse("furnace", glm::vec3(0.5f), glm::vec3(1))};
  s.add_instance(s.add_generated_mesh("enclosure", "box",
                                      ParamSet{{"min", glm::vec3(-1)}, {"max", glm::vec3(1)}, {"subdivisions", 6.0},
                                               {"inward", true}, {"material", std::string("furnace")}}));
  return s;
}

// ---- Valley ---------------------------------------------------------------------------------
Scene make_valley() {
  Scene s;
  s.name = "valley";
  Material leaves = diffuse("leaves", {0.18f, 0.35f, 0.08f});
  leaves.kind = MaterialKind::Card;
  leaves.param = 0.4f;
  Material cloud = diffuse("cloud", {0.9f, 0.9f, 0.9f});
  cloud.kind = MaterialKind::Cloud;
  cloud.param = 0.02f;
  Material air = diffuse("atmosphere", {0.35f, 0.55f, 0.9f});
  air.kind = MaterialKind::Atmosphere;
  air.param = 1e-5f;
  s.materials = {diffuse("ground", {0.3f, 0.27f, 0.2f}), leaves, cloud, air};
  const ParamSet terrain{{"size", 2000.0}, {"amplitude", 120.0}, {"valley_depth", 150.0}, {"seed", 1.0}};
  ParamSet ground = terrain;
  // 6 * 2^6 = 384 cells per side: 294,912 triangles at the finest level, 72 at the coarsest, so
  // that a view's cut follows its distance instead of starting from thousands of roots.
  ground.set("base_cells", 6.0);
  ground.set("levels", 7.0);
  ground.set("material", std::string("ground"));
  s.add_instance(s.add_generated_mesh("terrain", "heightfield", ground));
  ParamSet foliage = terrain;
  foliage.set("count", 3000.0);
  foliage.set("levels", 5.0);  // 3,000 cards (6,000 triangles), then 750, 188, 47 and 12 stand-ins
  foliage.set("material", std::string("leaves"));
  s.add_instance(s.add_generated_mesh("foliage", "foliage", foliage));
  s.add_instance(s.add_generated_mesh(
      "clouds", "clouds",
      ParamSet{{"count", 6.0}, {"altitude", 450.0}, {"levels", 3.0}, {"material", std::string("cloud")}}));
  s.add_instance(s.add_generated_mesh("atmosphere", "sphere",
                                      ParamSet{{"radius", 3000.0}, {"segments", 48.0}, {"rings", 24.0}, {"levels", 4.0},
                                               {"material", std::string("atmosphere")}}));
  Sun sun;
  sun.name = "sun";
  sun.direction = glm::normalize(glm::vec3(1, 0.25f, 0));  // morning, low in the east
  sun.axis = glm::normalize(glm::vec3(0, 0.5f, -1));      // rises in +x, culminates, sets in -x
  sun.period_s = 600;
  // A seventh of a pixel at R = 32, so its light is its (area-preserving) polytope's projected
  // area: 12 segments keep that within -2.3 % .. +1.3 % of the sphere's in every direction (24
  // gave -2.0 % .. -1.1 % before suns kept their area), and a view draws about 78 of its 120
  // triangles where it drew 289 of 528.
  sun.segments = 12;
  s.suns.push_back(sun);
  s.cameras.push_back(Camera{"walker", {-600, 60, 0}, {0, 0, 0}, {0, 1, 0}, 60});
  return s;
}

// The valley under two suns of different colours on different orbits (seed 000: an atmosphere
// "dynamically lit with multiple suns of different colors"): a pale blue-white sun on the
// valley's orbit and a larger, dimmer ember-red one on a tilted, faster orbit, both up at time 0.
Scene make_valley_two_suns() {
  Scene s = make_valley();
  s.name = "valley_two_suns";
  Sun& azure = s.suns.at(0);
  azure.name = "azure";
  azure.radiance = {1.2e7f, 1.4e7f, 1.8e7f};
  Sun ember;
  ember.name = "ember";
  ember.direction = glm::normalize(glm::vec3(-1, 0.5f, 0.3f));  // up in the west-north-west at time 0
  ember.axis = glm::normalize(glm::vec3(0.3f, 0.4f, 1));
  ember.period_s = 450;
  ember.angular_diameter_deg = 0.8;
  ember.radiance = {6.0e6f, 2.2e6f, 0.8e6f};
  ember.segments = 12;  // as the valley's sun: a fraction of a pixel, its polytope's area kept
  s.suns.push_back(ember);
  return s;
}

}  // namespace

const std::vector<BuiltinScene>& builtin_scenes() {
  static const std::vector<BuiltinScene> all{
      {"cornell", "the Cornell box (published geometry, white/red/green walls, ceiling light)", make_cornell},
      {"coaxial_disk", "unit disk of radiance 1 at height 1 over a receiver: E(centre) = pi/2", make_coaxial_disk},
      {"half_occluded_disk", "the coaxial disk, half hidden by a black blocker: E(centre) = pi/4",
       make_half_occluded_disk},
      {"furnace", "closed box, emission 1 and albedo 0.5 everywhere: E_B = pi(1 + 0.5 + ... + 0.5^B)", make_furnace},
      {"valley", "procedural landscape, foliage cards, clouds, atmosphere shell, orbiting sun", make_valley},
      {"valley_two_suns", "the valley under a blue-white and an ember-red sun on different orbits",
       make_valley_two_suns},
  };
  return all;
}

Scene make_builtin_scene(std::string_view name) {
  for (const BuiltinScene& b : builtin_scenes())
    if (b.name == name) return b.make();
  std::string known;
  for (const BuiltinScene& b : builtin_scenes()) known += (known.empty() ? "" : ", ") + std::string(b.name);
  throw SceneError(fmt::format("no built-in scene named '{}' (known: {})", name, known));
}

}  // namespace nusselt::scene
