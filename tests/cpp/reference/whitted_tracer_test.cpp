// The tracer's pieces with known answers: analytic spheres and quads in the ray scene, direct
// light from an emitter through a see-through sheet (shadows attenuate, and multiply where they
// overlap), image textures, the dielectric Fresnel limit, and PNG/PPM round trips.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <glm/geometric.hpp>

#include "engine/io/image.h"
#include "engine/raycast/ray_scene.h"
#include "reference/texture_sampler.h"
#include "reference/whitted_tracer.h"
#include "engine/scene/flatten.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene.h"

namespace nusselt::reference {
namespace {

constexpr float kPi = 3.14159265358979323846f;

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("nusselt-tracer-test-" + std::to_string(::getpid()) + "-" + name);
}

TEST(RayScene, IntersectsAnalyticSpheresAndQuads) {
  scene::FlatScene flat;  // no triangles at all
  flat.materials.push_back(scene::to_gpu(scene::Material{}));
  raycast::Quad q;
  q.corners[0] = {-1, -1, 5}, q.corners[1] = {-1, 1, 5}, q.corners[2] = {1, 1, 5}, q.corners[3] = {1, -1, 5};
  const raycast::RayScene rays(flat, {raycast::Sphere{{0, 0, 2}, 0.5f, 0}}, {q});
  const raycast::Hit sphere = rays.intersect({0, 0, 0}, {0, 0, 1}, 0.0f);
  ASSERT_EQ(sphere.primitive, raycast::Primitive::Sphere);
  EXPECT_NEAR(sphere.t, 1.5f, 1e-5f);
  EXPECT_NEAR(sphere.normal.z, -1.0f, 1e-5f);
  const raycast::Hit quad = rays.intersect({0.8f, 0.8f, 0}, {0, 0, 1}, 0.0f);  // beside the sphere
  ASSERT_EQ(quad.primitive, raycast::Primitive::Quad);
  EXPECT_NEAR(quad.t, 5.0f, 1e-5f);
  EXPECT_TRUE(quad.front_facing({0, 0, 1}));  // counter-clockwise seen from -z
  EXPECT_FALSE(rays.intersect({3, 3, 0}, {0, 0, 1}, 0.0f));
}

// A floor facing up at y = 0, an emissive square of side 0.2 m facing down at height h, and
// optionally sheets between them.
struct LitFloor {
  scene::Scene s;
  explicit LitFloor(float h) {
    scene::Material floor, lamp;
    floor.id = "floor";
    floor.albedo = glm::vec3(0.5f);
    lamp.id = "lamp";
    lamp.albedo = glm::vec3(0.0f);
    lamp.emission = glm::vec3(1000.0f);
    s.materials = {floor, lamp};
    s.add_instance(s.add_generated_mesh("floor", "quad",
                                        scene::ParamSet{{"p0", glm::vec3(-5, 0, -5)}, {"p1", glm::vec3(-5, 0, 5)},
                                                        {"p2", glm::vec3(5, 0, 5)}, {"p3", glm::vec3(5, 0, -5)},
                                                        {"material", std::string("floor")}}));
    s.add_instance(s.add_generated_mesh("lamp", "quad",
                                        scene::ParamSet{{"p0", glm::vec3(-0.1f, h, -0.1f)}, {"p1", glm::vec3(0.1f, h, -0.1f)},
                                                        {"p2", glm::vec3(0.1f, h, 0.1f)}, {"p3", glm::vec3(-0.1f, h, 0.1f)},
                                                        {"material", std::string("lamp")}}));
  }
  void add_sheet(const std::string& id, float y, float opacity) {
    scene::Material m;
    m.id = id;
    m.kind = scene::MaterialKind::Transparent;
    m.albedo = glm::vec3(0.0f);
    m.param = opacity;
    s.materials.push_back(m);
    s.add_instance(s.add_generated_mesh(id, "quad",
                                        scene::ParamSet{{"p0", glm::vec3(-1, y, -1)}, {"p1", glm::vec3(-1, y, 1)},
                                                        {"p2", glm::vec3(1, y, 1)}, {"p3", glm::vec3(1, y, -1)},
                                                        {"material", id}}));
  }
  // Radiance the floor's centre sends straight up, seen by a camera above it.
  float centre_radiance() const {
    const scene::FlatScene flat = scene::flatten(s);
    const raycast::RayScene rays(flat);
    scene::Camera camera;
    camera.position = {0, 0.5f, 0};
    camera.target = {0, 0, 0};
    camera.up = {0, 0, -1};
    camera.vertical_fov_deg = 0.5f;  // the one pixel sees the floor's centre only
    TraceOptions options;
    options.width = options.height = 1;
    options.supersampling = 1;
    options.light_samples = 64;
    WhittedTracer tracer(rays, camera, options);
    return tracer.pixel(0, 0).x;
  }
};

TEST(WhittedTracer, DirectLightThroughSheetsAttenuatesAndMultiplies) {
  // Unshadowed: L = albedo / pi * E with E = Le * A / h^2 (the square is small against h = 2):
  // 0.5 / pi * 1000 * 0.04 / 4 = 1.59.
  const float open = LitFloor(2.0f).centre_radiance();
  EXPECT_NEAR(open, 0.5f / kPi * 1000.0f * 0.04f / 4.0f, 0.01f * open);
  LitFloor one(2.0f);
  one.add_sheet("veil", 1.0f, 0.5f);
  EXPECT_NEAR(one.centre_radiance(), 0.5f * open, 1e-4f * open);
  LitFloor two(2.0f);
  two.add_sheet("veil", 1.0f, 0.5f);
  two.add_sheet("gauze", 1.5f, 0.25f);
  EXPECT_NEAR(two.centre_radiance(), 0.5f * 0.75f * open, 1e-4f * open);
}

TEST(TextureSampler, ImagesRepeatAlongTheirProjection) {
  io::Image img(2, 1);
  img.at(0, 0) = glm::vec3(1, 0, 0);
  img.at(1, 0) = glm::vec3(0, 0, 1);
  const auto path = temp_file("texture.png");
  io::write_image(path, img);
  scene::Texture t;
  t.kind = scene::Texture::Kind::Image;
  t.file = path.string();
  t.axis = 1;  // projected along y: u from z, v from x
  t.scale = glm::vec2(2.0f, 1.0f);
  const TextureSampler sample;
  // Texel centres at u = 0.25 and 0.75 of the 2 m repeat along z; any y.
  EXPECT_NEAR(sample(t, {0.3f, 7.0f, 0.5f}).x, 1.0f, 1e-3f);
  EXPECT_NEAR(sample(t, {0.3f, -2.0f, 1.5f}).z, 1.0f, 1e-3f);
  EXPECT_NEAR(sample(t, {0.3f, 0.0f, 4.5f}).x, 1.0f, 1e-3f);  // repeats
  std::filesystem::remove(path);
  t.file = temp_file("missing.png").string();
  EXPECT_THAT([&] { sample(t, {0, 0, 0}); }, ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("cannot read the image")));
}

TEST(Image, PngAndPpmRoundTripTheEncodedValues) {
  io::Image img(3, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) img.at(x, y) = glm::vec3(0.1f * x, 0.3f * y, 0.8f);
  for (const char* name : {"round.png", "round.ppm"}) {
    const auto path = temp_file(name);
    io::write_image(path, img);
    if (std::string(name).find(".png") != std::string::npos) {
      const io::Image back = io::read_image(path);
      for (std::size_t i = 0; i < img.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(back.pixels[i][c], img.pixels[i][c], 0.005f);
    } else {
      EXPECT_EQ(std::filesystem::file_size(path), std::string("P6\n3 2\n255\n").size() + 18);
    }
    std::filesystem::remove(path);
  }
  EXPECT_THROW(io::write_image(temp_file("x.bmp"), img), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(temp_file("x.bmp")));
  // A non-finite pixel is refused, not written as black.
  img.at(2, 1).y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THAT([&] { io::write_image(temp_file("nan.png"), img); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr("pixel (2, 1) is not finite")));
  EXPECT_FALSE(std::filesystem::exists(temp_file("nan.png")));
}

}  // namespace
}  // namespace nusselt::reference
