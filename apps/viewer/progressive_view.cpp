// The progressive view's loop: input, coarse-to-fine rendering within a frame budget, upload.
#include "apps/viewer/progressive_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

// glad's header first; GLFW must not pull in the system GL header.
#include "engine/gl/context.h"
#include "engine/gl/gl.h"
#include "engine/gl/shader_program.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace nusselt::viewer {
namespace {

constexpr int kTile = 16;
constexpr int kCoarsest = 8;  // block size of the first preview after a move
constexpr auto kFrameBudget = std::chrono::milliseconds(40);

// Moves the camera from the keys and the mouse; true if it moved.
bool steer(GLFWwindow* window, scene::Camera& camera, double dt, float speed, glm::dvec2& last_mouse, bool& dragging) {
  glm::vec3 forward = glm::normalize(camera.target - camera.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  glm::vec3 move(0.0f);
  if (glfwGetKey(window, GLFW_KEY_W) == GLFW_PRESS) move += forward;
  if (glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS) move -= forward;
  if (glfwGetKey(window, GLFW_KEY_D) == GLFW_PRESS) move += right;
  if (glfwGetKey(window, GLFW_KEY_A) == GLFW_PRESS) move -= right;
  if (glfwGetKey(window, GLFW_KEY_E) == GLFW_PRESS) move += camera.up;
  if (glfwGetKey(window, GLFW_KEY_Q) == GLFW_PRESS) move -= camera.up;
  bool moved = false;
  if (glm::dot(move, move) > 0) {
    const glm::vec3 step = glm::normalize(move) * float(speed * dt);
    camera.position += step;
    camera.target += step;
    moved = true;
  }
  glm::dvec2 mouse;
  glfwGetCursorPos(window, &mouse.x, &mouse.y);
  const bool down = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  if (down && dragging && mouse != last_mouse) {
    const glm::dvec2 delta = (mouse - last_mouse) * 0.004;
    const glm::quat yaw = glm::angleAxis(float(-delta.x), camera.up);
    const glm::quat pitch = glm::angleAxis(float(-delta.y), right);
    const glm::vec3 turned = yaw * (pitch * forward);
    if (std::abs(glm::dot(glm::normalize(turned), glm::normalize(camera.up))) < 0.99f) forward = turned;
    camera.target = camera.position + forward;
    moved = true;
  }
  dragging = down;
  last_mouse = mouse;
  return moved;
}

}  // namespace

ViewResult run_progressive_view(reference::WhittedTracer& tracer, scene::Camera camera, const ViewOptions& options) {
  const int w = tracer.options().width, h = tracer.options().height;
  gl::ContextOptions context_options;
  context_options.width = w;
  context_options.height = h;
  context_options.visible = true;
  context_options.title = options.title;
  auto context = gl::create_context(gl::Backend::Glfw, context_options);
  GLFWwindow* window = context->window();
  const gl::ShaderProgram program({{GL_VERTEX_SHADER, "view/image.vert"}, {GL_FRAGMENT_SHADER, "view/image.frag"}});
  GLuint texture = 0, vao = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenVertexArrays(1, &vao);

  ViewResult result;
  result.image = io::Image(w, h);
  int block = kCoarsest;  // > 1: previews of that block size; 1: full-quality tiles
  int next_tile = 0;
  const int tiles_x = (w + kTile - 1) / kTile, tiles = tiles_x * ((h + kTile - 1) / kTile);
  const int batch = std::max(1, int(tbb::this_task_arena::max_concurrency()));
  glm::dvec2 last_mouse(0.0);
  bool dragging = false;
  auto last = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(window)) {
    glfwPollEvents();
    if (glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS) break;
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (steer(window, camera, dt, options.move_speed, last_mouse, dragging)) {
      tracer.set_camera(camera);
      block = kCoarsest;
      next_tile = 0;
    }
    const auto frame_start = std::chrono::steady_clock::now();
    if (block > 1) {
      // One preview sample per block, filling the block.
      const int bw = (w + block - 1) / block, bh = (h + block - 1) / block;
      tbb::parallel_for(tbb::blocked_range<int>(0, bw * bh), [&](const tbb::blocked_range<int>& r) {
        for (int k = r.begin(); k != r.end(); ++k) {
          const int x0 = (k % bw) * block, y0 = (k / bw) * block;
          const glm::vec3 c = tracer.preview(std::min(w - 1, x0 + block / 2), std::min(h - 1, y0 + block / 2));
          for (int y = y0; y < std::min(h, y0 + block); ++y)
            for (int x = x0; x < std::min(w, x0 + block); ++x) result.image.at(x, y) = c;
        }
      });
      block /= 2;
    } else {
      while (next_tile < tiles && std::chrono::steady_clock::now() - frame_start < kFrameBudget) {
        const int first = next_tile, last_tile = std::min(tiles, next_tile + batch);
        tbb::parallel_for(tbb::blocked_range<int>(first, last_tile), [&](const tbb::blocked_range<int>& r) {
          for (int t = r.begin(); t != r.end(); ++t) {
            const int tx = t % tiles_x, ty = t / tiles_x;
            for (int y = ty * kTile; y < std::min(h, (ty + 1) * kTile); ++y)
              for (int x = tx * kTile; x < std::min(w, (tx + 1) * kTile); ++x) result.image.at(x, y) = tracer.pixel(x, y);
          }
        });
        next_tile = last_tile;
      }
    }
    result.converged = block == 1 && next_tile == tiles;
    const std::vector<std::uint8_t> rgb = io::to_srgb8(result.image, options.exposure);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    glViewport(0, 0, fw, fh);
    program.use();
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(glGetUniformLocation(program.id(), "u_image"), 0);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glfwSwapBuffers(window);
    ++result.frames;
    if (options.max_frames > 0 && (result.frames >= options.max_frames || result.converged)) break;
    if (result.converged) glfwWaitEventsTimeout(0.1);  // idle: nothing left to refine
  }
  glDeleteVertexArrays(1, &vao);
  glDeleteTextures(1, &texture);
  return result;
}

}  // namespace nusselt::viewer
