// Test helper: a debug GL context (every GL error throws) of a chosen backend, made current.
#pragma once
#include <memory>
#include <ostream>

#include <gtest/gtest.h>

#include "engine/gl/context.h"

namespace nusselt::gl {
// How gtest prints a backend parameter (test names and ctest's listing).
inline void PrintTo(Backend backend, std::ostream* os) { *os << backend_name(backend); }
}  // namespace nusselt::gl

namespace nusselt::test {

inline std::unique_ptr<gl::Context> debug_context(gl::Backend backend) {
  gl::ContextOptions options;
  options.debug = true;
  return gl::create_context(backend, options);
}

// Parameterized over the headless backends; the GLFW window is covered by window.* ctest
// entries run under Xvfb.
class HeadlessBackends : public ::testing::TestWithParam<gl::Backend> {
 protected:
  void SetUp() override { context_ = debug_context(GetParam()); }
  std::unique_ptr<gl::Context> context_;
};

inline std::string backend_param_name(const ::testing::TestParamInfo<gl::Backend>& info) {
  return std::string(gl::backend_name(info.param));
}

}  // namespace nusselt::test

#define NUSSELT_INSTANTIATE_HEADLESS(suite)                                                          \
  INSTANTIATE_TEST_SUITE_P(Headless, suite, ::testing::Values(nusselt::gl::Backend::Egl, nusselt::gl::Backend::OsMesa), \
                           nusselt::test::backend_param_name)
