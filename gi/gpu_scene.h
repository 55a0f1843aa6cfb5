// A flattened scene's tables on the GPU, uploaded once, as the hemisphere kernel reads them: what
// the bounce solver (irradiance_solver.h) and the game's update scheduler (update_scheduler.h)
// both render from. The harness builds the same tables from the files `nusselt scene flatten`
// writes (harness/nusselt_harness/flat_scene.py).
#pragma once
#include "engine/gl/buffer.h"
#include "engine/scene/flatten.h"
#include "engine/scene/walk_roots.h"
#include "gi/hemisphere_kernel.h"

namespace nusselt::gi {

struct GpuScene {
  // Uploads `scene`'s tables; the walk starts from its view hierarchy, or with `lod` false from
  // the finest levels (engine/scene/walk_roots.h).
  GpuScene(const scene::FlatScene& scene, bool lod);

  // The kernel's buffers for one dispatch: these tables, and the caller's radiance it reads, the
  // views it renders and where it writes (KernelBuffers says which is which).
  KernelBuffers kernel_buffers(const gl::Buffer& radiance_in, const gl::Buffer& views, const gl::Buffer& irradiance,
                               const gl::Buffer& radiance_out, const gl::Buffer& stats,
                               const gl::Buffer* capture = nullptr) const;

  scene::WalkRoots roots;  // on the host too: the counts the kernel is told
  gl::Buffer points, triangles, materials, children, levels, root_buffer, nodes, nudges;
};

}  // namespace nusselt::gi
