// The automatic exposure, one rule for the tracer's images (apps/cli/trace_command.cpp) and the
// game's display (display_pass.cpp), after Reinhard et al.'s key value: the geometric mean of the
// luminance of the pixels that see light maps to a key. Pixels that see nothing (a black sky) are
// left out: their log is -infinity, and a frame half sky would otherwise be lifted without bound.
// The display builds the same log mean on the GPU (shaders/display/composite.frag, mipmapped);
// the tracer builds it here, from its image.
#pragma once
#include <optional>

#include <glm/vec3.hpp>

#include "engine/io/image.h"

namespace nusselt::render {

// Keys: what the log mean maps to. The tracer writes linear radiance clipped to [0, 1], so mean
// luminance goes to 18 % grey; the display's filmic curve lifts the mid-tones, so a lower key
// there gives the same look.
inline constexpr float kTraceKey = 0.18f;
inline constexpr float kDisplayKey = 0.1f;

// The log mean's two sums: log2 luminance over the lit pixels and their count (or both scaled
// alike: the GPU's mipmap gives both as means over all pixels).
struct LogLuminance {
  double log2_sum = 0;
  double lit = 0;
  void add(const glm::vec3& radiance);
};

LogLuminance log_luminance(const io::Image& image);

// key / 2^(mean log2 luminance of the lit pixels); nothing when no pixel is lit.
std::optional<float> key_exposure(const LogLuminance& mean, float key);

}  // namespace nusselt::render
