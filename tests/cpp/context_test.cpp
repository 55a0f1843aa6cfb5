// Contexts: every headless backend gives GL 4.3+ core with the compute limits Nusselt relies
// on, GL errors become exceptions naming the GL call, and backends can alternate in a process.
#include <cstdlib>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/gl/gl.h"
#include "engine/gl/gl_error.h"
#include "engine/gl/renderer_kind.h"
#include "tests/cpp/gl_test_context.h"
#include "shaders/gpu_layout.h"

namespace nusselt {
namespace {

using test::HeadlessBackends;

TEST_P(HeadlessBackends, GivesCoreProfileOf43OrLater) {
  gl::ContextInfo info = context_->info();
  EXPECT_TRUE(info.major > 4 || (info.major == 4 && info.minor >= 3)) << info.version;
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_FALSE(info.renderer.empty());
}

// The kernel packs several views into a workgroup on a CPU rasterizer and one on a GPU
// (gi::KernelConfig::views_per_group): the renderer strings of real drivers.
TEST(RendererKind, TellsCpuRasterizersFromGpus) {
  EXPECT_TRUE(gl::is_cpu_renderer("llvmpipe (LLVM 14.0.6, 256 bits)"));
  EXPECT_TRUE(gl::is_cpu_renderer("softpipe"));
  EXPECT_TRUE(gl::is_cpu_renderer("ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), "
                                  "SwiftShader driver)"));
  EXPECT_FALSE(gl::is_cpu_renderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_FALSE(gl::is_cpu_renderer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.7, DRM 3.54, 6.5.0)"));
  EXPECT_FALSE(gl::is_cpu_renderer("Mesa Intel(R) UHD Graphics 630 (CFL GT2)"));
  EXPECT_FALSE(gl::is_cpu_renderer(""));
}

TEST_P(HeadlessBackends, SaysWhetherItsRendererIsACpu) {
  EXPECT_EQ(gl::current_renderer_is_cpu(), gl::is_cpu_renderer(context_->info().renderer));
}

TEST_P(HeadlessBackends, OffersTheComputeLimitsTheKernelAssumes) {
  gl::ContextInfo info = context_->info();
  EXPECT_GE(info.max_compute_shared_memory, static_cast<int>(NU_SHARED_MEMORY_BYTES));
  EXPECT_GE(info.max_compute_invocations, 128);
  EXPECT_GE(info.max_ssbo_size, 1 << 27);
}

TEST_P(HeadlessBackends, GlErrorBecomesExceptionNamingTheCall) {
  try {
    glBindBuffer(GL_TEXTURE_2D, 0);  // not a buffer target: GL_INVALID_ENUM
    FAIL() << "no exception for an invalid enum";
  } catch (const gl::GlError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("glBindBuffer"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("GL_INVALID_ENUM"));
  }
  // The error was consumed: the next valid call does not throw.
  EXPECT_NO_THROW(glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0));
}

TEST_P(HeadlessBackends, InvalidValueCarriesTheDriverMessage) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
  try {
    glBufferData(GL_SHADER_STORAGE_BUFFER, -1, nullptr, GL_STATIC_DRAW);
    FAIL() << "no exception for a negative size";
  } catch (const gl::GlError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("glBufferData failed: "));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("GL_INVALID_VALUE"));
    EXPECT_THAT(e.what(), ::testing::Not(::testing::HasSubstr("no driver message")));
  }
  glDeleteBuffers(1, &buffer);
}

TEST(Contexts, BackendsAlternateInOneProcess) {
  auto egl = test::debug_context(gl::Backend::Egl);
  auto osmesa = test::debug_context(gl::Backend::OsMesa);
  for (int round = 0; round < 3; ++round) {
    egl->make_current();
    EXPECT_NO_THROW(glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0));
    osmesa->make_current();
    EXPECT_NO_THROW(glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0));
  }
}

TEST(Contexts, BackendNamesRoundTripAndUnknownNamesAreRejected) {
  for (gl::Backend b : gl::all_backends()) EXPECT_EQ(gl::parse_backend(gl::backend_name(b)), b);
  EXPECT_THROW(gl::parse_backend("vulkan"), std::invalid_argument);
}

TEST(Contexts, GlfwWithoutDisplayFailsWithAReason) {
  // Hide any display for this test only; window.* ctest entries cover GLFW with one.
  std::string saved = std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "";
  unsetenv("DISPLAY");
  struct Restore {
    std::string value;
    ~Restore() {
      if (!value.empty()) setenv("DISPLAY", value.c_str(), 1);
    }
  } restore{saved};
  try {
    gl::create_context(gl::Backend::Glfw);
    FAIL() << "GLFW made a window without a display";
  } catch (const gl::ContextError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("glfw"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("DISPLAY"));
  }
}

NUSSELT_INSTANTIATE_HEADLESS(HeadlessBackends);

}  // namespace
}  // namespace nusselt
