// EGL backend: a context with no surface at all, on the Mesa surfaceless platform or, where
// that is missing (proprietary drivers), on the first EGL device. Needs no display server.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <fmt/format.h>

#include "engine/gl/context_backends.h"
#include "engine/gl/gl_error.h"

namespace nusselt::gl {
namespace {

std::string egl_error_text() { return fmt::format("EGL error 0x{:04x}", eglGetError()); }

bool has_extension(const char* list, const char* name) {
  std::string_view all = list ? list : "";
  std::string_view want = name;
  for (size_t pos = 0; (pos = all.find(want, pos)) != std::string_view::npos; pos += want.size()) {
    bool starts = pos == 0 || all[pos - 1] == ' ';
    bool ends = pos + want.size() == all.size() || all[pos + want.size()] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

// Tries the surfaceless platform, then the device platform; returns an initialized display.
EGLDisplay open_display(std::string& why) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay dpy = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, nullptr, nullptr)) return dpy;
    why += fmt::format("surfaceless platform: {}; ", egl_error_text());
  } else {
    why += "no EGL_MESA_platform_surfaceless; ";
  }
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (has_extension(client, "EGL_EXT_platform_device") && query_devices) {
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (query_devices(8, devices, &count) && count > 0) {
      for (EGLint d = 0; d < count; ++d) {
        EGLDisplay dpy = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[d], nullptr);
        if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, nullptr, nullptr)) return dpy;
      }
    }
    why += fmt::format("device platform: {} device(s), none initialized; ", count);
  } else {
    why += "no EGL_EXT_platform_device; ";
  }
  return EGL_NO_DISPLAY;
}

class EglContext final : public Context {
 public:
  EglContext(const ContextOptions& options, EGLDisplay dpy, EGLContext ctx)
      : Context(Backend::Egl, options), dpy_(dpy), ctx_(ctx) {
    finish_creation();
  }
  ~EglContext() override {
    if (eglGetCurrentContext() == ctx_) eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy_, ctx_);
    // The display is a per-platform singleton that other contexts may share: not terminated.
  }
  void* proc_address(const char* name) override { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

 protected:
  void make_native_current() override {
    if (!eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
      throw ContextError("egl: eglMakeCurrent failed: " + egl_error_text());
  }

 private:
  EGLDisplay dpy_;
  EGLContext ctx_;
};

}  // namespace

std::unique_ptr<Context> create_egl_context(const ContextOptions& options) {
  std::string why;
  EGLDisplay dpy = open_display(why);
  if (dpy == EGL_NO_DISPLAY) throw ContextError("egl: no usable EGL display (" + why + ")");
  const char* ext = eglQueryString(dpy, EGL_EXTENSIONS);
  if (!has_extension(ext, "EGL_KHR_surfaceless_context"))
    throw ContextError("egl: the display lacks EGL_KHR_surfaceless_context");
  if (!eglBindAPI(EGL_OPENGL_API)) throw ContextError("egl: desktop OpenGL is not supported: " + egl_error_text());

  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(ext, "EGL_KHR_no_config_context")) {
    const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(dpy, want, &config, 1, &n) || n == 0)
      throw ContextError("egl: no OpenGL-renderable EGL config: " + egl_error_text());
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                            EGL_CONTEXT_MINOR_VERSION, 3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_CONTEXT_OPENGL_DEBUG, options.debug ? EGL_TRUE : EGL_FALSE,
                            EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, attribs);
  if (ctx == EGL_NO_CONTEXT) throw ContextError("egl: no OpenGL 4.3 core context: " + egl_error_text());
  return std::make_unique<EglContext>(options, dpy, ctx);
}

}  // namespace nusselt::gl
