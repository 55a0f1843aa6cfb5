#include "engine/gl/context.h"

#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/gl/context_backends.h"
#include "engine/gl/debug_output.h"
#include "engine/gl/gl.h"
#include "engine/gl/gl_error.h"

namespace nusselt::gl {
namespace {

// glad's function table is process-global; remember whose functions it holds.
thread_local const Context* loaded_for = nullptr;
thread_local Context* load_target = nullptr;

// glad's loader takes a plain function; the target context is passed through a thread_local.
GLADapiproc load_through_target(const char* name) {
  return reinterpret_cast<GLADapiproc>(load_target->proc_address(name));
}

}  // namespace

std::string_view backend_name(Backend backend) {
  switch (backend) {
    case Backend::Egl: return "egl";
    case Backend::OsMesa: return "osmesa";
    case Backend::Glfw: return "glfw";
  }
  return "?";
}

Backend parse_backend(std::string_view name) {
  for (Backend b : all_backends())
    if (backend_name(b) == name) return b;
  throw std::invalid_argument(fmt::format("unknown GL backend '{}' (expected egl, osmesa or glfw)", name));
}

Backend default_backend() {
  const char* env = std::getenv("NUSSELT_GL_BACKEND");
  if (!env || !*env) return Backend::Egl;
  try {
    return parse_backend(env);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("NUSSELT_GL_BACKEND: {}", e.what()));
  }
}

bool ContextOptions::default_debug() {
  const char* env = std::getenv("NUSSELT_GL_DEBUG");
  if (env && *env) return std::string_view(env) != "0";
#ifdef NDEBUG
  return false;
#else
  return true;
#endif
}

void Context::make_current() {
  make_native_current();
  if (loaded_for == this) return;
  load_target = this;
  int version = gladLoadGL(load_through_target);
  load_target = nullptr;
  if (version == 0) throw ContextError(fmt::format("{}: glad could not load the GL functions", backend_name(backend_)));
  loaded_for = this;
  if (options_.debug)
    enable_debug_output();
  else
    disable_error_checking();
}

void Context::finish_creation() {
  loaded_for = nullptr;
  make_current();
  ContextInfo i = info();
  if (i.major < 4 || (i.major == 4 && i.minor < 3))
    throw ContextError(fmt::format("{}: OpenGL {} is below the required 4.3 core ({})", backend_name(backend_),
                                   i.version, i.renderer));
}

Context::~Context() {
  if (loaded_for == this) loaded_for = nullptr;
}

ContextInfo Context::info() {
  make_current();
  ContextInfo i;
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  i.vendor = str(GL_VENDOR);
  i.renderer = str(GL_RENDERER);
  i.version = str(GL_VERSION);
  i.glsl_version = str(GL_SHADING_LANGUAGE_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &i.major);
  glGetIntegerv(GL_MINOR_VERSION, &i.minor);
  if (i.major < 4 || (i.major == 4 && i.minor < 3)) return i;  // compute limits do not exist
  glGetIntegerv(GL_MAX_COMPUTE_SHARED_MEMORY_SIZE, &i.max_compute_shared_memory);
  glGetIntegerv(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS, &i.max_compute_invocations);
  for (GLuint d = 0; d < 3; ++d) {
    glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_SIZE, d, &i.max_compute_group_size[d]);
    glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, d, &i.max_compute_group_count[d]);
  }
  GLint64 ssbo = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &ssbo);
  i.max_ssbo_size = ssbo;
  return i;
}

std::unique_ptr<Context> create_context(Backend backend, const ContextOptions& options) {
  switch (backend) {
    case Backend::Egl: return create_egl_context(options);
    case Backend::OsMesa: return create_osmesa_context(options);
    case Backend::Glfw: return create_glfw_context(options);
  }
  throw std::invalid_argument("invalid GL backend");
}

}  // namespace nusselt::gl
