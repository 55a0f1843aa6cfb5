// What kind of device the current GL renderer is (see the header).
#include "engine/gl/renderer_kind.h"

#include <array>

#include "engine/gl/gl.h"

namespace nusselt::gl {

bool is_cpu_renderer(std::string_view renderer) {
  // Mesa's software drivers report "llvmpipe (LLVM 14.0.6, 256 bits)" and "softpipe", SwiftShader
  // "Google SwiftShader"; no GPU's renderer string contains these names.
  static constexpr std::array<std::string_view, 3> kNames{"llvmpipe", "softpipe", "SwiftShader"};
  for (std::string_view name : kNames)
    if (renderer.find(name) != std::string_view::npos) return true;
  return false;
}

bool current_renderer_is_cpu() {
  const GLubyte* renderer = glGetString(GL_RENDERER);
  return renderer && is_cpu_renderer(reinterpret_cast<const char*>(renderer));
}

}  // namespace nusselt::gl
