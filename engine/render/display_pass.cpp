// The display pass's GL objects and the order of its passes.
#include "engine/render/display_pass.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/gl/gpu_timer.h"
#include "engine/render/read_pixels.h"
#include "shaders/gpu_layout.h"

namespace nusselt::render {
namespace {

GLuint make_texture(GLenum internal_format, int width, int height, bool mipmaps) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  const int levels = mipmaps ? 1 + int(std::floor(std::log2(std::max(width, height)))) : 1;
  glTexStorage2D(GL_TEXTURE_2D, levels, internal_format, width, height);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return id;
}

GLuint make_framebuffer(std::initializer_list<GLuint> colours, GLuint depth) {
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  std::vector<GLenum> draw;
  for (GLuint texture : colours) {
    const GLenum attachment = GL_COLOR_ATTACHMENT0 + GLenum(draw.size());
    glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture, 0);
    draw.push_back(attachment);
  }
  if (depth) glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  glDrawBuffers(GLsizei(draw.size()), draw.data());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(fmt::format("display: framebuffer incomplete (status 0x{:x})", status));
  return fbo;
}

// The pixels (x0, y0, x1, y1, exclusive) that the triangles (corner positions, three by three)
// cover in a frame of `width` x `height` under `view_projection` (x1 <= x0 when none is on
// screen): each triangle clipped in clip space against the frustum's sides and near plane
// (Sutherland-Hodgman), so that a cloud beside or behind the eye adds nothing.
glm::ivec4 screen_bounds(const glm::mat4& view_projection, const std::vector<glm::vec3>& corners, int width,
                         int height) {
  static const glm::vec4 planes[] = {{1, 0, 0, 1}, {-1, 0, 0, 1}, {0, 1, 0, 1}, {0, -1, 0, 1}, {0, 0, 1, 1}};
  glm::vec2 lo(1e30f), hi(-1e30f);
  std::vector<glm::vec4> polygon, clipped;
  for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
    polygon.clear();
    for (int k = 0; k < 3; ++k) polygon.push_back(view_projection * glm::vec4(corners[t + k], 1.0f));
    for (const glm::vec4& plane : planes) {
      clipped.clear();
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::vec4 &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
        const float da = glm::dot(plane, a), db = glm::dot(plane, b);
        if (da >= 0) clipped.push_back(a);
        if ((da >= 0) != (db >= 0)) clipped.push_back(a + (b - a) * (da / (da - db)));
      }
      polygon.swap(clipped);
      if (polygon.empty()) break;
    }
    for (const glm::vec4& v : polygon) {
      if (!(v.w > 0)) continue;
      lo = glm::min(lo, glm::vec2(v) / v.w);
      hi = glm::max(hi, glm::vec2(v) / v.w);
    }
  }
  if (!(hi.x >= lo.x)) return glm::ivec4(0);
  return {int(std::floor((lo.x * 0.5f + 0.5f) * width)), int(std::floor((lo.y * 0.5f + 0.5f) * height)),
          int(std::ceil((hi.x * 0.5f + 0.5f) * width)), int(std::ceil((hi.y * 0.5f + 0.5f) * height))};
}

// `bounds` (screen_bounds) `margin` pixels wider on every side and clamped to the frame, as
// (x, y, width, height) for glScissor; zero width when nothing of it is on screen.
glm::ivec4 scissor_box(const glm::ivec4& bounds, int margin, int width, int height) {
  if (bounds.z <= bounds.x) return glm::ivec4(0);
  const int x0 = std::max(0, bounds.x - margin), y0 = std::max(0, bounds.y - margin);
  const int x1 = std::min(width, bounds.z + margin), y1 = std::min(height, bounds.w + margin);
  return x1 > x0 && y1 > y0 ? glm::ivec4(x0, y0, x1 - x0, y1 - y0) : glm::ivec4(0);
}

}  // namespace

// Everything that depends on the size.
struct DisplayPass::Targets {
  GLuint opaque = 0, glow = 0, tau = 0, hdr = 0, luminance = 0, ldr = 0, depth = 0;
  // The clouds' pass (radiance and count, optical depth, nearest distance) and the two directions
  // of their blur (premultiplied radiance and alpha, nearest distance over the window).
  GLuint cloud_glow = 0, cloud_tau = 0, cloud_near = 0, blur_x = 0, near_x = 0, blur_y = 0, near_y = 0;
  GLuint opaque_fbo = 0, see_through_fbo = 0, cloud_fbo = 0, blur_x_fbo = 0, blur_y_fbo = 0, hdr_fbo = 0, ldr_fbo = 0;

