// Dispatching the sun pass (see sun_light_pass.h).
#include "gi/sun_light_pass.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/scene/sun_table.h"

namespace nusselt::gi {

SunLightPass::SunLightPass(const scene::FlatScene& scene, double time)
    : program_(gl::ShaderProgram::compute("gi/sun_light.comp")),
      roots_(scene::walk_roots(scene, true)),
      roots_table_(gl::Buffer::table(roots_.ranges)),
      bounds_(gl::Buffer::table(scene::triangle_bounds(scene))),
      sun_table_(NU_MAX_SUNS * sizeof(gpu::GpuSun)) {
  view_base_ = glGetUniformLocation(program_.id(), "u_view_base");
  view_count_ = glGetUniformLocation(program_.id(), "u_view_count");
  root_count_ = glGetUniformLocation(program_.id(), "u_root_count");
  sun_count_ = glGetUniformLocation(program_.id(), "u_sun_count");
  origin_offset_ = glGetUniformLocation(program_.id(), "u_origin_offset");
  place_suns(scene, time);
}

void SunLightPass::place_suns(const scene::FlatScene& scene, double time) {
  suns_ = scene::sun_table(scene, time);
  if (!suns_.empty()) sun_table_.write_all(suns_);
}

std::uint64_t SunLightPass::run(const GpuScene& gpu, const gl::Buffer& views, std::uint32_t first,
                                std::uint32_t count, const gl::Buffer& sun_light, float origin_offset) const {
  if (count == 0) return 0;
  if (stats_.size() < count * sizeof(gpu::GpuSunStats)) stats_ = gl::Buffer(count * sizeof(gpu::GpuSunStats));
  stats_.fill_words(NU_VIEW_UNRENDERED);  // every point the pass lights overwrites its row
  gpu.points.bind_storage(NU_BIND_POINTS);
  gpu.triangles.bind_storage(NU_BIND_TRIANGLES);
  gpu.materials.bind_storage(NU_BIND_MATERIALS);
  views.bind_storage(NU_BIND_VIEWS);
  gpu.nudges.bind_storage(NU_BIND_NUDGES);
  gpu.children.bind_storage(NU_BIND_CHILDREN);
  roots_table_.bind_storage(NU_BIND_ROOTS);
  gpu.nodes.bind_storage(NU_BIND_NODES);
  sun_table_.bind_storage(NU_BIND_SUNS);
  bounds_.bind_storage(NU_BIND_TRIANGLE_BOUNDS);
  sun_light.bind_storage(NU_BIND_SUN_LIGHT_OUT);
  program_.use();
  glUniform1ui(root_count_, std::uint32_t(roots_.ranges.size()));
  glUniform1ui(sun_count_, sun_count());
  glUniform1f(origin_offset_, origin_offset);
  for (std::uint32_t done = 0; done < count; done += kSunPassChunk) {
    const std::uint32_t n = std::min(kSunPassChunk, count - done);
    // Workgroup g writes row g of its chunk's share of the stats.
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, NU_BIND_SUN_STATS, stats_.id(), GLintptr(done) * 8,
                      GLsizeiptr(n) * 8);
    glUniform1ui(view_base_, first + done);
    glUniform1ui(view_count_, n);
    glDispatchCompute(n, 1, 1);
    glFlush();
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);

  std::vector<gpu::GpuSunStats> stats(count);
  stats_.read(stats.data(), count * sizeof(gpu::GpuSunStats));
  std::uint64_t tested = 0;
  for (std::uint32_t k = 0; k < count; ++k) {
    tested += stats[k].triangles_tested;
    if (stats[k].flags == 0) continue;
    std::uint32_t point = 0;
    views.read(&point, sizeof point, (first + std::size_t(k)) * sizeof point);
    const char* why = stats[k].flags == NU_VIEW_UNRENDERED ? "was never lit (the driver skipped its workgroup)"
                      : (stats[k].flags & NU_SUN_STACK_FULL) ? "overflowed the walk's stack (NU_SUN_STACK)"
                                                              : "ran past the GL driver's loop limit";
    throw std::runtime_error(fmt::format("the sun pass at point {} {}: its sunlight would be wrong", point, why));
  }
  return tested;
}

}  // namespace nusselt::gi
