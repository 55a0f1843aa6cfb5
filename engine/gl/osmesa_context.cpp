// OSMesa backend: Mesa's software renderer into a client-memory buffer, the fallback where
// EGL is unusable. libOSMesa is opened at run time with RTLD_LOCAL: it exports its own gl*
// symbols, which must never interpose on (or be interposed by) glvnd's libGL/libEGL, and a
// machine without it still runs the other backends.
#include <dlfcn.h>

#include <vector>

#include <fmt/format.h>

#include "engine/gl/gl.h"  // before osmesa.h: glad provides the GL types that osmesa.h expects
#include <GL/osmesa.h>

#include "engine/gl/context_backends.h"
#include "engine/gl/gl_error.h"

namespace nusselt::gl {
namespace {

struct OsMesaApi {
  OSMesaContext (*create)(const int*, OSMesaContext) = nullptr;
  void (*destroy)(OSMesaContext) = nullptr;
  GLboolean (*make_current)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
  OSMESAproc (*get_proc)(const char*) = nullptr;
  OSMesaContext (*get_current)() = nullptr;
};

// Opens libOSMesa once per process; throws ContextError when it or a symbol is missing.
const OsMesaApi& osmesa_api() {
  static OsMesaApi api;
  static std::string failure;
  static bool tried = false;
  if (!tried) {
    tried = true;
    void* lib = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
      if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!lib) {
      failure = fmt::format("libOSMesa.so.8 not found ({})", dlerror());
    } else {
      auto sym = [&](auto& fn, const char* name) {
        fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(lib, name));
        if (!fn && failure.empty()) failure = fmt::format("libOSMesa lacks {}", name);
      };
      sym(api.create, "OSMesaCreateContextAttribs");
      sym(api.destroy, "OSMesaDestroyContext");
      sym(api.make_current, "OSMesaMakeCurrent");
      sym(api.get_proc, "OSMesaGetProcAddress");
      sym(api.get_current, "OSMesaGetCurrentContext");
    }
  }
  if (!failure.empty()) throw ContextError("osmesa: " + failure);
  return api;
}

class OsMesaContext final : public Context {
 public:
  OsMesaContext(const ContextOptions& options, OSMesaContext ctx)
      : Context(Backend::OsMesa, options),
        ctx_(ctx),
        width_(options.width),
        height_(options.height),
        buffer_(static_cast<size_t>(width_) * height_ * 4) {
    finish_creation();
  }
  ~OsMesaContext() override { osmesa_api().destroy(ctx_); }
  void* proc_address(const char* name) override { return reinterpret_cast<void*>(osmesa_api().get_proc(name)); }

 protected:
  void make_native_current() override {
    if (!osmesa_api().make_current(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw ContextError("osmesa: OSMesaMakeCurrent failed");
  }

 private:
  OSMesaContext ctx_;
  int width_, height_;
  std::vector<unsigned char> buffer_;  // the default framebuffer's colour, RGBA8
};

}  // namespace

std::unique_ptr<Context> create_osmesa_context(const ContextOptions& options) {
  const OsMesaApi& api = osmesa_api();
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                         OSMESA_DEPTH_BITS, 24,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4,
                         OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  OSMesaContext ctx = api.create(attribs, nullptr);
  if (!ctx) throw ContextError("osmesa: OSMesaCreateContextAttribs refused an OpenGL 4.3 core context");
  return std::make_unique<OsMesaContext>(options, ctx);
}

}  // namespace nusselt::gl
