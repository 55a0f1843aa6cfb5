// The update scheduler's host side: buffers, the order of the passes, the counters read back.
#include "gi/update_scheduler.h"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

#include "gi/change_regions.h"
#include "gi/lighting_lod.h"
#include "engine/gl/gpu_timer.h"

namespace nusselt::gi {
namespace {

GLint uniform(const gl::ShaderProgram& program, const char* name) {
  return glGetUniformLocation(program.id(), name);
}

// The counters block of shaders/gi/schedule/schedule_buffers.glsl: the counters, then the
// priority and staleness histograms (uints follow the struct's uints without padding).
struct CountersBlock {
  gpu::GpuScheduleCounters counters;
  std::uint32_t histogram[NU_PRIORITY_BUCKETS + NU_STALENESS_BINS];
};
static_assert(sizeof(CountersBlock) == sizeof(gpu::GpuScheduleCounters) + 4 * (NU_PRIORITY_BUCKETS + NU_STALENESS_BINS));

constexpr GLbitfield kBarrier = GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT;

}  // namespace

struct UpdateScheduler::Passes {
  gl::ShaderProgram begin = gl::ShaderProgram::compute("gi/schedule/schedule_begin.comp");
  gl::ShaderProgram levels = gl::ShaderProgram::compute("gi/schedule/schedule_levels.comp");
  gl::ShaderProgram priority = gl::ShaderProgram::compute("gi/schedule/schedule_priority.comp");
  gl::ShaderProgram select = gl::ShaderProgram::compute("gi/schedule/schedule_select.comp");
  gl::ShaderProgram count = gl::ShaderProgram::compute("gi/schedule/schedule_count.comp");
  gl::ShaderProgram scan = gl::ShaderProgram::compute("gi/schedule/schedule_scan.comp");
  gl::ShaderProgram emit = gl::ShaderProgram::compute("gi/schedule/schedule_emit.comp");
  gl::ShaderProgram apply = gl::ShaderProgram::compute("gi/schedule/schedule_apply.comp");
  gl::ShaderProgram resolve = gl::ShaderProgram::compute("gi/schedule/schedule_resolve.comp");
};

UpdateScheduler::UpdateScheduler(const scene::FlatScene& scene, const SchedulerConfig& config)
    : scene_(scene), config_(config), gpu_(scene, config.lod) {
  if (config.max_wait < 1) throw std::invalid_argument("the staleness bound must be at least one frame");
  if (!(config.blend_time_s >= 0)) throw std::invalid_argument("the blend time must be >= 0");
  if (!(config.lod_scale > 0) || !(config.near_distance > 0) || !(config.offscreen_weight > 0))
    throw std::invalid_argument("lod scale, near distance and off-screen weight must be > 0");
  if (!(config.tolerance >= 0)) throw std::invalid_argument("the change tolerance must be >= 0");
  if (!(config.wait_distance >= 0)) throw std::invalid_argument("the wait distance must be >= 0");
  point_count_ = static_cast<std::uint32_t>(scene.points.size());
  block_count_ = (point_count_ + NU_SCHEDULE_GROUP - 1) / NU_SCHEDULE_GROUP;
  passes_ = std::make_unique<Passes>();
  if (config.sun_light && !scene.suns.empty()) {
    sun_pass_ = std::make_unique<SunLightPass>(scene, scene.time);
    sun_light_ = gl::Buffer::table(std::vector<glm::vec4>(point_count_, glm::vec4(0.0f)));
  }
  set_resolution(config.resolution);

  const LightingLod lod = build_lighting_lod(scene);
  std::vector<glm::vec4> emission(point_count_);
  for (std::uint32_t i = 0; i < point_count_; ++i)
    emission[i] = glm::vec4(scene.materials[scene.points[i].material].emission, 0.0f);
  const std::vector<glm::vec4> zero(point_count_, glm::vec4(0.0f));
  ChangeRegions regions = build_change_regions(scene, lod);
  std::vector<gpu::GpuPointState> states(point_count_);
  for (std::uint32_t i = 0; i < point_count_; ++i)
    states[i] = gpu::GpuPointState{NU_POINT_DIRTY, 0, 0, 0, kEveryRegion, regions.affects[i]};
  shown_ = std::move(regions.shown);
  // A view origin lies its nudge and the origin offset from its point (view_frame.glsl).
  float nudge = 0.0f;
  for (const glm::vec4& v : scene.view_nudges) nudge = std::max(nudge, glm::length(glm::vec3(v)));
  origin_slack_ = nudge + std::abs(config.origin_offset);

  point_lods_ = gl::Buffer::table(lod.points);
  sources_ = gl::Buffer::table(lod.sources);
  states_ = gl::Buffer::table(states);
  marks_ = gl::Buffer::table(std::vector<glm::uvec2>(point_count_, glm::uvec2(0u, NU_PRIORITY_NONE)));
  counters_ = gl::Buffer(sizeof(CountersBlock));
  // Room for the most slices any resolution takes (R = 64's, of NU_KERNEL_GROUPS views each).
  slices_ = gl::Buffer(std::max<std::uint32_t>((point_count_ + NU_KERNEL_GROUPS - 1) / NU_KERNEL_GROUPS, 1) * 3 *
                       sizeof(std::uint32_t));
  blocks_ = gl::Buffer(std::max<std::uint32_t>(block_count_, 1) * sizeof(glm::uvec4));
  queue_ = gl::Buffer::table(std::vector<std::uint32_t>(point_count_, 0u));
  lit_ = gl::Buffer::table(zero);
  fresh_ = gl::Buffer::table(zero);
  irradiance_ = gl::Buffer::table(zero);
  radiance_ = gl::Buffer::table(emission);
  display_ = gl::Buffer::table(emission);
  scratch_radiance_ = gl::Buffer::table(zero);
  view_stats_ = gl::Buffer(std::max<std::uint32_t>(point_count_, 1) * sizeof(gpu::GpuViewStats));
}

UpdateScheduler::~UpdateScheduler() = default;

void UpdateScheduler::set_resolution(int resolution) {
  KernelConfig kernel{resolution, config_.coverage, uses_transmittance(scene_), false};
  kernel.sharp_emitters = config_.sharp_emitters;
  kernel.views_per_group = config_.views_per_group;
  kernel.lod_pixels = config_.lod_pixels;
  kernel.sun_light = sun_pass_ != nullptr;
  kernel_ = std::make_unique<HemisphereKernel>(kernel);
  slice_count_ = std::max<std::uint32_t>((point_count_ + kernel_->slice_views() - 1) / kernel_->slice_views(), 1);
  capture_kernel_.reset();
  config_.resolution = resolution;
}

void UpdateScheduler::bind_tables() const {
  const std::pair<const gl::Buffer*, GLuint> bound[] = {
      {&gpu_.points, NU_SCHEDULE_BIND_POINTS},   {&gpu_.materials, NU_SCHEDULE_BIND_MATERIALS},
      {&point_lods_, NU_SCHEDULE_BIND_POINT_LODS}, {&sources_, NU_SCHEDULE_BIND_SOURCES},
      {&gpu_.levels, NU_SCHEDULE_BIND_LEVELS},   {&states_, NU_SCHEDULE_BIND_STATES},
      {&marks_, NU_SCHEDULE_BIND_MARKS},         {&counters_, NU_SCHEDULE_BIND_COUNTERS},
      {&blocks_, NU_SCHEDULE_BIND_BLOCKS},       {&queue_, NU_SCHEDULE_BIND_QUEUE},
      {&lit_, NU_SCHEDULE_BIND_LIT},             {&fresh_, NU_SCHEDULE_BIND_FRESH},
      {&irradiance_, NU_SCHEDULE_BIND_IRRADIANCE}, {&radiance_, NU_SCHEDULE_BIND_RADIANCE},
      {&display_, NU_SCHEDULE_BIND_DISPLAY},     {&slices_, NU_SCHEDULE_BIND_KERNEL_SLICES},
      {&view_stats_, NU_SCHEDULE_BIND_VIEW_STATS}};
  for (const auto& [buffer, binding] : bound) buffer->bind_storage(binding);
}

void UpdateScheduler::set_cluster_nodes(const std::vector<gpu::GpuClusterNode>& nodes) {
  if (nodes.size() != scene_.cluster_tree.nodes.size())
    throw std::invalid_argument(fmt::format("{} cluster nodes for a tree of {}", nodes.size(), scene_.cluster_tree.nodes.size()));
  if (nodes.empty()) return;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, gpu_.nodes.id());
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(nodes.size() * sizeof(gpu::GpuClusterNode)), nodes.data());
  glMemoryBarrier(kBarrier);
}

