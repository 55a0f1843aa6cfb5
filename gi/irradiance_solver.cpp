// Bounce iteration around the hemisphere kernel.
#include "gi/irradiance_solver.h"

#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/vec4.hpp>

#include "engine/gl/gpu_timer.h"
#include "engine/scene/two_sided_points.h"
#include "gi/gpu_scene.h"
#include "gi/radiance_refinement.h"
#include "gi/sun_light_pass.h"
#include "gi/two_sided_pass.h"

namespace nusselt::gi {
namespace {

std::vector<glm::vec3> xyz(const std::vector<glm::vec4>& v) {
  std::vector<glm::vec3> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = glm::vec3(v[i]);
  return out;
}

void require_finite(const std::vector<glm::vec4>& values, const char* what, int pass) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i].x) || !std::isfinite(values[i].y) || !std::isfinite(values[i].z))
      throw std::runtime_error(fmt::format("pass {}: the kernel wrote a non-finite {} for point {}", pass, what, i));
}

// Refuses a pass with a view the driver cut short or never rendered (NU_LOOP_PROBE_TRIPS and
// NU_VIEW_UNRENDERED in gpu_layout.h): its irradiance misses triangles and pixels without a sign.
void require_whole_views(const std::vector<gpu::GpuViewStats>& stats, const std::vector<std::uint32_t>& views,
                         int pass) {
  std::size_t cut = 0, first = 0;
  for (std::size_t v = 0; v < stats.size(); ++v)
    if (stats[v].loops_cut != 0 && cut++ == 0) first = v;
  if (cut == 0) return;
  throw std::runtime_error(fmt::format(
      "pass {}: the GL driver ended the loops of {} of {} views early or skipped them (point {} first): llvmpipe "
      "stops a shader's loops after 65,535 iterations in all, and these views drew too many triangles; render "
      "them with LOD on",
      pass, cut, stats.size(), views[first]));
}

double relative_change(const std::vector<glm::vec4>& now, const std::vector<glm::vec4>& before) {
  double diff = 0, total = 0;
  for (std::size_t i = 0; i < now.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      diff += std::abs(double(now[i][c]) - double(before[i][c]));
      total += std::abs(double(now[i][c]));
    }
  return total > 0 ? diff / total : 0.0;
}

}  // namespace

