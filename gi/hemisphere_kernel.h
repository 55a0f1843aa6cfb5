// The hemisphere view kernel (shaders/gi/hemisphere_view.comp) on the C++ side: one compiled
// program per resolution and coverage mode, and one pass over a set of views, dispatched in
// chunks so that no single submission runs long (a GPU watchdog, or llvmpipe's latency).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/gl/buffer.h"
#include "engine/gl/buffer_texture.h"
#include "engine/gl/shader_program.h"
#include "shaders/gpu_layout.h"
#include "engine/scene/flatten.h"

namespace nusselt::gi {

enum class Coverage { Area, Point };  // NU_COVERAGE_AREA, NU_COVERAGE_POINT

// The default of KernelConfig::lod_pixels (chosen on bench_accuracy, BENCHMARKS.md).
inline constexpr float kDefaultLodPixels = 1.0f;

struct KernelConfig {
  int resolution = 32;  // 8, 16, 32 or 64
  Coverage coverage = Coverage::Area;
  // The NU_TRANSMITTANCE variant, for scenes with see-through materials (uses_transmittance).
  bool transmittance = false;
  // The NU_CAPTURE variant: every view also writes its pixels' radiance (R x R vec4, w = 1 inside
  // the disk) to the capture buffer, for showing one view enlarged (the game's overlay).
  bool capture = false;
  // Refinement by error seen from the view: a triangle is refined where its level's geometric
  // error would span more than this many pixels of this view's resolution (levels store the
  // distance at which it spans one pixel of an R = 32 view). Larger: coarser cuts.
  float lod_pixels = kDefaultLodPixels;
  // One walk per view: the walk records the cut (NU_CUT_SLOTS_PER_THREAD triangles per
  // invocation) and the passes draw the record. false: every pass walks the cut (the kernel's
  // path for a cut too large to record, taken by every view), for tests that compare the two.
  bool record_cut = true;
  // NU_SHARP_EMITTERS: opaque emitters are shaded from samples below the pixel lattice, their
  // partial occlusion exact to a fraction of a percent at every R up to 32
  // (shaders/gi/sharp_emitters.glsl); off, from the pixels they win. Off by default while it
  // costs 1.1-1.45x a view (BENCHMARKS.md).
  bool sharp_emitters = false;
  // NU_PROFILE_STAGE, for timing each pass (0 walk only ... 4 the whole kernel, the default);
  // below 4 the output is not the irradiance.
  int profile_stage = 4;
  // Views each workgroup of a dispatch renders, 1 to max_views_per_group(resolution); 0: by the
  // device, that many on a CPU rasterizer (each workgroup it starts has a fixed cost) and 1 on a
  // GPU (whose many cores want many workgroups; gl/renderer_kind.h). The views' results do not
  // depend on it, bit for bit.
  int views_per_group = 0;
  // NU_TEXEL_TABLES: the kernel reads the point, triangle, radiance, material and child-range
  // tables through buffer textures (texel fetches) instead of as storage buffers, the same bits
  // either way. On llvmpipe a storage-buffer read at a varying address is a loop over the SIMD
  // lanes and a texel fetch one gather: about a fifth of a valley view (BENCHMARKS.md). The
  // winner table (scratch the kernel writes and reads) is then an image buffer too. false:
  // storage buffers, as the Python harness reads them, for tests that compare the two.
  bool texel_tables = true;
  // The views leave out the suns' triangles (the materials KernelBuffers::sun_materials names)
  // and add the sun pass's exact light per point instead (gi/sun_light_pass.h; u_sun_count in the
  // kernel): a low sun shares the views' horizon pixels with what may hide it, and no view
  // resolution resolves it.
  bool sun_light = false;
};

// Views one workgroup may render in one dispatch at resolution R: NU_MAX_VIEWS_PER_GROUP, but one
// at R = 64. Its lists hold 192 entries and overflow on fine cuts, and an overflowing round is
// decided again up to NU_LOD_TIGHTENINGS + 1 times: such a view alone takes more than half of
// llvmpipe's 65,535 loop iterations per invocation, so a second view in its workgroup stopped
// short and came out black (Lod.AnOverflowingListKeepsTheRefinementsNearestTheView at two views
// a workgroup: every second view).
std::uint32_t max_views_per_group(int resolution);

// Whether a scene's materials need the NU_TRANSMITTANCE variant: any transparent sheet, cloud or
// atmosphere. Other scenes get the kernel without it and never pay for it (docs/see-through.md).
bool uses_transmittance(const scene::FlatScene& scene);

// The buffers a pass reads and writes, bound to the kernel's bindings 0-11 and 13 (the kernel owns
// the scratch tables of bindings 14 and 16: the recorded cuts and the pixels' winners).
struct KernelBuffers {
  const gl::Buffer* points;        // GpuPoint per point
  const gl::Buffer* triangles;     // GpuTriangle, every level of every instance
  const gl::Buffer* materials;     // GpuMaterial
  const gl::Buffer* radiance_in;   // vec4 per point: what each point sends out now
  const gl::Buffer* views;         // uint per view: the points to render
  const gl::Buffer* irradiance;    // vec4 per point, written for the rendered points
  const gl::Buffer* radiance_out;  // vec4 per point, written for the rendered points
  const gl::Buffer* stats;         // GpuViewStats per view
  const gl::Buffer* nudges;        // vec4 per point: the view origin's move into its triangles
  const gl::Buffer* children;      // GpuChildRange per triangle
  const gl::Buffer* levels;        // GpuLodLevel
  const gl::Buffer* roots;         // uvec2 (first, count << 16 | level): where each view's LOD walk starts
  std::uint32_t root_count;
  std::uint32_t see_through_root_count;  // the first roots: instances with see-through materials
  const gl::Buffer* capture = nullptr;   // binding 12, the capture variant only: R x R vec4
  const gl::Buffer* nodes = nullptr;     // binding 13: GpuClusterNode, the view hierarchy the roots may enter
  // With KernelConfig::sun_light only: vec4 per point, the suns' direct irradiance (texture unit
  // NU_UNIT_SUN_LIGHT), and the suns' material indices (at most NU_MAX_SUNS).
  const gl::Buffer* sun_light = nullptr;
  std::vector<std::uint32_t> sun_materials;
};

// The view hierarchy's nodes as a GPU table (one unused node when the scene has none).
gl::Buffer cluster_node_table(const scene::FlatScene& scene);

// What the kernel multiplies the levels' refinement distances by (u_lod_scale): min(R, 16) / 32 /
// lod_pixels.
float lod_scale(const KernelConfig& config);

class HemisphereKernel {
 public:
  // Compiles the kernel; throws ShaderError, or std::invalid_argument for a bad resolution.
  explicit HemisphereKernel(const KernelConfig& config);