void UpdateScheduler::set_sun_time(double time) {
  if (sun_pass_) sun_pass_->place_suns(scene_, time);
}

KernelBuffers UpdateScheduler::kernel_buffers(const gl::Buffer& views, const gl::Buffer* capture) const {
  KernelBuffers buffers = gpu_.kernel_buffers(radiance_, views, fresh_, scratch_radiance_, view_stats_, capture);
  if (sun_pass_) {
    buffers.sun_light = &sun_light_;
    for (const gpu::GpuSun& sun : sun_pass_->suns()) buffers.sun_materials.push_back(sun.material);
  }
  return buffers;
}

void UpdateScheduler::set_points(std::uint32_t first, const std::vector<gpu::GpuPoint>& points) {
  if (std::size_t(first) + points.size() > point_count_)
    throw std::out_of_range(fmt::format("points {}..{} beyond the {} points", first, first + points.size(), point_count_));
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, gpu_.points.id());
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, GLintptr(first) * sizeof(gpu::GpuPoint),
                  GLsizeiptr(points.size() * sizeof(gpu::GpuPoint)), points.data());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  if (points.empty()) return;
  glm::vec3 lo(points[0].position), hi(points[0].position);
  for (const gpu::GpuPoint& p : points) lo = glm::min(lo, p.position), hi = glm::max(hi, p.position);
  const glm::vec3 centre = 0.5f * (lo + hi);
  float radius = 0.0f;
  for (const gpu::GpuPoint& p : points) radius = std::max(radius, glm::length(p.position - centre));
  moves_.push_back(Move{first, static_cast<std::uint32_t>(points.size()), glm::vec4(centre, radius * (1.0f + 1e-5f))});
  for (std::uint32_t i = first; i < first + points.size(); ++i) moved_regions_ |= shown_[i];
}

