#include "engine/gl/debug_output.h"

#include <cstdarg>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "engine/gl/gl.h"
#include "engine/gl/gl_error.h"

namespace nusselt::gl {
namespace {

// The GL layer is driven from one thread per context; thread_local keeps threads independent.
thread_local std::string pending_error;
thread_local bool checking = false;

const char* error_name(GLenum code) {
  switch (code) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    default: return "unknown GL error";
  }
}

void GLAD_API_PTR on_debug_message(GLenum source, GLenum type, GLuint, GLenum severity, GLsizei length,
                                   const GLchar* message, const void*) {
  std::string text(message, length >= 0 ? static_cast<size_t>(length) : std::char_traits<char>::length(message));
  // Shader compiler diagnostics are reported by ShaderProgram with file and line; API errors
  // become exceptions after the call returns; everything else is information.
  if (type == GL_DEBUG_TYPE_ERROR && source == GL_DEBUG_SOURCE_API) {
    if (!pending_error.empty()) pending_error += "; ";
    pending_error += text;
  } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
    spdlog::warn("GL: {}", text);
  } else {
    spdlog::debug("GL: {}", text);
  }
}

void pre_call(const char*, GLADapiproc, int, ...) {}

// Called by glad after every GL call. gl.c is compiled with -fexceptions, so the throw unwinds
// through the generated wrapper into the caller.
void post_call(void*, const char* name, GLADapiproc, int, ...) {
  if (!checking) return;
  GLenum code = glad_glGetError();
  if (code == GL_NO_ERROR && pending_error.empty()) return;
  std::string message = pending_error.empty() ? "no driver message" : pending_error;
  pending_error.clear();
  while (glad_glGetError() != GL_NO_ERROR) {
  }
  throw GlError(fmt::format("{} failed: {} ({})", name, message, error_name(code)));
}

}  // namespace

void enable_debug_output() {
  gladSetGLPreCallback(pre_call);
  gladSetGLPostCallback(post_call);
  pending_error.clear();
  while (glad_glGetError() != GL_NO_ERROR) {
  }
  glad_glEnable(GL_DEBUG_OUTPUT);
  glad_glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glad_glDebugMessageCallback(on_debug_message, nullptr);
  glad_glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  checking = true;
}

void disable_error_checking() {
  gladSetGLPreCallback(pre_call);
  gladSetGLPostCallback(post_call);
  checking = false;
}

}  // namespace nusselt::gl
