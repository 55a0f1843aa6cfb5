// The GPU update scheduler (docs/scheduler.md): which points to relight each frame, within a
// budget of views, and the per-point tables the display and the next frame read.
//
// Every frame, on the GPU (shaders/gi/schedule/, one pass per file, in this order):
//  1. begin: reset the counters and histograms.
//  2. levels: each point's lighting level from its distance to the player camera (far meshes are
//     lit on a coarser level, gi/lighting_lod.h, beyond its GpuLodLevel::lighting_distance: where
//     its geometry refines, or nearer for foliage stand-ins), whether it is in the view frustum, whether its
//     inputs changed, and whose views the chosen level needs (the point, or its source triangle's
//     corners). Inputs change per region (gi/change_regions.h): a point wakes when a view of the
//     last frame changed its point beyond the tolerance in a region the point's last view walked
//     into, when points it saw moved, when moved points are now above its horizon, when it moved
//     itself, or when the caller says everything changed.
//  3. priority: a class per needed, changed point from the frames it waited, the screen share of
//     its lighting (its level's footprint over its squared distance), whether it is on screen and
//     whether it was lit since the lights moved; a histogram of the classes.
//  4. select: the class where the budget runs out (in views, and in milliseconds of kernel time
//     when asked: the views the last frames' time per view allows); the overdue class (waited its
//     staleness bound, which grows with distance when asked) is always taken, so that no point
//     waits longer than its bound; a time budget replaces the bound.
//  5-7. count, scan, emit: the queue of views in point order, by prefix sums (deterministic).
//  Then the hemisphere kernel, dispatched indirectly on the queue.
//  8. apply: the new irradiance becomes each rendered point's lit value, and the regions its view
//     walked into its `seen`; a change beyond the tolerance marks the regions it affects changed
//     for the next frame (bounces propagate that way).
//  9. resolve: each point's irradiance at its level, the radiance L = Le + albedo E / pi that
//     the next frame's views see, and the displayed radiance blended towards it over time.
// When nothing moves, after the last change has settled, the queue is empty: nothing is relit.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gi/gpu_scene.h"
#include "gi/hemisphere_kernel.h"
#include "gi/sun_light_pass.h"
#include "engine/gl/buffer.h"
#include "engine/gl/shader_program.h"
#include "engine/scene/flatten.h"

namespace nusselt::gi {

struct SchedulerConfig {
  int resolution = 16;            // of the hemisphere views (8, 16, 32, 64)
  Coverage coverage = Coverage::Area;
  std::uint32_t max_wait = 120;   // frames: no needed point waits longer (the staleness bound)...
  // ... within this distance of the camera (metres; 0: anywhere); farther, the bound grows with
  // the distance, max_wait * d / wait_distance: far points' updates come less often.
  float wait_distance = 0.0f;
  float blend_time_s = 0.25f;     // displayed radiance moves 1 - 1/e of the way in this time (0: at once)
  float lod_scale = 1.0f;         // multiplies each level's lighting distance
  float near_distance = 100.0f;   // metres at which distance halves a point's priority
  float offscreen_weight = 0.0625f;  // priority factor of points outside the view frustum
  float tolerance = 1e-3f;        // relative irradiance change that counts as an input change
  float origin_offset = kDefaultOriginOffset;
  bool lod = true;                // the kernel's own LOD selection per view
  bool sharp_emitters = false;    // KernelConfig::sharp_emitters: emitters shaded below the pixel lattice
  int views_per_group = 0;        // KernelConfig::views_per_group (0: by the device)
  float lod_pixels = kDefaultLodPixels;  // KernelConfig::lod_pixels: the views' refinement tolerance
  // Where the scene has suns: each frame's views leave them out and the sun pass lights the
  // queued points from them (KernelConfig::sun_light, gi/sun_light_pass.h); false: the views
  // draw them.
  bool sun_light = true;
};

struct FrameInput {
  glm::vec3 camera{0.0f};          // the player's eye, world space
  glm::mat4 view_projection{1.0f}; // of the player camera (for the frustum)
  std::uint32_t budget = 256;      // views this frame (the overdue ones are taken beyond it)
  // GI time this frame, milliseconds (0: no limit): the schedule passes and the kernel. At most
  // the views (at least one) the last frames' time per view allows (their schedule and kernel
  // time over their views: the passes' fixed part counts in, so frames converge on the budget),
  // and at most `budget`. A time budget replaces the staleness bound: every point is taken by
  // priority, in which the frames it waited weigh, and none is overdue.
  double budget_ms = 0.0;
  // Everything may have changed (an emitter changed its emission, the scene was edited): every
  // point wakes. Points moved with set_points need not say so: they wake what they concern.
  bool lights_moved = false;
  // Only what the view frustum shows needs light this frame: the points in it and their levels'
  // sources. For a warm start: every view of a frame sees the light as it was before the frame
  // (the Jacobi step), so lighting the points out of view changes nothing the frame shows; they
  // follow by priority in the next frames.
  bool visible_only = false;
  double dt_s = 1.0 / 60.0;        // frame time, for blending
};

struct FrameStats {
  std::uint32_t frame = 0;
  std::uint32_t queued = 0;           // views rendered this frame
  std::uint32_t needed = 0;           // points whose lighting the chosen levels need
  std::uint32_t waiting = 0;          // of those, with changed inputs
  std::uint32_t overdue = 0;          // taken because they reached the staleness bound
  std::uint32_t visible = 0;          // needed points in the view frustum
  std::uint32_t visible_pending = 0;  // of those, not lit since the lights last moved
  bool changed = false;               // some view changed its point beyond the tolerance
  std::uint32_t regions_changed = 0;  // regions those changes affect (of NU_CHANGE_REGIONS)
  std::uint32_t budget = 0;           // the views this frame's budget allowed (budget_ms included)
  std::array<std::uint32_t, NU_STALENESS_BINS> staleness{};  // waiting points by frames waited
  double schedule_ms = 0, kernel_ms = 0, resolve_ms = 0;   // GPU time of the phases
};

class UpdateScheduler {
 public:
  // Uploads the scene's tables; needs a current GL 4.3 context. Every point starts unlit (E = 0,
  // L = Le) with changed inputs.
  UpdateScheduler(const scene::FlatScene& scene, const SchedulerConfig& config);
  ~UpdateScheduler();

