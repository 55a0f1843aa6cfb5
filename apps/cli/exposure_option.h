// The --exposure option of the commands that write images (trace, game): "auto" or a positive
// number.
#pragma once
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace nusselt::cli {

// The exposure given, or 0 for "auto"; throws std::invalid_argument for anything else.
inline float parse_exposure(const std::string& spec) {
  if (spec == "auto") return 0.0f;
  char* end = nullptr;
  const float e = std::strtof(spec.c_str(), &end);
  if (!end || *end || !(e > 0) || !std::isfinite(e))
    throw std::invalid_argument(fmt::format("--exposure {}: expected 'auto' or a positive number", spec));
  return e;
}

}  // namespace nusselt::cli