  Targets(int width, int height) {
    opaque = make_texture(GL_RGBA32F, width, height, false);
    glow = make_texture(GL_RGBA32F, width, height, false);
    tau = make_texture(GL_R32F, width, height, false);
    cloud_glow = make_texture(GL_RGBA32F, width, height, false);
    cloud_tau = make_texture(GL_R32F, width, height, false);
    cloud_near = make_texture(GL_R32F, width, height, false);
    blur_x = make_texture(GL_RGBA32F, width, height, false);
    near_x = make_texture(GL_R32F, width, height, false);
    blur_y = make_texture(GL_RGBA32F, width, height, false);
    near_y = make_texture(GL_R32F, width, height, false);
    hdr = make_texture(GL_RGBA32F, width, height, false);
    luminance = make_texture(GL_RG32F, width, height, true);
    ldr = make_texture(GL_RGBA8, width, height, false);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    opaque_fbo = make_framebuffer({opaque}, depth);
    see_through_fbo = make_framebuffer({glow, tau}, 0);
    cloud_fbo = make_framebuffer({cloud_glow, cloud_tau, cloud_near}, 0);
    blur_x_fbo = make_framebuffer({blur_x, near_x}, 0);
    blur_y_fbo = make_framebuffer({blur_y, near_y}, 0);
    hdr_fbo = make_framebuffer({hdr, luminance}, 0);
    ldr_fbo = make_framebuffer({ldr}, 0);
  }
  ~Targets() {
    const GLuint fbos[] = {opaque_fbo, see_through_fbo, cloud_fbo, blur_x_fbo, blur_y_fbo, hdr_fbo, ldr_fbo};
    glDeleteFramebuffers(GLsizei(std::size(fbos)), fbos);
    const GLuint textures[] = {opaque, glow, tau, cloud_glow, cloud_tau, cloud_near, blur_x, near_x, blur_y, near_y,
                               hdr, luminance, ldr};
    glDeleteTextures(GLsizei(std::size(textures)), textures);
    glDeleteRenderbuffers(1, &depth);
  }
};

