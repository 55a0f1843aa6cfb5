// Buffer textures (gl::BufferTexture): a view of a buffer as texels, refused with a clear error
// where the buffer is not whole texels or the view is bound as an image before it exists. What the
// kernel reads through them is checked bit for bit by Solver.TexelTablesGiveTheBitsOfStorageBuffers.
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/gl/buffer_texture.h"
#include "tests/cpp/gl_test_context.h"

namespace nusselt {
namespace {

using ::testing::HasSubstr;

class BufferTextures : public test::HeadlessBackends {};

TEST_P(BufferTextures, AViewOfWholeTexelsBindsAndLeavesTheFirstUnitActive) {
  const gl::Buffer table(64);
  gl::BufferTexture view;
  view.bind(3, table, GL_RGBA32F, 16);
  EXPECT_NE(view.id(), 0u);
  GLint active = 0, bound = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  EXPECT_EQ(active, GL_TEXTURE0);
  glActiveTexture(GL_TEXTURE3);
  glGetIntegerv(GL_TEXTURE_BINDING_BUFFER, &bound);
  glActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(GLuint(bound), view.id());
  view.bind_image(0, GL_RGBA32F, GL_READ_WRITE);
}

TEST_P(BufferTextures, PartTexelsAndAnImageBeforeAViewAreRefused) {
  const gl::Buffer table(20);
  gl::BufferTexture view;
  try {
    view.bind(0, table, GL_RGBA32F, 16);
    FAIL() << "a 20-byte buffer was viewed as 16-byte texels";
  } catch (const std::length_error& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("20 bytes"));
  }
  EXPECT_EQ(view.id(), 0u);
  EXPECT_THROW(view.bind_image(0, GL_RGBA32F, GL_READ_WRITE), std::logic_error);
}

NUSSELT_INSTANTIATE_HEADLESS(BufferTextures);

}  // namespace
}  // namespace nusselt
