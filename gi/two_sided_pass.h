// The two-sided points' radiance after a kernel pass (shaders/gi/two_sided.comp): each side of a
// card sends out Le + albedo / pi * (E_this_side + transmission * E_other_side).
#pragma once
#include <cstdint>

#include "engine/gl/buffer.h"
#include "engine/gl/shader_program.h"
#include "engine/scene/flatten.h"

namespace nusselt::gi {

// Whether any point of the scene is two-sided (a card's vertex: NU_SIDE_* in gpu_layout.h).
bool has_two_sided_points(const scene::FlatScene& scene);

class TwoSidedPass {
 public:
  TwoSidedPass();  // compiles the pass; throws ShaderError
  // Rewrites radiance_out for the two-sided points among views [first, first + count) of `views`
  // from the irradiance of both their sides (both must have been rendered).
  void run(const gl::Buffer& points, const gl::Buffer& materials, const gl::Buffer& views,
           const gl::Buffer& irradiance, const gl::Buffer& radiance_out, std::uint32_t first,
           std::uint32_t count) const;

 private:
  gl::ShaderProgram program_;
  GLint view_base_, view_count_;
};

}  // namespace nusselt::gi
