// Dispatching the two-sided points' pass.
#include "gi/two_sided_pass.h"

#include <algorithm>

#include "shaders/gpu_layout.h"

namespace nusselt::gi {

bool has_two_sided_points(const scene::FlatScene& scene) {
  return std::any_of(scene.points.begin(), scene.points.end(),
                     [](const gpu::GpuPoint& p) { return (p.flags & (NU_SIDE_FRONT | NU_SIDE_BACK)) != 0u; });
}

TwoSidedPass::TwoSidedPass() : program_(gl::ShaderProgram::compute("gi/two_sided.comp")) {
  view_base_ = glGetUniformLocation(program_.id(), "u_view_base");
  view_count_ = glGetUniformLocation(program_.id(), "u_view_count");
}

void TwoSidedPass::run(const gl::Buffer& points, const gl::Buffer& materials, const gl::Buffer& views,
                       const gl::Buffer& irradiance, const gl::Buffer& radiance_out, std::uint32_t first,
                       std::uint32_t count) const {
  if (count == 0) return;
  // The kernel's writes (storage buffers) must be visible to this pass's reads.
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  points.bind_storage(NU_BIND_POINTS);
  materials.bind_storage(NU_BIND_MATERIALS);
  views.bind_storage(NU_BIND_VIEWS);
  irradiance.bind_storage(NU_BIND_IRRADIANCE_OUT);
  radiance_out.bind_storage(NU_BIND_RADIANCE_OUT);
  program_.use();
  glUniform1ui(view_base_, first);
  glUniform1ui(view_count_, count);
  glDispatchCompute((count + NU_SCHEDULE_GROUP - 1) / NU_SCHEDULE_GROUP, 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

}  // namespace nusselt::gi
