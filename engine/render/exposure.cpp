// The key-value exposure (see exposure.h).
#include "engine/render/exposure.h"

#include <algorithm>
#include <cmath>

#include "shaders/gpu_layout.h"

namespace nusselt::render {

void LogLuminance::add(const glm::vec3& radiance) {
  // As composite.frag: a NaN or negative luminance is unlit, an infinite one the largest counted.
  const float luminance = gpu::nu_luminance(radiance);
  if (!(luminance > 0)) return;
  log2_sum += std::log2(std::min(luminance, float(NU_EXPOSURE_MAX_LUMINANCE)));
  lit += 1;
}

LogLuminance log_luminance(const io::Image& image) {
  LogLuminance mean;
  for (const glm::vec3& p : image.pixels) mean.add(p);
  return mean;
}

std::optional<float> key_exposure(const LogLuminance& mean, float key) {
  if (!(mean.lit > 0)) return std::nullopt;
  // The ratio in float, as the display always computed it: the same bits from the GPU's means.
  const float exposure = key / std::exp2(float(mean.log2_sum / mean.lit));
  if (!std::isfinite(exposure) || !(exposure > 0)) return std::nullopt;
  return exposure;
}

}  // namespace nusselt::render
