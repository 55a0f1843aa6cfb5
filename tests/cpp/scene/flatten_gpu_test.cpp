// The GPU half of the flattening round trip: the flat tables of a real scene (the Cornell box
// plus a terrain with LOD levels) are uploaded as SSBOs, read back member by member by a compute
// shader through gpu_layout.h's std430 declarations, and must equal the bytes the flattener
// wrote, on every headless backend.
#include <cstring>

#include <gtest/gtest.h>

#include "engine/gl/buffer.h"
#include "engine/gl/shader_program.h"
#include "tests/cpp/gl_test_context.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/flatten.h"

namespace nusselt {
namespace {

class FlattenOnGpu : public test::HeadlessBackends {};

template <class T>
std::vector<std::uint32_t> words_of(const std::vector<T>& items) {
  std::vector<std::uint32_t> words(items.size() * sizeof(T) / 4);
  std::memcpy(words.data(), items.data(), words.size() * 4);
  return words;
}

TEST_P(FlattenOnGpu, DriverReadsExactlyTheFlattenedBytes) {
  scene::Scene s = scene::make_builtin_scene("cornell");
  scene::Material ground;
  ground.id = "ground";
  ground.kind = scene::MaterialKind::Cloud;
  ground.albedo = glm::vec3(0.3f);
  ground.param = 0.25f;
  s.materials.push_back(ground);
  s.add_instance(s.add_generated_mesh("terrain", "heightfield",
                                      scene::ParamSet{{"size", 10.0}, {"base_cells", 3.0}, {"levels", 3.0},
                                                      {"material", std::string("ground")}}));
  const scene::FlatScene flat = scene::flatten(s);
  ASSERT_GT(flat.levels.size(), flat.instances.size());  // the terrain brought LOD levels

  const gl::Buffer points = gl::Buffer::from(flat.points), triangles = gl::Buffer::from(flat.triangles),
                   children = gl::Buffer::from(flat.children), levels = gl::Buffer::from(flat.levels),
                   materials = gl::Buffer::from(flat.materials);
  gl::Buffer point_words(flat.points.size() * 32), triangle_words(flat.triangles.size() * 16),
      child_words(flat.children.size() * sizeof(gpu::GpuChildRange)),
      level_words(flat.levels.size() * sizeof(gpu::GpuLodLevel)), material_words(flat.materials.size() * 32);
  const gl::Buffer* bound[] = {&points, &triangles, &children, &levels, &materials,
                               &point_words, &triangle_words, &child_words, &level_words, &material_words};
  for (GLuint i = 0; i < 10; ++i) bound[i]->bind_storage(i);

  gl::ShaderProgram probe = gl::ShaderProgram::compute("selftest/flat_scene_probe.comp");
  probe.use();
  glUniform4ui(glGetUniformLocation(probe.id(), "u_counts"), GLuint(flat.points.size()), GLuint(flat.triangles.size()),
               GLuint(flat.levels.size()), GLuint(flat.materials.size()));
  const std::size_t most = std::max({flat.points.size(), flat.triangles.size(), flat.levels.size(), flat.materials.size()});
  glDispatchCompute(GLuint((most + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);

  EXPECT_EQ(point_words.read_all<std::uint32_t>(), words_of(flat.points));
  EXPECT_EQ(triangle_words.read_all<std::uint32_t>(), words_of(flat.triangles));
  EXPECT_EQ(child_words.read_all<std::uint32_t>(), words_of(flat.children));
  EXPECT_EQ(level_words.read_all<std::uint32_t>(), words_of(flat.levels));
  EXPECT_EQ(material_words.read_all<std::uint32_t>(), words_of(flat.materials));
}

NUSSELT_INSTANTIATE_HEADLESS(FlattenOnGpu);

}  // namespace
}  // namespace nusselt
