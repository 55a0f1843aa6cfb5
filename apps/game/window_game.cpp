// The windowed game loop and its overlay.
#include "apps/game/window_game.h"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <spdlog/spdlog.h>

#include "engine/io/image.h"
#include "engine/render/read_pixels.h"
#include "shaders/gpu_layout.h"

namespace nusselt::game {
namespace {

// Edge-triggered keys.
class Keys {
 public:
  explicit Keys(GLFWwindow* w) : window_(w) {}
  bool pressed(int key) {
    const bool down = glfwGetKey(window_, key) == GLFW_PRESS;
    const bool was = down_[key];
    down_[key] = down;
    return down && !was;
  }
  bool held(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }

 private:
  GLFWwindow* window_;
  bool down_[GLFW_KEY_LAST + 1] = {};
};

// The lit point nearest the line of sight, in front of the eye (for the hemisphere panel).
std::uint32_t point_in_sight(const scene::FlatScene& flat, const glm::vec3& eye, const glm::vec3& forward) {
  std::uint32_t best = 0;
  float best_score = std::numeric_limits<float>::infinity();
  for (std::uint32_t i = 0; i < flat.points.size(); ++i) {
    const gpu::GpuMaterial& m = flat.materials[flat.points[i].material];
    if (m.albedo.x + m.albedo.y + m.albedo.z <= 0) continue;
    const glm::vec3 d = flat.points[i].position - eye;
    const float along = glm::dot(d, forward);
    if (along <= 0) continue;
    const float off = glm::length(d - along * forward) / along;  // angle-like miss
    const float score = off + 1e-4f * along;
    if (score < best_score) {
      best_score = score;
      best = i;
    }
  }
  return best;
}

class HemispherePanel {
 public:
  ~HemispherePanel() {
    if (texture_) glDeleteTextures(1, &texture_);
  }
  void update(GameSession& s) {
    const std::uint32_t point = point_in_sight(s.flat(), s.player().eye(), s.player().forward());
    const std::vector<glm::vec4> pixels = s.scheduler().capture_view(point);
    resolution_ = int(std::lround(std::sqrt(double(pixels.size()))));
    std::vector<std::uint8_t> rgba(pixels.size() * 4);
    const float exposure = s.display().exposure();
    for (std::size_t k = 0; k < pixels.size(); ++k) {
      for (int c = 0; c < 3; ++c) rgba[k * 4 + c] = io::srgb8(1.0f - std::exp(-pixels[k][c] * exposure));
      rgba[k * 4 + 3] = pixels[k].w > 0 ? 255 : 0;
    }
    if (!texture_) glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, resolution_, resolution_, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    point_ = point;
  }
  void draw() const {
    if (!texture_) return;
    ImGui::Text("point %u, %dx%d view", point_, resolution_, resolution_);
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture_)), ImVec2(256, 256), ImVec2(0, 1),
                 ImVec2(1, 0));
  }

 private:
  GLuint texture_ = 0;
  int resolution_ = 0;
  std::uint32_t point_ = 0;
};