Solution solve_irradiance(const scene::FlatScene& scene, const SolveOptions& options) {
  if (options.bounces < 0) throw std::invalid_argument("bounces must be >= 0");
  if (!(options.tolerance >= 0)) throw std::invalid_argument("tolerance must be >= 0");
  const auto point_count = static_cast<std::uint32_t>(scene.points.size());
  Solution solution;
  if (point_count == 0) return solution;

  solution.finest_triangles = static_cast<std::uint32_t>(scene.finest_triangles().size());
  std::vector<glm::vec4> emission(point_count);
  for (std::uint32_t i = 0; i < point_count; ++i)
    emission[i] = glm::vec4(scene.materials[scene.points[i].material].emission, 0.0f);
  std::vector<std::uint32_t> every_point(point_count);
  std::iota(every_point.begin(), every_point.end(), 0u);
  const bool probe = !options.views.empty();
  for (std::uint32_t v : options.views)
    if (v >= point_count) throw std::invalid_argument(fmt::format("view point {} beyond the {} points", v, point_count));
  // A two-sided probe's radiance needs its other side's irradiance: that side is rendered too.
  const std::vector<std::uint32_t> rendered_probes = scene::with_other_sides(scene, options.views);
  const std::vector<std::uint32_t>& probes = probe ? rendered_probes : every_point;

  KernelConfig config = options.kernel;
  config.transmittance = uses_transmittance(scene);
  config.sun_light = config.sun_light && !scene.suns.empty();
  const HemisphereKernel kernel(config);
  // Cards' two sides exchange the light they let through after each pass (gi/two_sided_pass.h).
  std::optional<TwoSidedPass> two_sided;
  if (has_two_sided_points(scene)) two_sided.emplace();
  const GpuScene gpu(scene, options.lod);
  // Flat patches refine by the radiance each pass reads (gi/radiance_refinement.h): their
  // distances are rewritten before every pass.
  const bool by_radiance = options.radiance_refinement && !scene.shaded_refinements.empty();
  std::vector<gpu::GpuChildRange> refined;
  if (by_radiance) refined = scene.children;
  // The bounce passes render every point (a probe's bounce light comes from all of them), the last
  // pass the probes only.
  const gl::Buffer all_views = gl::Buffer::from(every_point);
  const gl::Buffer probe_views = gl::Buffer::from(probes);
  gl::Buffer radiance[2] = {gl::Buffer::from(emission), gl::Buffer::from(emission)};
  const gl::Buffer irradiance = gl::Buffer::from(std::vector<glm::vec4>(point_count, glm::vec4(0.0f)));
  const std::uint32_t most_views = options.bounces > 0 ? point_count : std::uint32_t(probes.size());
  const gl::Buffer stats(most_views * sizeof(gpu::GpuViewStats));
  // The suns' direct light does not change between bounces: lit once, for every point a pass renders.
  gl::Buffer sun_light;
  std::vector<std::uint32_t> sun_materials;
  std::uint64_t sun_triangles_tested = 0;
  double sun_ms = 0.0;
  if (config.sun_light) {
    gl::GpuTimer sun_timer;
    sun_timer.begin();
    const SunLightPass sun_pass(scene, scene.time);
    for (const gpu::GpuSun& sun : sun_pass.suns()) sun_materials.push_back(sun.material);
    sun_light = gl::Buffer::from(std::vector<glm::vec4>(point_count, glm::vec4(0.0f)));
    sun_triangles_tested = sun_pass.run(gpu, options.bounces > 0 ? all_views : probe_views, 0, most_views, sun_light,
                                        options.origin_offset);
    sun_timer.end();
    sun_ms = sun_timer.elapsed_ms();
  }

  std::vector<glm::vec4> previous = emission, now, e;
  int in = 0;
  bool last = false;
  for (int pass = 0; pass <= options.bounces && !last; ++pass) {
    // The last pass: the bounces asked for, or the first after the tolerance was met.
    last = pass == options.bounces || solution.converged;
    const bool probes_only = last && probe;
    const gl::Buffer& view_buffer = probes_only ? probe_views : all_views;
    const auto view_count = static_cast<std::uint32_t>(probes_only ? probes.size() : point_count);
    const int out = 1 - in;
    if (by_radiance) {
      refine_by_radiance(scene, previous, refined);
      gpu.children.write_all(refined);
    }
    KernelBuffers buffers = gpu.kernel_buffers(radiance[in], view_buffer, irradiance, radiance[out], stats);
    if (config.sun_light) {
      buffers.sun_light = &sun_light;
      buffers.sun_materials = sun_materials;
    }
    stats.fill_words(NU_VIEW_UNRENDERED);  // every view the kernel renders overwrites its row
    gl::GpuTimer timer;
    timer.begin();
    if (options.mode == BounceMode::Jacobi) {
      kernel.run(buffers, 0, view_count, options.chunk, scene.background, options.origin_offset);
      if (two_sided) two_sided->run(gpu.points, gpu.materials, view_buffer, irradiance, radiance[out], 0, view_count);
    } else {
      // In place: each chunk's new radiance is copied into the input before the next chunk:
      // just the chunk's rows when the views are all points in order, else the whole table
      // (a chunk of a subset need not be contiguous).
      const bool in_order = !probes_only;
      for (std::uint32_t first = 0; first < view_count; first += options.chunk) {
        const std::uint32_t count = std::min(options.chunk, view_count - first);
        kernel.run(buffers, first, count, count, scene.background, options.origin_offset);
        // A card whose other side is in a later chunk takes that side's irradiance of the pass before.
        if (two_sided) two_sided->run(gpu.points, gpu.materials, view_buffer, irradiance, radiance[out], first, count);
        glBindBuffer(GL_COPY_READ_BUFFER, radiance[out].id());
        glBindBuffer(GL_COPY_WRITE_BUFFER, radiance[in].id());
        const GLintptr offset = in_order ? GLintptr(first) * 16 : 0;
        glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, offset, offset,
                            GLsizeiptr(in_order ? count : point_count) * 16);
      }
      glBindBuffer(GL_COPY_READ_BUFFER, 0);
      glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    }
    timer.end();

    PassStats ps;
    ps.pass = pass;
    ps.views = view_count;
    ps.gpu_ms = timer.elapsed_ms() + (pass == 0 ? sun_ms : 0.0);
    if (pass == 0) ps.sun_gpu_ms = sun_ms;
    std::vector<gpu::GpuViewStats> view_stats = stats.read_all<gpu::GpuViewStats>();
    view_stats.resize(view_count);
    require_whole_views(view_stats, probes_only ? probes : every_point, pass);
    now = radiance[out].read_all<glm::vec4>();
    e = irradiance.read_all<glm::vec4>();
    require_finite(now, "radiance", pass);
    require_finite(e, "irradiance", pass);
    double visited = 0, rasterized = 0, culled = 0, recorded = 0;
    for (const auto& s : view_stats) {
      visited += s.triangles_visited;
      rasterized += s.triangles_rasterized;
      culled += s.triangles_culled;
      recorded += s.triangles_recorded;
      if (s.triangles_recorded == 0 && s.triangles_rasterized > 0) ++ps.views_walked_again;
      ps.queue_overflows += s.queue_overflows;
    }
    ps.triangles_visited_per_view = visited / view_count;
    ps.triangles_rasterized_per_view = rasterized / view_count;
    ps.triangles_culled_per_view = culled / view_count;
    ps.triangles_recorded_per_view = recorded / view_count;
    if (pass == 0) ps.sun_triangles_tested_per_view = double(sun_triangles_tested) / most_views;
    if (probes_only && pass > 0) {
      // Only the probes were rendered: the change over them (the other rows are older passes').
      std::vector<glm::vec4> now_probes, previous_probes;
      for (std::uint32_t v : probes) {
        now_probes.push_back(now[v]);
        previous_probes.push_back(previous[v]);
      }
      ps.relative_change = relative_change(now_probes, previous_probes);
    } else {
      ps.relative_change = pass == 0 ? 1.0 : relative_change(now, previous);
    }
    solution.passes.push_back(ps);
    previous = now;
    if (options.mode == BounceMode::Jacobi) in = out;
    if (pass > 0 && ps.relative_change < options.tolerance && !solution.converged) {
      solution.converged = true;
      last = last || !probe;  // a probe still takes its last pass from the converged radiance
    }
  }
  if (probe) {  // the others report nothing: no irradiance, their emission
    std::vector<bool> probed(point_count, false);
    for (std::uint32_t v : options.views) probed[v] = true;
    for (std::uint32_t i = 0; i < point_count; ++i)
      if (!probed[i]) {
        e[i] = glm::vec4(0.0f);
        now[i] = emission[i];
      }
  }
  solution.irradiance = xyz(e);
  solution.radiance = xyz(now);
  return solution;
}

}  // namespace nusselt::gi
