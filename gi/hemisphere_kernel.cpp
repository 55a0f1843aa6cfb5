// Compiling and dispatching the hemisphere view kernel.
#include "gi/hemisphere_kernel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/gl/renderer_kind.h"

namespace nusselt::gi {

HemisphereKernel::HemisphereKernel(const KernelConfig& config) : config_(config) {
  const int r = config.resolution;
  if (std::find(std::begin(gpu::kViewResolutions), std::end(gpu::kViewResolutions), r) == std::end(gpu::kViewResolutions))
    throw std::invalid_argument(fmt::format("view resolution {} is not one of {}", r, fmt::join(gpu::kViewResolutions, ", ")));
  if (config.profile_stage < 0 || config.profile_stage > 4)
    throw std::invalid_argument(fmt::format("profile stage {} is not one of 0 to 4", config.profile_stage));
  if (!(config.lod_pixels > 0) || !std::isfinite(config.lod_pixels))
    throw std::invalid_argument(fmt::format("LOD error of {} pixels: expected a positive number", config.lod_pixels));
  const std::uint32_t most_views = max_views_per_group(r);
  if (config.views_per_group < 0 || config.views_per_group > int(most_views))
    throw std::invalid_argument(fmt::format("{} views per workgroup: expected 0 (by the device) to {} at R = {}",
                                            config.views_per_group, most_views, r));
  views_per_group_ = config.views_per_group > 0 ? std::uint32_t(config.views_per_group)
                     : gl::current_renderer_is_cpu() ? most_views
                                                     : 1u;
  program_ = gl::ShaderProgram::compute(
      "gi/hemisphere_view.comp",
      {{"NU_VIEW_RES", std::to_string(r)},
       {"NU_COVERAGE", config.coverage == Coverage::Area ? "NU_COVERAGE_AREA" : "NU_COVERAGE_POINT"},
       {"NU_TRANSMITTANCE", config.transmittance ? "1" : "0"},
       {"NU_CAPTURE", config.capture ? "1" : "0"},
       {"NU_SHARP_EMITTERS", config.sharp_emitters ? "1" : "0"},
       {"NU_TEXEL_TABLES", config.texel_tables ? "1" : "0"},
       {"NU_PROFILE_STAGE", std::to_string(config.profile_stage)}});
  cut_slots_ = config.record_cut ? NU_CUT_SLOTS_PER_THREAD : 0;
  view_base_ = glGetUniformLocation(program_.id(), "u_view_base");
  view_count_ = glGetUniformLocation(program_.id(), "u_view_count");
  view_count_slot_ = glGetUniformLocation(program_.id(), "u_view_count_slot");
  cut_slots_uniform_ = glGetUniformLocation(program_.id(), "u_cut_slots");
  root_count_ = glGetUniformLocation(program_.id(), "u_root_count");
  see_through_root_count_ = glGetUniformLocation(program_.id(), "u_see_through_root_count");
  background_ = glGetUniformLocation(program_.id(), "u_background");
  origin_offset_ = glGetUniformLocation(program_.id(), "u_origin_offset");
  lod_scale_ = glGetUniformLocation(program_.id(), "u_lod_scale");
  sun_materials_ = glGetUniformLocation(program_.id(), "u_sun_materials");
  sun_count_ = glGetUniformLocation(program_.id(), "u_sun_count");
}

void HemisphereKernel::bind(const KernelBuffers& b, const glm::vec3& background, float origin_offset) const {
  const std::pair<const gl::Buffer*, GLuint> bound[] = {
      {b.points, NU_BIND_POINTS},           {b.triangles, NU_BIND_TRIANGLES}, {b.materials, NU_BIND_MATERIALS},
      {b.radiance_in, NU_BIND_RADIANCE_IN}, {b.views, NU_BIND_VIEWS},         {b.irradiance, NU_BIND_IRRADIANCE_OUT},
      {b.radiance_out, NU_BIND_RADIANCE_OUT}, {b.stats, NU_BIND_STATS},       {b.nudges, NU_BIND_NUDGES},
      {b.children, NU_BIND_CHILDREN},       {b.levels, NU_BIND_LEVELS},       {b.roots, NU_BIND_ROOTS}};
  for (const auto& [buffer, binding] : bound) buffer->bind_storage(binding);
  if (!b.nodes) throw std::invalid_argument("the kernel needs the cluster node table (binding 13)");
  b.nodes->bind_storage(NU_BIND_NODES);
  if (config_.capture) {
    if (!b.capture) throw std::invalid_argument("the capture kernel needs a capture buffer");
    b.capture->bind_storage(NU_BIND_CAPTURE);
  }
  if (config_.texel_tables) {  // the units of the kernel's samplers (NU_TEXEL_TABLES)
    // Shaders before this dispatch may have written these tables as storage buffers (the last
    // bounce's radiance, the scheduler's resolve pass): texel fetches see such writes only after
    // this barrier.
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    point_texels_.bind(NU_UNIT_POINTS, *b.points, GL_RGBA32F, sizeof(glm::vec4));
    triangle_texels_.bind(NU_UNIT_TRIANGLES, *b.triangles, GL_RGBA32UI, sizeof(gpu::GpuTriangle));
    radiance_texels_.bind(NU_UNIT_RADIANCE_IN, *b.radiance_in, GL_RGBA32F, sizeof(glm::vec4));
    material_texels_.bind(NU_UNIT_MATERIALS, *b.materials, GL_RGBA32F, sizeof(glm::vec4));
    child_texels_.bind(NU_UNIT_CHILDREN, *b.children, GL_RGB32UI, sizeof(gpu::GpuChildRange));
    node_texels_.bind(NU_UNIT_NODES, *b.nodes, GL_RGBA32UI, sizeof(glm::uvec4));
    root_texels_.bind(NU_UNIT_ROOTS, *b.roots, GL_RG32UI, sizeof(glm::uvec2));
    static_assert(sizeof(gpu::GpuLodLevel) == 5 * sizeof(float), "the kernel reads a level as five R32F texels");
    level_texels_.bind(NU_UNIT_LEVELS, *b.levels, GL_R32F, sizeof(float));
  }
  if (config_.sun_light) {
    if (!b.sun_light) throw std::invalid_argument("a kernel with sun_light needs the sun pass's light per point");
    if (b.sun_materials.size() > NU_MAX_SUNS)
      throw std::invalid_argument(fmt::format("{} suns: the kernel leaves out at most {}", b.sun_materials.size(), NU_MAX_SUNS));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);  // the sun pass wrote it as a storage buffer
    sun_light_texels_.bind(NU_UNIT_SUN_LIGHT, *b.sun_light, GL_RGBA32F, sizeof(glm::vec4));
  }
  program_.use();
  GLuint materials[NU_MAX_SUNS] = {};  // none without sun_light: the views draw every triangle
  if (config_.sun_light) std::copy(b.sun_materials.begin(), b.sun_materials.end(), materials);
  glUniform4uiv(sun_materials_, 1, materials);
  glUniform1ui(sun_count_, config_.sun_light ? GLuint(b.sun_materials.size()) : 0u);
  glUniform1ui(root_count_, b.root_count);
  glUniform1ui(see_through_root_count_, b.see_through_root_count);
  glUniform3f(background_, background.x, background.y, background.z);
  glUniform1f(origin_offset_, origin_offset);
  glUniform1f(lod_scale_, lod_scale(config_));
  glUniform1ui(cut_slots_uniform_, cut_slots_);
}