std::uint32_t UpdateScheduler::views_in_time(const FrameInput& in) const {
  if (!(in.budget_ms > 0) || !(ms_per_view_ > 0)) return 0xffffffffu;
  return static_cast<std::uint32_t>(std::clamp(std::floor(in.budget_ms / ms_per_view_), 1.0, 1e9));
}

FrameStats UpdateScheduler::update(const FrameInput& in) {
  ++frame_;
  const bool everything = in.lights_moved || moves_.size() > NU_MAX_MOVES_PER_FRAME;
  if (everything || !moves_.empty()) lights_changed_frame_ = frame_;
  const GLuint groups = std::max<std::uint32_t>(block_count_, 1);
  auto per_point = [&](const gl::ShaderProgram& program) {
    program.use();
    glUniform1ui(uniform(program, "u_point_count"), point_count_);
  };
  FrameStats stats;
  stats.frame = frame_;
  gl::GpuTimer schedule_timer, kernel_timer, resolve_timer;

  schedule_timer.begin();
  bind_tables();
  per_point(passes_->begin);
  glUniform2uiv(uniform(passes_->begin, "u_moved_regions"), 1, glm::value_ptr(moved_regions_));
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(kBarrier);

  per_point(passes_->levels);
  glUniform3fv(uniform(passes_->levels, "u_camera"), 1, glm::value_ptr(in.camera));
  glUniformMatrix4fv(uniform(passes_->levels, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(in.view_projection));
  glUniform1f(uniform(passes_->levels, "u_lod_scale"), config_.lod_scale);
  glUniform1ui(uniform(passes_->levels, "u_lights_moved"), everything ? 1u : 0u);
  glUniform1ui(uniform(passes_->levels, "u_visible_only"), in.visible_only ? 1u : 0u);
  {
    std::vector<glm::uvec2> ranges;
    std::vector<glm::vec4> bounds;
    for (const Move& m : moves_) ranges.emplace_back(m.first, m.count), bounds.push_back(m.bounds);
    const GLsizei moved = everything ? 0 : GLsizei(moves_.size());
    glUniform1ui(uniform(passes_->levels, "u_move_count"), GLuint(moved));
    if (moved > 0) {
      glUniform2uiv(uniform(passes_->levels, "u_move_ranges"), moved, glm::value_ptr(ranges[0]));
      glUniform4fv(uniform(passes_->levels, "u_move_bounds"), moved, glm::value_ptr(bounds[0]));
    }
    glUniform1f(uniform(passes_->levels, "u_origin_slack"), origin_slack_);
    moves_.clear();
    moved_regions_ = glm::uvec2(0u);
  }
  glDispatchCompute(groups, 1, 1);
  glMemoryBarrier(kBarrier);

  per_point(passes_->priority);
  glUniform3fv(uniform(passes_->priority, "u_camera"), 1, glm::value_ptr(in.camera));
  glUniform1f(uniform(passes_->priority, "u_near"), config_.near_distance);
  glUniform1f(uniform(passes_->priority, "u_offscreen_weight"), config_.offscreen_weight);
  // A time budget replaces the staleness bound: no point is overdue, all are taken by priority,
  // in which the frames waited weigh (an overdue class taken in point order would crowd out the
  // visible points whenever the time allows fewer views than reach the bound).
  const std::uint32_t timed = views_in_time(in);
  glUniform1ui(uniform(passes_->priority, "u_max_wait"), timed != 0xffffffffu ? 0xffffffffu : config_.max_wait);
  glUniform1f(uniform(passes_->priority, "u_wait_distance"), config_.wait_distance);
  glUniform1ui(uniform(passes_->priority, "u_lights_changed_frame"), lights_changed_frame_);
  glDispatchCompute(groups, 1, 1);
  glMemoryBarrier(kBarrier);

  per_point(passes_->select);
  stats.budget = std::min(in.budget, timed);
  glUniform1ui(uniform(passes_->select, "u_budget"), stats.budget);
  glUniform1ui(uniform(passes_->select, "u_slice_count"), slice_count_);
  glUniform1ui(uniform(passes_->select, "u_views_per_group"), kernel_->views_per_group());
  glUniform1ui(uniform(passes_->select, "u_slice_views"), kernel_->slice_views());
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(kBarrier);

  per_point(passes_->count);
  glDispatchCompute(groups, 1, 1);
  glMemoryBarrier(kBarrier);
  per_point(passes_->scan);
  glUniform1ui(uniform(passes_->scan, "u_block_count"), block_count_);
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(kBarrier);
  per_point(passes_->emit);
  glDispatchCompute(groups, 1, 1);
  glMemoryBarrier(kBarrier);
  schedule_timer.end();

  kernel_timer.begin();
  if (sun_pass_) {
    // The queued points' sunlight, where the suns are now: the host needs their count (the pass
    // gives every point its own workgroup and reads its stats back).
    std::uint32_t queued = 0;
    counters_.read(&queued, sizeof queued, offsetof(gpu::GpuScheduleCounters, queued));
    sun_pass_->run(gpu_, queue_, 0, queued, sun_light_, config_.origin_offset);
  }
  const KernelBuffers buffers = kernel_buffers(queue_);
  kernel_->run_indirect(buffers, counters_, offsetof(gpu::GpuScheduleCounters, queued), slices_, slice_count_,
                        scene_.background, config_.origin_offset);
  kernel_timer.end();

  resolve_timer.begin();
  bind_tables();
  per_point(passes_->apply);
  glUniform1ui(uniform(passes_->apply, "u_frame"), frame_);
  glUniform1f(uniform(passes_->apply, "u_tolerance"), config_.tolerance);
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, counters_.id());
  glDispatchComputeIndirect(offsetof(gpu::GpuScheduleCounters, apply_groups_x));
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
  glMemoryBarrier(kBarrier);

  per_point(passes_->resolve);
  const double blend = config_.blend_time_s > 0 ? 1.0 - std::exp(-in.dt_s / config_.blend_time_s) : 1.0;
  glUniform1f(uniform(passes_->resolve, "u_blend"), static_cast<float>(blend));
  glDispatchCompute(groups, 1, 1);
  glMemoryBarrier(kBarrier | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT);
  resolve_timer.end();

  CountersBlock block{};
  counters_.read(&block, sizeof block);
  const gpu::GpuScheduleCounters& c = block.counters;
  stats.queued = c.queued;
  stats.needed = c.needed;
  stats.waiting = c.waiting;
  stats.overdue = c.overdue;
  stats.visible = c.visible;
  stats.visible_pending = c.visible_pending;
  stats.changed = c.changed != 0;
  stats.regions_changed = static_cast<std::uint32_t>(std::bitset<32>(c.changed_regions.x).count() +
                                                     std::bitset<32>(c.changed_regions.y).count());
  std::copy(block.histogram + NU_PRIORITY_BUCKETS, std::end(block.histogram), stats.staleness.begin());
  stats.schedule_ms = schedule_timer.elapsed_ms();
  stats.kernel_ms = kernel_timer.elapsed_ms();
  stats.resolve_ms = resolve_timer.elapsed_ms();
  // The time per view for the next frames' budget in milliseconds: the schedule passes' and the
  // kernel's together (llvmpipe books the kernel's time in either interval), per view, so that a
  // frame's fixed part counts in too and the two converge on the budget; smoothed, as one frame's
  // timing on a shared GPU is noisy.
  if (stats.queued > 0) {
    const double per_view = (stats.schedule_ms + stats.kernel_ms) / stats.queued;
    ms_per_view_ = ms_per_view_ > 0 ? 0.75 * ms_per_view_ + 0.25 * per_view : per_view;
  }
  return stats;
}