  // One frame: schedule, render the queued views, apply, resolve. Reads the counters back.
  FrameStats update(const FrameInput& input);

  // New world-space points for [first, first + count) (a moving sun). The next update wakes the
  // points whose last view walked into where they were, those that now have them above their
  // horizon, and the moved points themselves; more than NU_MAX_MOVES_PER_FRAME moves in a frame
  // wake every point.
  void set_points(std::uint32_t first, const std::vector<gpu::GpuPoint>& points);
  // The view hierarchy's nodes refitted to moved points (scene::refit_cluster_tree), as many as
  // the scene's tree has.
  void set_cluster_nodes(const std::vector<gpu::GpuClusterNode>& nodes);
  // Where the suns are from now on (the scene's time, seconds) for the sun pass: the points
  // relit from the next update on see them there. Call it with set_points of the suns' meshes.
  void set_sun_time(double time);

  // Recompiles the kernel at another resolution (the overlay's control).
  void set_resolution(int resolution);
  const SchedulerConfig& config() const { return config_; }
  std::uint32_t frame() const { return frame_; }

  // Renders one point's view with the capture kernel: R x R radiance, w = 1 inside the disk.
  std::vector<glm::vec4> capture_view(std::uint32_t point);

  const gl::Buffer& points() const { return gpu_.points; }
  const gl::Buffer& display() const { return display_; }        // vec4 L per point, blended
  std::vector<glm::vec4> read_irradiance() const;                // resolved E per point
  std::vector<glm::vec4> read_display() const;
  std::vector<gpu::GpuPointState> read_states() const;

 private:
  struct Passes;
  struct Move {  // one set_points since the last update
    std::uint32_t first = 0, count = 0;
    glm::vec4 bounds{0.0f};  // of the points' new positions: centre, radius
  };
  void bind_tables() const;
  // The views budget_ms allows at the measured time per view (0xffffffff: no time budget).
  std::uint32_t views_in_time(const FrameInput& input) const;

  const scene::FlatScene& scene_;
  SchedulerConfig config_;
  std::uint32_t point_count_ = 0, block_count_ = 0, frame_ = 0, lights_changed_frame_ = 0;
  // The kernel's slices of HemisphereKernel::slice_views() views: enough for every point to be
  // queued (set with the resolution).
  std::uint32_t slice_count_ = 0;
  std::vector<glm::uvec2> shown_;   // per point: ChangeRegions::shown
  std::vector<Move> moves_;
  glm::uvec2 moved_regions_{0u};    // regions whose views saw the moved points
  float origin_slack_ = 0.0f;       // metres: how far a view origin may lie from its point
  double ms_per_view_ = 0.0;        // schedule and kernel time per view, smoothed (0: none yet)
  std::unique_ptr<Passes> passes_;
  std::unique_ptr<HemisphereKernel> kernel_, capture_kernel_;
  std::unique_ptr<SunLightPass> sun_pass_;  // null: the views draw the suns (SchedulerConfig::sun_light)
  gl::Buffer sun_light_;                    // vec4 per point: the suns' E when it was last lit
  // The kernel's buffers for this frame's views: the scene's, the scheduler's, the suns'.
  KernelBuffers kernel_buffers(const gl::Buffer& views, const gl::Buffer* capture = nullptr) const;
  GpuScene gpu_;  // the scene's tables, for the kernel and the passes alike
  gl::Buffer point_lods_, sources_, states_, marks_, counters_, blocks_, queue_, lit_, fresh_, irradiance_, radiance_,
      display_, slices_, view_stats_;
  gl::Buffer scratch_radiance_, capture_;
};

}  // namespace nusselt::gi