void HemisphereKernel::bind_scratch(std::uint32_t groups) const {
  if (groups > scratch_groups_ || cut_table_.id() == 0) {
    const std::size_t shares = std::max<std::uint32_t>(groups, 1);
    // Per workgroup: the record, then as many entries for the shade pass's list, then (the sharp
    // variant) the emitters' occluder list (shaders/gi/sharp_emitters.glsl).
    const std::size_t occluders = config_.sharp_emitters ? NU_SHARP_OCCLUDERS : 0;
    cut_table_ = gl::Buffer(shares * (2 * NU_VIEW_THREADS * std::max<std::uint32_t>(cut_slots_, 1) + occluders) *
                            sizeof(gpu::GpuCutEntry));
    // Per workgroup: the pixels' winners, then the occluders' set-ups.
    winner_table_ = gl::Buffer(shares * (disk_pixels(config_.resolution) + occluders) * NU_WINNER_VEC4S *
                               sizeof(glm::vec4));
    scratch_groups_ = std::uint32_t(shares);
  }
  cut_table_.bind_storage(NU_BIND_CUTS);
  winner_table_.bind_storage(NU_BIND_WINNERS);
  if (config_.texel_tables) {  // NU_TEXEL_TABLES: the winner table as image unit 0 (its view on texture unit 5)
    winner_texels_.bind(NU_UNIT_WINNERS, winner_table_, GL_RGBA32F, sizeof(glm::vec4));
    winner_texels_.bind_image(NU_IMAGE_WINNERS, GL_RGBA32F, GL_READ_WRITE);
  }
}

