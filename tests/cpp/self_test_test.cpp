// The compute self-test (exact reduction, std430 layouts checked against the driver) passes on
// every headless backend, and the GPU timer measures the dispatch.
#include <gtest/gtest.h>

#include "engine/gl/self_test.h"
#include "tests/cpp/gl_test_context.h"

namespace nusselt {
namespace {

class SelfTest : public test::HeadlessBackends {};

TEST_P(SelfTest, ReductionIsExactAndLayoutsMatchTheDriver) {
  gl::SelfTestReport report = gl::run_self_test(100003);  // not a multiple of the group size
  for (const auto& line : report.lines) EXPECT_EQ(line.rfind("ok", 0), 0u) << line;
  EXPECT_TRUE(report.passed);
  EXPECT_EQ(report.lines.size(), 15u);  // reduce + fourteen structs
  EXPECT_GT(report.reduce_gpu_ms, 0.0);
  EXPECT_LT(report.reduce_gpu_ms, 60'000.0);
}

NUSSELT_INSTANTIATE_HEADLESS(SelfTest);

}  // namespace
}  // namespace nusselt