// The overlay: one compact panel in the top-left corner, sized to what it shows and collapsible by
// its title bar. A summary always; the lighting statistics, the controls and the hemisphere view
// behind headers that start closed, so that the world stays in view. F1 hides and shows it.
void draw_overlay(GameSession& s, const FrameRecord& r, double fps, HemispherePanel& panel, bool& show_view) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.65f);
  ImGui::Begin("Nusselt (F1 hides)", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushItemWidth(150);
  ImGui::Text("%.1f fps  %u views  %u waiting", fps, r.gi.queued, r.gi.waiting);
  ImGui::Text("sun %.1f deg  %s", r.sun_elevation_deg, s.player().flying() ? "flying" : "walking");
  if (ImGui::CollapsingHeader("Lighting")) {
    ImGui::Text("needed %u, visible %u, %u not lit since the sun moved", r.gi.needed, r.gi.visible,
                r.gi.visible_pending);
    ImGui::Text("GPU ms: schedule %.1f kernel %.1f", r.gi.schedule_ms, r.gi.kernel_ms);
    ImGui::Text("        resolve %.1f display %.1f", r.gi.resolve_ms, r.display_ms);
    ImGui::Text("display: %u triangles, %u skirts", r.display.triangles, r.display.skirts);
    ImGui::Text("exposure %.3g, scene time %.1f s", r.exposure, r.scene_time_s);
    float bins[NU_STALENESS_BINS];
    for (std::size_t i = 0; i < NU_STALENESS_BINS; ++i) bins[i] = float(r.gi.staleness[i]);
    ImGui::PlotHistogram("staleness", bins, int(NU_STALENESS_BINS), 0, "frames waited (15+)", 0.0f, FLT_MAX,
                         ImVec2(150, 40));
  }
  if (ImGui::CollapsingHeader("Controls")) {
    int budget = int(s.options().budget);
    if (ImGui::SliderInt("budget (views)", &budget, 0, 8192, "%d", ImGuiSliderFlags_Logarithmic))
      s.options().budget = std::uint32_t(std::max(0, budget));
    float budget_ms = float(s.options().budget_ms);
    if (ImGui::SliderFloat("GI budget (ms)", &budget_ms, 0.0f, 1000.0f, budget_ms > 0 ? "%.1f" : "off",
                           ImGuiSliderFlags_Logarithmic))
      s.options().budget_ms = std::max(0.0f, budget_ms);
    const auto& resolutions = gpu::kViewResolutions;
    static const std::string names = [&] {  // ImGui's list: each name followed by a zero byte
      std::string out;
      for (int r : resolutions) out += std::to_string(r) + '\0';
      return out;
    }();
    int current = int(std::find(std::begin(resolutions), std::end(resolutions), s.scheduler().config().resolution) -
                      std::begin(resolutions));
    if (ImGui::Combo("resolution", &current, names.c_str()))
      s.scheduler().set_resolution(resolutions[current]);
    float display_error = s.display().lod_error();
    if (ImGui::SliderFloat("display LOD (px)", &display_error, 0.0f, 16.0f, display_error > 0 ? "%.2f" : "finest"))
      s.display().set_lod_error(std::clamp(display_error, 0.0f, 16.0f));
    float speed = float(s.options().time_speed);
    if (ImGui::SliderFloat("time speed", &speed, 0.0f, 100.0f, "%.2f", ImGuiSliderFlags_Logarithmic))
      s.options().time_speed = speed;
    ImGui::TextUnformatted("WASD move, F fly/walk, R respawn");
    ImGui::TextUnformatted("[ ] time, P pause, F12 screenshot");
  }
  show_view = ImGui::CollapsingHeader("Hemisphere view in sight");
  if (show_view) panel.draw();
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace

void run_window(GameSession& session, gl::Context& context, const WindowOptions& options) {
  GLFWwindow* window = context.window();
  if (!window) throw std::invalid_argument("the game window needs the GLFW backend");
  glfwShowWindow(window);
  glfwSwapInterval(0);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 430");

  Keys keys(window);
  HemispherePanel panel;
  bool show_view = false, overlay_shown = true;
  double fps = 0, mouse_x = 0, mouse_y = 0;
  glfwGetCursorPos(window, &mouse_x, &mouse_y);
  auto last = std::chrono::steady_clock::now();
  double paused_speed = 0;
  int screenshots = 0;
  for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
    if (options.max_frames > 0 && frame >= options.max_frames) break;
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::min(0.25, std::chrono::duration<double>(now - last).count());
    last = now;
    if (frame > 0) fps = fps == 0 ? 1.0 / std::max(dt, 1e-6) : 0.9 * fps + 0.1 / std::max(dt, 1e-6);
    if (keys.pressed(GLFW_KEY_ESCAPE)) break;
    if (options.overlay && keys.pressed(GLFW_KEY_F1)) overlay_shown = !overlay_shown;

    const bool ui = options.overlay && overlay_shown && ImGui::GetIO().WantCaptureKeyboard;
    PlayerInput in;
    if (!ui) {
      in.move.x = float(keys.held(GLFW_KEY_D)) - float(keys.held(GLFW_KEY_A));
      in.move.z = float(keys.held(GLFW_KEY_W)) - float(keys.held(GLFW_KEY_S));
      in.move.y = float(keys.held(GLFW_KEY_SPACE)) - float(keys.held(GLFW_KEY_C));
      in.sprint = keys.held(GLFW_KEY_LEFT_SHIFT);
      in.toggle_fly = keys.pressed(GLFW_KEY_F);
      in.respawn = keys.pressed(GLFW_KEY_R);
      double& speed = session.options().time_speed;
      if (keys.pressed(GLFW_KEY_LEFT_BRACKET)) speed *= 0.5;
      if (keys.pressed(GLFW_KEY_RIGHT_BRACKET)) speed = speed == 0 ? 1 : speed * 2;
      if (keys.pressed(GLFW_KEY_P)) std::swap(speed, paused_speed);
    }
    double x = 0, y = 0;
    glfwGetCursorPos(window, &x, &y);
    if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
      in.yaw_deg = float(x - mouse_x) * 0.15f;
      in.pitch_deg = -float(y - mouse_y) * 0.15f;
    }
    mouse_x = x;
    mouse_y = y;

    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    if (width > 0 && height > 0) session.resize(width, height);
    session.step(dt, in);
    session.render(0, dt);
    const FrameRecord& r = session.last_frame();
    if (options.overlay && overlay_shown) {
      if (show_view && frame % 15 == 0) panel.update(session);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      draw_overlay(session, r, fps, panel, show_view);
      ImGui::Render();
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, width, height);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    const bool last_frame = options.max_frames > 0 && frame + 1 == options.max_frames;
    if (!ui && keys.pressed(GLFW_KEY_F12)) {
      const auto path = options.screenshot_dir / fmt::format("nusselt_{:03d}.png", screenshots++);
      io::write_png_srgb8(path, width, height, render::read_pixels_rgb(0, width, height));
      spdlog::info("screenshot: {}", path.string());
    }
    if (last_frame && !options.screenshot.empty())
      io::write_png_srgb8(options.screenshot, width, height, render::read_pixels_rgb(0, width, height));
    glfwSwapBuffers(window);
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

}  // namespace nusselt::game