std::uint32_t disk_pixels(int resolution) {
  switch (resolution) {
    case 8: return NU_DISK_PIXELS_8;
    case 16: return NU_DISK_PIXELS_16;
    case 32: return NU_DISK_PIXELS_32;
    case 64: return NU_DISK_PIXELS_64;
  }
  throw std::invalid_argument(
      fmt::format("view resolution {} is not one of {}", resolution, fmt::join(gpu::kViewResolutions, ", ")));
}

std::uint32_t max_views_per_group(int resolution) { return resolution == 64 ? 1u : NU_MAX_VIEWS_PER_GROUP; }

// Views finer than NU_LOD_FINEST_CUT_RES (16) keep its cut: an R = 64 view's shared-memory lists hold only 192
// entries, too few for a deeper cut of the valley (they overflow and draw coarse parents near the
// view point: 18 % mean error on bench_accuracy), and at R = 32 the deeper cut was no more
// accurate there, only slower (BENCHMARKS.md).
float lod_scale(const KernelConfig& config) {
  return float(std::min<int>(config.resolution, NU_LOD_FINEST_CUT_RES)) / 32.0f / config.lod_pixels;
}

void HemisphereKernel::run_indirect(const KernelBuffers& buffers, const gl::Buffer& counts, GLintptr count_offset,
                                    const gl::Buffer& slices, std::uint32_t slice_count, const glm::vec3& background,
                                    float origin_offset) const {
  if (count_offset % 4 != 0) throw std::invalid_argument("the view count must be a uint of the counts buffer");
  bind(buffers, background, origin_offset);
  bind_scratch(NU_KERNEL_GROUPS);
  counts.bind_storage(NU_BIND_VIEW_COUNT);
  glUniform1i(view_count_slot_, GLint(count_offset / 4));
  glUniform1ui(view_count_, slice_views());
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, slices.id());
  for (std::uint32_t s = 0; s < slice_count; ++s) {
    glUniform1ui(view_base_, s * slice_views());
    glDispatchComputeIndirect(GLintptr(s) * 3 * sizeof(std::uint32_t));
  }
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

void HemisphereKernel::run(const KernelBuffers& b, std::uint32_t first, std::uint32_t count, std::uint32_t chunk,
                           const glm::vec3& background, float origin_offset) const {
  if (chunk == 0) throw std::invalid_argument("chunk must be at least one view");
  bind(b, background, origin_offset);
  // A dispatch's views (a chunk, or fewer), views_per_group_ to a workgroup.
  const std::uint32_t dispatch_views = std::min(chunk, count);
  const std::uint32_t groups = std::min((dispatch_views + views_per_group_ - 1) / views_per_group_, NU_KERNEL_GROUPS);
  const std::uint32_t per_dispatch = std::min(chunk, groups * max_views_per_group(config_.resolution));
  bind_scratch(groups);
  cut_table_.bind_storage(NU_BIND_VIEW_COUNT);  // unread (u_view_count_slot < 0), but bound
  glUniform1i(view_count_slot_, -1);
  for (std::uint32_t done = 0; done < count; done += per_dispatch) {
    const std::uint32_t views = std::min(per_dispatch, count - done);
    glUniform1ui(view_base_, first + done);
    glUniform1ui(view_count_, views);
    glDispatchCompute(std::min(views, groups), 1, 1);
    glFlush();
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

bool uses_transmittance(const scene::FlatScene& scene) {
  return std::any_of(scene.materials.begin(), scene.materials.end(),
                     [](const gpu::GpuMaterial& m) { return m.kind >= NU_MATERIAL_TRANSPARENT; });
}

gl::Buffer cluster_node_table(const scene::FlatScene& scene) { return gl::Buffer::table(scene.cluster_tree.nodes); }


}  // namespace nusselt::gi