  // Renders views [first, first + count) of `buffers.views`, `chunk` views per dispatch (one
  // workgroup per views_per_group() views, at most NU_KERNEL_GROUPS, each looping over its share,
  // and at most max_views_per_group(R) views per workgroup: a larger chunk is dispatched in parts).
  // Each dispatch is flushed to the GPU before the next is recorded.
  void run(const KernelBuffers& buffers, std::uint32_t first, std::uint32_t count, std::uint32_t chunk,
           const glm::vec3& background, float origin_offset) const;

  // Renders the views of `buffers.views` the GPU counted: the uint at `count_offset` in `counts`
  // is the number of views; slice s, views [s, s + 1) * slice_views() of them, is one
  // indirect dispatch whose group count is the uvec3 at 12 s bytes in `slices` (at most
  // NU_KERNEL_GROUPS, zero for a slice beyond the count; the caller sizes them for
  // views_per_group() views a workgroup). `slice_count` slices are dispatched.
  void run_indirect(const KernelBuffers& buffers, const gl::Buffer& counts, GLintptr count_offset,
                    const gl::Buffer& slices, std::uint32_t slice_count, const glm::vec3& background,
                    float origin_offset) const;

  const KernelConfig& config() const { return config_; }
  // KernelConfig::views_per_group, resolved for the device the kernel was compiled on.
  std::uint32_t views_per_group() const { return views_per_group_; }
  // Views one indirect dispatch (a slice) renders at most: NU_KERNEL_GROUPS workgroups of
  // max_views_per_group(resolution) views (NU_KERNEL_SLICE_VIEWS below R = 64).
  std::uint32_t slice_views() const { return NU_KERNEL_GROUPS * max_views_per_group(config_.resolution); }

 private:
  void bind(const KernelBuffers& buffers, const glm::vec3& background, float origin_offset) const;
  // Grows the scratch tables to `groups` workgroups' shares and binds them: the recorded cuts and
  // the shade pass's lists (binding 14), the pixels' winners (binding 16).
  void bind_scratch(std::uint32_t groups) const;

  KernelConfig config_;
  gl::ShaderProgram program_;
  std::uint32_t cut_slots_;  // record entries per invocation (u_cut_slots)
  std::uint32_t views_per_group_;
  mutable gl::Buffer cut_table_, winner_table_;
  // The texel views of the point, triangle, radiance, material and child-range tables (texture
  // units 0 to 4) and of the node, root and level tables (units 6 to 8).
  mutable gl::BufferTexture point_texels_, triangle_texels_, radiance_texels_, material_texels_, child_texels_;
  mutable gl::BufferTexture node_texels_, root_texels_, level_texels_;
  // The winner table as an image (image unit 0), read and written with imageLoad and imageStore.
  mutable gl::BufferTexture winner_texels_;
  mutable std::uint32_t scratch_groups_ = 0;
  GLint view_base_, view_count_, view_count_slot_, cut_slots_uniform_, root_count_, see_through_root_count_,
      background_, origin_offset_, lod_scale_, sun_materials_, sun_count_;
  mutable gl::BufferTexture sun_light_texels_;
};

// Pixel centres inside the disk of an R x R view (NU_DISK_PIXELS_R).
std::uint32_t disk_pixels(int resolution);



// Metres between a point and its view origin along the normal (shaders/gi/view_frame.glsl).
inline constexpr float kDefaultOriginOffset = scene::kViewOriginOffset;

}  // namespace nusselt::gi
