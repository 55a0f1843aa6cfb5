// Uploading a flat scene for the kernel (see gpu_scene.h).
#include "gi/gpu_scene.h"

namespace nusselt::gi {

GpuScene::GpuScene(const scene::FlatScene& scene, bool lod)
    : roots(scene::walk_roots(scene, lod)),
      points(gl::Buffer::table(scene.points)),
      triangles(gl::Buffer::table(scene.triangles)),
      materials(gl::Buffer::table(scene.materials)),
      children(gl::Buffer::table(scene.children)),
      levels(gl::Buffer::table(scene.levels)),
      root_buffer(gl::Buffer::table(roots.ranges)),
      nodes(cluster_node_table(scene)),
      nudges(gl::Buffer::table(scene.view_nudges)) {}

KernelBuffers GpuScene::kernel_buffers(const gl::Buffer& radiance_in, const gl::Buffer& views,
                                       const gl::Buffer& irradiance, const gl::Buffer& radiance_out,
                                       const gl::Buffer& stats, const gl::Buffer* capture) const {
  return KernelBuffers{&points,   &triangles, &materials,  &radiance_in, &views,
                       &irradiance, &radiance_out, &stats, &nudges,      &children,
                       &levels,   &root_buffer, static_cast<std::uint32_t>(roots.ranges.size()),
                       roots.see_through, capture, &nodes};
}

}  // namespace nusselt::gi
