// GLFW backend: a window with a GL 4.3 core context, for the interactive programs. It needs a
// display (a real one or Xvfb); without one glfwInit fails and the reason is reported.
#define GLFW_INCLUDE_NONE
#include <algorithm>

#include <GLFW/glfw3.h>

#include <fmt/format.h>

#include "engine/gl/context_backends.h"
#include "engine/gl/gl_error.h"

namespace nusselt::gl {
namespace {

thread_local std::string last_glfw_error;

void on_glfw_error(int code, const char* description) {
  last_glfw_error = fmt::format("{} (GLFW error 0x{:x})", description, code);
}

// glfwInit/glfwTerminate are process-wide; windows are counted so the last one terminates.
int open_windows = 0;

class GlfwContext final : public Context {
 public:
  GlfwContext(const ContextOptions& options, GLFWwindow* window) : Context(Backend::Glfw, options), window_(window) {
    ++open_windows;
    finish_creation();
  }
  ~GlfwContext() override {
    glfwDestroyWindow(window_);
    if (--open_windows == 0) glfwTerminate();
  }
  GLFWwindow* window() override { return window_; }
  void* proc_address(const char* name) override { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

 protected:
  void make_native_current() override { glfwMakeContextCurrent(window_); }

 private:
  GLFWwindow* window_;
};

}  // namespace

std::unique_ptr<Context> create_glfw_context(const ContextOptions& options) {
  glfwSetErrorCallback(on_glfw_error);
  last_glfw_error.clear();
  if (!glfwInit()) throw ContextError("glfw: glfwInit failed: " + last_glfw_error + " (is DISPLAY set? try xvfb-run)");
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  // A window larger than the screen's work area is shrunk into it, keeping its aspect.
  int width = options.width, height = options.height;
  if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
    int x = 0, y = 0, work_width = 0, work_height = 0;
    glfwGetMonitorWorkarea(monitor, &x, &y, &work_width, &work_height);
    if (work_width > 0 && work_height > 0 && (width > work_width || height > work_height)) {
      const double shrink = std::min(double(work_width) / width, double(work_height) / height);
      width = std::max(16, int(width * shrink));
      height = std::max(16, int(height * shrink));
    }
  }
  GLFWwindow* window = glfwCreateWindow(width, height, options.title.c_str(), nullptr, nullptr);
  if (!window) {
    std::string why = last_glfw_error;
    if (open_windows == 0) glfwTerminate();
    throw ContextError("glfw: no window with an OpenGL 4.3 core context: " + why);
  }
  return std::make_unique<GlfwContext>(options, window);
}

}  // namespace nusselt::gl
