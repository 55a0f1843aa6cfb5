// OpenGL 4.3 core contexts on any machine: EGL without a display (the headless default),
// OSMesa (software fallback) and a GLFW window (interactive). All GL functions are loaded
// through the backend's own proc-address function, so the three can live in one binary.
// One context is current per thread; make_current() also reloads glad's function table.
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

struct GLFWwindow;

namespace nusselt::gl {

enum class Backend { Egl, OsMesa, Glfw };

std::string_view backend_name(Backend backend);
// Parses "egl", "osmesa" or "glfw"; throws std::invalid_argument naming the accepted values.
Backend parse_backend(std::string_view name);
// NUSSELT_GL_BACKEND if set, else EGL.
Backend default_backend();
inline const std::vector<Backend>& all_backends() {
  static const std::vector<Backend> backends{Backend::Egl, Backend::OsMesa, Backend::Glfw};
  return backends;
}

struct ContextOptions {
  // KHR_debug output with every GL error turned into a GlError. Defaults to on in debug builds
  // and when NUSSELT_GL_DEBUG=1; tests always turn it on.
  bool debug = default_debug();
  // Window (GLFW) or offscreen buffer (OSMesa) size; EGL renders to framebuffer objects only.
  int width = 64;
  int height = 64;
  bool visible = false;  // GLFW only: show the window
  std::string title = "Nusselt";

  static bool default_debug();
};

// What the driver reports about the current context.
struct ContextInfo {
  std::string vendor, renderer, version, glsl_version;
  int major = 0, minor = 0;
  int max_compute_shared_memory = 0;       // bytes
  int max_compute_invocations = 0;         // per workgroup
  int max_compute_group_size[3] = {};      // per dimension
  int max_compute_group_count[3] = {};     // per dimension
  long long max_ssbo_size = 0;             // bytes
};

class Context {
 public:
  virtual ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  Backend backend() const { return backend_; }
  // Makes this context current on the calling thread and points glad at its functions.
  void make_current();
  ContextInfo info();
  // GLFW only; nullptr for the headless backends.
  virtual GLFWwindow* window() { return nullptr; }
  // The backend's GL function lookup (eglGetProcAddress, OSMesaGetProcAddress, ...).
  virtual void* proc_address(const char* name) = 0;

 protected:
  Context(Backend backend, const ContextOptions& options) : backend_(backend), options_(options) {}
  // Called once by the backend's factory after the native context exists.
  void finish_creation();

  virtual void make_native_current() = 0;

 private:
  Backend backend_;
  ContextOptions options_;
};

// Creates a GL 4.3+ core context of the backend and makes it current. Throws ContextError with
// the reason when the backend does not work on this machine.
std::unique_ptr<Context> create_context(Backend backend, const ContextOptions& options = {});

}  // namespace nusselt::gl