std::vector<glm::vec4> UpdateScheduler::capture_view(std::uint32_t point) {
  if (point >= point_count_) throw std::out_of_range(fmt::format("point {} beyond the {} points", point, point_count_));
  if (!capture_kernel_) {
    KernelConfig kernel = kernel_->config();
    kernel.capture = true;
    capture_kernel_ = std::make_unique<HemisphereKernel>(kernel);
    capture_ = gl::Buffer(std::size_t(kernel.resolution) * kernel.resolution * sizeof(glm::vec4));
  }
  // Between frames the kernel's scratch outputs are free: the next frame writes them before reading.
  const gl::Buffer view = gl::Buffer::from(std::vector<std::uint32_t>{point});
  const KernelBuffers buffers = kernel_buffers(view, &capture_);
  capture_kernel_->run(buffers, 0, 1, 1, scene_.background, config_.origin_offset);
  return capture_.read_all<glm::vec4>();
}

std::vector<glm::vec4> UpdateScheduler::read_irradiance() const { return irradiance_.read_all<glm::vec4>(); }
std::vector<glm::vec4> UpdateScheduler::read_display() const { return display_.read_all<glm::vec4>(); }
std::vector<gpu::GpuPointState> UpdateScheduler::read_states() const {
  return states_.read_all<gpu::GpuPointState>();
}

}  // namespace nusselt::gi
