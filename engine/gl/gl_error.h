// Exceptions thrown by the GL layer. Kept apart so callers can tell misuse of the GL API
// (GlError, a bug) from an unusable machine (ContextError) and bad shader text (ShaderError).
#pragma once
#include <stdexcept>
#include <string>

namespace nusselt::gl {

// A GL call raised an error; the message names the GL function and the driver's explanation.
struct GlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A context of the requested backend cannot be created here; the message says why.
struct ContextError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A shader failed to load, compile or link; the message names the shader file and line.
struct ShaderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace nusselt::gl
