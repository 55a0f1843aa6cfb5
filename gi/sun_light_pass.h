// The suns' direct light at each point, exact below the views' pixels (shaders/gi/sun_light.comp):
// rays over each sun's disk against the finest triangles, written per point for the kernel to
// add to what its views see (KernelConfig::sun_light: the views then leave the suns out).
// docs/sunlight.md says why the views cannot resolve a low sun.
#pragma once
#include <cstdint>
#include <vector>

#include "engine/gl/buffer.h"
#include "engine/gl/shader_program.h"
#include "engine/scene/flatten.h"
#include "engine/scene/walk_roots.h"
#include "gi/gpu_scene.h"
#include "shaders/gpu_layout.h"

namespace nusselt::gi {

class SunLightPass {
 public:
  // Compiles the pass and uploads the bounds its walk needs (scene::triangle_bounds) and the suns
  // at `time` seconds; throws ShaderError, or SceneError for more than NU_MAX_SUNS suns.
  SunLightPass(const scene::FlatScene& scene, double time);

  // Moves the suns to where they are at `time` seconds.
  void place_suns(const scene::FlatScene& scene, double time);
  std::uint32_t sun_count() const { return std::uint32_t(suns_.size()); }
  // The suns as placed: spheres, radiance, and the material indices that the kernel (with
  // KernelConfig::sun_light) leaves out of its views.
  const std::vector<gpu::GpuSun>& suns() const { return suns_; }

  // Writes sun_light[p] (vec4 per point, w = 0) for the points p = views[first .. first + count),
  // and reads back the pass's stats: throws std::runtime_error if the walk overflowed or the
  // driver cut its loops short for some point (its sunlight would be wrong without a sign).
  // Returns the finest triangles tested per point, summed over the points.
  std::uint64_t run(const GpuScene& gpu, const gl::Buffer& views, std::uint32_t first, std::uint32_t count,
                    const gl::Buffer& sun_light, float origin_offset) const;

 private:
  gl::ShaderProgram program_;
  // Where every point's walk starts: the view hierarchy's roots, or every instance's coarsest
  // level, whatever the views draw (--no-lod): the walk ends on the finest triangles either way,
  // and from the finest levels it would visit all of them.
  scene::WalkRoots roots_;
  gl::Buffer roots_table_, bounds_, sun_table_;
  std::vector<gpu::GpuSun> suns_;
  mutable gl::Buffer stats_;
  GLint view_base_, view_count_, root_count_, sun_count_, origin_offset_;
};

// Points per dispatch of the sun pass (one workgroup each): a submission that stays short.
inline constexpr std::uint32_t kSunPassChunk = 4096;

}  // namespace nusselt::gi
