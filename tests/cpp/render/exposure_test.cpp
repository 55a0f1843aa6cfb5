// The key-value exposure against its closed form: key / geometric mean of the lit pixels'
// luminance; unlit, NaN and negative pixels leave it alone; a hot pixel counts as the cap.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "engine/render/exposure.h"
#include "shaders/gpu_layout.h"

namespace nusselt::render {
namespace {

io::Image grey_image(const std::vector<float>& luminances) {
  io::Image image(int(luminances.size()), 1);
  for (std::size_t i = 0; i < luminances.size(); ++i) image.pixels[i] = glm::vec3(luminances[i]);
  return image;
}

TEST(KeyExposure, MapsTheGeometricMeanToTheKey) {
  // Grey pixels have luminance equal to their value: the weights sum to 1.
  EXPECT_FLOAT_EQ(gpu::nu_luminance(glm::vec3(3.0f)), 3.0f);
  EXPECT_FLOAT_EQ(*key_exposure(log_luminance(grey_image({2.0f, 2.0f})), 0.18f), 0.09f);
  EXPECT_FLOAT_EQ(*key_exposure(log_luminance(grey_image({0.5f, 8.0f})), 0.18f), 0.09f) << "sqrt(0.5 x 8) = 2";
  EXPECT_FLOAT_EQ(*key_exposure(log_luminance(grey_image({0.5f, 8.0f})), 0.1f), 0.05f) << "linear in the key";
}

TEST(KeyExposure, LeavesOutPixelsThatSeeNoLight) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float lit = *key_exposure(log_luminance(grey_image({0.5f, 8.0f})), kTraceKey);
  EXPECT_EQ(*key_exposure(log_luminance(grey_image({0.5f, 0.0f, 0.0f, nan, -1.0f, 8.0f})), kTraceKey), lit);
  EXPECT_FALSE(key_exposure(log_luminance(grey_image({0.0f, 0.0f})), kTraceKey)) << "a black image has no mean";
  EXPECT_FALSE(key_exposure(LogLuminance{}, kTraceKey));
}

TEST(KeyExposure, CountsAHotPixelAsTheCap) {
  const float inf = std::numeric_limits<float>::infinity();
  const float cap = float(NU_EXPOSURE_MAX_LUMINANCE);
  EXPECT_EQ(log_luminance(grey_image({inf})).log2_sum, std::log2(cap));
  EXPECT_NEAR(*key_exposure(log_luminance(grey_image({inf, 1.0f / cap})), 1.0f), 1.0f, 1e-6);
}

TEST(KeyExposure, TakesTheGpuMeansAsTheSums) {
  // The display's mipmap gives both sums divided by the pixel count: the same exposure.
  const LogLuminance sums = log_luminance(grey_image({0.5f, 8.0f, 0.0f, 0.0f}));
  EXPECT_EQ(*key_exposure(LogLuminance{sums.log2_sum / 4, sums.lit / 4}, kDisplayKey),
            *key_exposure(sums, kDisplayKey));
}

}  // namespace
}  // namespace nusselt::render