DisplayPass::DisplayPass(const scene::FlatScene& scene, const gl::Buffer& points, const gl::Buffer& radiance, int width,
                         int height)
    : scene_(scene),
      points_(points),
      radiance_(radiance),
      lod_(scene),
      opaque_({{GL_VERTEX_SHADER, "display/mesh.vert"}, {GL_FRAGMENT_SHADER, "display/opaque.frag"}}),
      skirt_({{GL_VERTEX_SHADER, "display/skirt.vert"}, {GL_FRAGMENT_SHADER, "display/opaque.frag"}}),
      see_through_({{GL_VERTEX_SHADER, "display/mesh.vert"}, {GL_FRAGMENT_SHADER, "display/see_through.frag"}}),
      cloud_({{GL_VERTEX_SHADER, "display/mesh.vert"}, {GL_FRAGMENT_SHADER, "display/cloud.frag"}}),
      cloud_blur_({{GL_VERTEX_SHADER, "display/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "display/cloud_blur.frag"}}),
      composite_({{GL_VERTEX_SHADER, "display/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "display/composite.frag"}}),
      tonemap_({{GL_VERTEX_SHADER, "display/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "display/tonemap.frag"}}) {
  // The finest triangles: opaque ones, clouds, and the other see-through ones apart.
  std::vector<std::uint32_t> opaque, see_through, clouds;
  for (const gpu::GpuTriangle& t : scene.finest_triangles()) {
    const std::uint32_t kind = scene.materials[t.material].kind;
    auto& list = kind == NU_MATERIAL_CLOUD ? clouds : kind >= NU_MATERIAL_TRANSPARENT ? see_through : opaque;
    list.insert(list.end(), {t.a, t.b, t.c});
  }
  for (const std::uint32_t v : clouds) cloud_corners_.push_back(scene.points[v].position);
  opaque_count_ = GLsizei(opaque.size());
  see_through_count_ = GLsizei(see_through.size());
  cloud_count_ = GLsizei(clouds.size());
  auto elements = [](const std::vector<std::uint32_t>& v) {
    return v.empty() ? gl::Buffer(4) : gl::Buffer::from(v, GL_STATIC_DRAW);
  };
  opaque_elements_ = elements(opaque);
  see_through_elements_ = elements(see_through);
  cloud_elements_ = elements(clouds);
  materials_ = gl::Buffer::from(scene.materials, GL_STATIC_DRAW);

  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, points.id());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(gpu::GpuPoint),
                        reinterpret_cast<const void*>(offsetof(gpu::GpuPoint, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribIPointer(1, 1, GL_UNSIGNED_INT, sizeof(gpu::GpuPoint),
                         reinterpret_cast<const void*>(offsetof(gpu::GpuPoint, material)));
  glEnableVertexAttribArray(3);
  glVertexAttribIPointer(3, 1, GL_UNSIGNED_INT, sizeof(gpu::GpuPoint),
                         reinterpret_cast<const void*>(offsetof(gpu::GpuPoint, flags)));
  glBindBuffer(GL_ARRAY_BUFFER, radiance.id());
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glGenVertexArrays(1, &empty_vao_);
  resize(width, height);
}

DisplayPass::~DisplayPass() {
  targets_.reset();
  glDeleteVertexArrays(1, &vao_);
  glDeleteVertexArrays(1, &empty_vao_);
}

void DisplayPass::resize(int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument(fmt::format("display size {}x{} is not in 1..16384", width, height));
  if (targets_ && width == width_ && height == height_) return;
  targets_.reset();
  targets_ = std::make_unique<Targets>(width, height);
  width_ = width;
  height_ = height;
}

void DisplayPass::draw_meshes(GLuint elements, GLsizei count) const {
  if (count == 0) return;
  glBindVertexArray(vao_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void DisplayPass::set_lod_error(float pixels, bool skirts) {
  if (!(pixels >= 0 && pixels <= 64))
    throw std::invalid_argument(fmt::format("display LOD error {} px is not in 0..64", pixels));
  lod_error_px_ = pixels;
  skirts_ = skirts;
}

void DisplayPass::draw_opaque(const glm::mat4& view_projection, const glm::vec3& eye, float focal) {
  opaque_.use();
  glUniformMatrix4fv(glGetUniformLocation(opaque_.id(), "u_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  glUniform3fv(glGetUniformLocation(opaque_.id(), "u_eye"), 1, glm::value_ptr(eye));
  if (lod_error_px_ == 0) {
    draw_meshes(opaque_elements_.id(), opaque_count_);
    draw_stats_ = {std::uint32_t(opaque_count_ / 3), 0, 0.0};
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  lod_.cut(view_projection, focal, lod_error_px_, cut_);
  draw_stats_.cut_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  draw_stats_.triangles = std::uint32_t(cut_.elements.size() / 3);
  draw_stats_.skirts = skirts_ ? std::uint32_t(cut_.skirts.size() / 6) : 0;
  // Streamed each frame into buffers that grow by half again when a cut outgrows them.
  auto upload = [](gl::Buffer& buffer, const std::vector<std::uint32_t>& items) {
    const std::size_t bytes = std::max<std::size_t>(4, items.size() * sizeof(std::uint32_t));
    if (buffer.size() < bytes) buffer = gl::Buffer(bytes + bytes / 2, nullptr, GL_STREAM_DRAW);
    if (!items.empty()) buffer.write(items.data(), items.size() * sizeof(std::uint32_t));
  };
  upload(cut_elements_, cut_.elements);
  upload(skirt_corners_, cut_.skirts);
  draw_meshes(cut_elements_.id(), GLsizei(cut_.elements.size()));
  if (cut_.skirts.empty() || !skirts_) return;
  skirt_.use();
  glUniformMatrix4fv(glGetUniformLocation(skirt_.id(), "u_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  glUniform3fv(glGetUniformLocation(skirt_.id(), "u_eye"), 1, glm::value_ptr(eye));
  // Twice the error allowed, in metres per metre of depth (render/display_lod.h).
  glUniform1f(glGetUniformLocation(skirt_.id(), "u_hang_per_depth"), 2.0f * lod_error_px_ / focal);
  points_.bind_storage(NU_DISPLAY_BIND_POINTS);
  skirt_corners_.bind_storage(NU_DISPLAY_BIND_SKIRTS);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(cut_.skirts.size()));
  glBindVertexArray(0);
}

std::vector<float> DisplayPass::read_eye_distances() const {
  std::vector<float> rgba(std::size_t(width_) * height_ * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, targets_->opaque_fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<float> distances(std::size_t(width_) * height_);
  for (std::size_t i = 0; i < distances.size(); ++i) distances[i] = rgba[4 * i + 3];
  return distances;
}

void DisplayPass::draw_volumes(const gl::ShaderProgram& program, GLuint elements, GLsizei count,
                               const glm::mat4& view_projection, const glm::vec3& eye) const {
  program.use();
  glUniformMatrix4fv(glGetUniformLocation(program.id(), "u_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  glUniform3fv(glGetUniformLocation(program.id(), "u_eye"), 1, glm::value_ptr(eye));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, targets_->opaque);
  glUniform1i(glGetUniformLocation(program.id(), "u_opaque"), 0);
  draw_meshes(elements, count);
}

void DisplayPass::render(const glm::mat4& view_projection, const glm::vec3& eye, double dt_s,
                         const ExposureSettings& exposure, GLuint framebuffer) {
  const Targets& t = *targets_;
  gl::GpuTimer timer;
  timer.begin();
  glViewport(0, 0, width_, height_);
  // Pixels per unit of tan(angle): the projection's y scale (the length of the view-projection's
  // second row, the view being a rotation and a translation) times half the height.
  const float focal = 0.5f * float(height_) *
                      glm::length(glm::vec3(view_projection[0][1], view_projection[1][1], view_projection[2][1]));
  glDisable(GL_CULL_FACE);  // cards are two-sided; closed meshes hide their back faces by depth
  materials_.bind_storage(NU_DISPLAY_BIND_MATERIALS);
  radiance_.bind_storage(NU_DISPLAY_BIND_RADIANCE);  // a card corner's back: its next point

  // 1. Opaque surfaces; the background is the scene's background radiance, infinitely far.
  glBindFramebuffer(GL_FRAMEBUFFER, t.opaque_fbo);
  const glm::vec4 clear(scene_.background, 1e30f);
  glClearBufferfv(GL_COLOR, 0, glm::value_ptr(clear));
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  draw_opaque(view_projection, eye, focal);
  glDisable(GL_DEPTH_TEST);

  // 2. See-through crossings, in any order (additive), each clamped to the opaque surface.
  glBindFramebuffer(GL_FRAMEBUFFER, t.see_through_fbo);
  const float zero[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferfv(GL_COLOR, 1, zero);
  if (see_through_count_ > 0) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    draw_volumes(see_through_, see_through_elements_.id(), see_through_count_, view_projection, eye);
    glDisable(GL_BLEND);
  }

  // 2b. Clouds into their own targets, then their blur by depth, along x and then y; all of it only
  // within the clouds' box on screen, a blur's reach wider (`box`; the targets are cleared a second
  // reach wider, what the second direction reads), which the composite alone reads.
  const glm::ivec4 bounds = screen_bounds(view_projection, cloud_corners_, width_, height_);
  const glm::ivec4 box = scissor_box(bounds, 9, width_, height_);
  const bool clouds = box.z > 0 && box.w > 0;
  if (clouds) {
    const glm::ivec4 cleared = scissor_box(bounds, 17, width_, height_);
    glEnable(GL_SCISSOR_TEST);
    glScissor(cleared.x, cleared.y, cleared.z, cleared.w);
    const float far[4] = {1e30f, 0, 0, 0};
    glBindFramebuffer(GL_FRAMEBUFFER, t.cloud_fbo);
    glClearBufferfv(GL_COLOR, 0, zero);
    glClearBufferfv(GL_COLOR, 1, zero);
    glClearBufferfv(GL_COLOR, 2, far);
    for (const GLuint fbo : {t.blur_x_fbo, t.blur_y_fbo}) {
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      glClearBufferfv(GL_COLOR, 0, zero);
      glClearBufferfv(GL_COLOR, 1, far);
    }
    glScissor(box.x, box.y, box.z, box.w);
    glBindFramebuffer(GL_FRAMEBUFFER, t.cloud_fbo);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glBlendEquationi(2, GL_MIN);  // the nearest crossing
    draw_volumes(cloud_, cloud_elements_.id(), cloud_count_, view_projection, eye);
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);

    cloud_blur_.use();
    glUniform1f(glGetUniformLocation(cloud_blur_.id(), "u_focal"), focal);
    glUniform1f(glGetUniformLocation(cloud_blur_.id(), "u_softness"), std::max(0.0f, cloud_look_.softness_m));
    const struct {
      GLuint fbo, source, near;
      int step_x, step_y, first;
    } directions[] = {{t.blur_x_fbo, t.cloud_glow, t.cloud_near, 1, 0, 1}, {t.blur_y_fbo, t.blur_x, t.near_x, 0, 1, 0}};
    for (const auto& d : directions) {
      glBindFramebuffer(GL_FRAMEBUFFER, d.fbo);
      const GLuint inputs[] = {d.source, t.cloud_tau, d.near, t.cloud_near, t.opaque};
      const char* names[] = {"u_source", "u_tau", "u_near", "u_near_raw", "u_opaque"};
      for (int i = 0; i < 5; ++i) {
        glActiveTexture(GL_TEXTURE0 + i);
        glBindTexture(GL_TEXTURE_2D, inputs[i]);
        glUniform1i(glGetUniformLocation(cloud_blur_.id(), names[i]), i);
      }
      glUniform2i(glGetUniformLocation(cloud_blur_.id(), "u_step"), d.step_x, d.step_y);
      glUniform1i(glGetUniformLocation(cloud_blur_.id(), "u_first"), d.first);
      glBindVertexArray(empty_vao_);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glBindVertexArray(0);
    }
    glDisable(GL_SCISSOR_TEST);
  }

  // 3. Composite into the HDR image, and the log luminance whose mipmaps average it.
  glBindFramebuffer(GL_FRAMEBUFFER, t.hdr_fbo);
  composite_.use();
  const GLuint inputs[] = {t.opaque, t.glow, t.tau, t.blur_y, t.near_y, t.cloud_tau};
  const char* names[] = {"u_opaque", "u_glow", "u_tau", "u_cloud", "u_cloud_near", "u_cloud_tau"};
  for (int i = 0; i < 6; ++i) {
    glActiveTexture(GL_TEXTURE0 + i);
    glBindTexture(GL_TEXTURE_2D, inputs[i]);
    glUniform1i(glGetUniformLocation(composite_.id(), names[i]), i);
  }
  glUniform1f(glGetUniformLocation(composite_.id(), "u_focal"), focal);
  glUniform1f(glGetUniformLocation(composite_.id(), "u_feather"), std::clamp(cloud_look_.feather, 0.0f, 1.0f));
  glUniform1f(glGetUniformLocation(composite_.id(), "u_noise_size"), std::max(1e-3f, cloud_look_.noise_size_m));
  glUniform4i(glGetUniformLocation(composite_.id(), "u_cloud_box"), box.x, box.y, clouds ? box.x + box.z : 0,
              box.y + box.w);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);

  if (exposure.fixed > 0) {
    exposure_ = exposure.fixed;
  } else {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, t.luminance);
    glGenerateMipmap(GL_TEXTURE_2D);
    const int top = int(std::floor(std::log2(std::max(width_, height_))));
    float mean[2] = {};
    glGetTexImage(GL_TEXTURE_2D, top, GL_RG, GL_FLOAT, mean);
    // The mean over lit pixels (exposure.h): an unlit frame keeps the exposure.
    const float target = key_exposure(LogLuminance{mean[0], mean[1]}, exposure.key).value_or(exposure_);
    if (!adapted_ || !(exposure.adaptation_s > 0)) {
      exposure_ = target;
    } else {
      // Adapt in log space, as the eye does.
      const double k = 1.0 - std::exp(-dt_s / exposure.adaptation_s);
      exposure_ = float(std::exp2(std::log2(exposure_) + k * (std::log2(target) - std::log2(exposure_))));
    }
    if (!std::isfinite(exposure_) || exposure_ <= 0) exposure_ = 1.0f;
    adapted_ = true;
  }

  // 4. Tone map.
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  tonemap_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, t.hdr);
  glUniform1i(glGetUniformLocation(tonemap_.id(), "u_hdr"), 0);
  glUniform1f(glGetUniformLocation(tonemap_.id(), "u_exposure"), exposure_);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  timer.end();
  gpu_ms_ = timer.elapsed_ms();
}

std::vector<std::uint8_t> DisplayPass::render_to_pixels(const glm::mat4& view_projection, const glm::vec3& eye,
                                                        double dt_s, const ExposureSettings& exposure) {
  render(view_projection, eye, dt_s, exposure, targets_->ldr_fbo);
  return read_pixels_rgb(targets_->ldr_fbo, width_, height_);
}

}  // namespace nusselt::render
