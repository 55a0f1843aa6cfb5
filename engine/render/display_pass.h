// The game's display (README.md, "Architecture notes"): a vertex-lit pass over every mesh from the
// per-point radiance the GI computed, HDR throughout, see-through materials composited by the
// kernel's own rule, then exposure (fixed, or adapted to the frame's mean log luminance) and a
// filmic tone map to sRGB. Shaders in shaders/display/.
//  1. opaque: radiance and eye distance into an RGBA32F target (the sun, 1e7 W/(m^2 sr), must
//     not overflow a half float); the meshes' levels of detail cut each frame within a pixel
//     error, with skirts that close the cracks between levels (render/display_lod.h), or their
//     finest levels whole;
//  2. see-through: sheets and the atmosphere summed additively into the glow and optical-depth
//     targets;
//  2b. clouds: the same into targets of their own with their nearest distance, then blurred by
//     depth (a softness in metres at the cloud's distance, along x then y) and feathered with
//     noise at the silhouette (seed 000, after Sea of Thieves; CloudLook);
//  3. composite: opaque * exp(-tau) + glow * (1 - exp(-tau)), the clouds over it, log luminance in
//     alpha, mipmapped;
//  4. tone map into the target framebuffer (the window's, or an RGBA8 one read back headless).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/gl/buffer.h"
#include "engine/gl/shader_program.h"
#include "engine/render/display_lod.h"
#include "engine/render/exposure.h"
#include "engine/scene/flatten.h"

namespace nusselt::render {

struct ExposureSettings {
  float fixed = 0.0f;         // > 0: this exposure; 0: automatic
  float key = kDisplayKey;    // automatic: the key of the frame's log mean (exposure.h)
  float adaptation_s = 0.5f;  // automatic: the eye adapts 1 - 1/e of the way in this time
};

// How the display softens clouds (their GI is the kernel's, untouched): a Gaussian blur of
// `softness_m` metres at the cloud's distance (at most 8 pixels), and value noise of cells
// `noise_size_m` at that distance moving the silhouette's alpha by up to `feather` of what the blur
// changed there. softness 0: the clouds' exact optical depth, as every other volume.
struct CloudLook {
  float softness_m = 20.0f;
  float feather = 0.5f;
  float noise_size_m = 40.0f;
};

// What the last frame's opaque pass drew.
struct DisplayDrawStats {
  std::uint32_t triangles = 0;  // opaque triangles
  std::uint32_t skirts = 0;     // crack-closing edges (two triangles each)
  double cut_ms = 0;            // CPU time of the cut
};

class DisplayPass {
 public:
  // `points` (GpuPoint per point) and `radiance` (vec4 per point) are read as vertex attributes
  // every frame; both must outlive the pass. Needs a current GL 4.3 context.
  DisplayPass(const scene::FlatScene& scene, const gl::Buffer& points, const gl::Buffer& radiance, int width,
              int height);
  ~DisplayPass();
  DisplayPass(const DisplayPass&) = delete;
  DisplayPass& operator=(const DisplayPass&) = delete;

  void resize(int width, int height);
  // Renders the frame into `framebuffer` (0: the window's), `dt_s` after the last one.
  void render(const glm::mat4& view_projection, const glm::vec3& eye, double dt_s, const ExposureSettings& exposure,
              GLuint framebuffer);
  // Renders into the pass's own RGBA8 target and reads it back: rows top to bottom, RGB.
  std::vector<std::uint8_t> render_to_pixels(const glm::mat4& view_projection, const glm::vec3& eye, double dt_s,
                                             const ExposureSettings& exposure);

  // Display levels of detail: the opaque meshes' levels cut each frame so that no drawn surface is
  // more than `pixels` from the finest one on screen (render/display_lod.h; 1 by default); 0
  // draws every finest level whole. `skirts` false leaves the cracks between levels open (to see
  // them). Throws std::invalid_argument unless 0 <= pixels <= 64.
  void set_lod_error(float pixels, bool skirts = true);
  float lod_error() const { return lod_error_px_; }
  const DisplayDrawStats& draw_stats() const { return draw_stats_; }
  // The scene's points of `instance` moved (a sun): the cut's bounds follow them. The points
  // buffer given at construction must hold them too.
  void points_moved(const scene::FlatInstance& instance) { lod_.refit(scene_, instance); }
  // The last frame's distance from the eye per pixel (1e30 where nothing opaque is), rows bottom to
  // top, for tests.
  std::vector<float> read_eye_distances() const;

  void set_cloud_look(const CloudLook& look) { cloud_look_ = look; }
  const CloudLook& cloud_look() const { return cloud_look_; }

  int width() const { return width_; }
  int height() const { return height_; }
  float exposure() const { return exposure_; }  // applied to the last frame
  double gpu_ms() const { return gpu_ms_; }     // of the last frame

 private:
  struct Targets;
  void draw_meshes(GLuint elements, GLsizei count) const;
  // A pass of see-through crossings (additive, clamped to the opaque surface's distance).
  void draw_volumes(const gl::ShaderProgram& program, GLuint elements, GLsizei count,
                    const glm::mat4& view_projection, const glm::vec3& eye) const;

  void draw_opaque(const glm::mat4& view_projection, const glm::vec3& eye, float focal);

  const scene::FlatScene& scene_;
  const gl::Buffer& points_;
  const gl::Buffer& radiance_;  // per point: what the display shows (a card's back face: its backs')
  int width_ = 0, height_ = 0;
  float exposure_ = 1.0f;
  bool adapted_ = false;
  double gpu_ms_ = 0;
  CloudLook cloud_look_;
  float lod_error_px_ = 1.0f;
  bool skirts_ = true;
  DisplayLod lod_;
  DisplayCut cut_;
  DisplayDrawStats draw_stats_;
  gl::Buffer cut_elements_, skirt_corners_;  // the cut's, grown as needed
  std::vector<glm::vec3> cloud_corners_;  // of the clouds' finest triangles (the blur runs where they project)
  gl::ShaderProgram opaque_, skirt_, see_through_, cloud_, cloud_blur_, composite_, tonemap_;
  gl::Buffer materials_, opaque_elements_, see_through_elements_, cloud_elements_;
  GLsizei opaque_count_ = 0, see_through_count_ = 0, cloud_count_ = 0;
  GLuint vao_ = 0, empty_vao_ = 0;
  std::unique_ptr<Targets> targets_;
};

}  // namespace nusselt::render
