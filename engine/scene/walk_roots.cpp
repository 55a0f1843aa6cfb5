// The walk's starting entries (see walk_roots.h).
#include "engine/scene/walk_roots.h"

#include <algorithm>
#include <stdexcept>

#include "engine/scene/cluster_tree.h"
#include "shaders/gpu_layout.h"

namespace nusselt::scene {

WalkRoots instance_roots(const FlatScene& scene, RootLevel which) {
  std::vector<bool> holds(scene.instances.size());
  for (std::size_t i = 0; i < scene.instances.size(); ++i) holds[i] = holds_see_through(scene, scene.instances[i]);
  WalkRoots out;
  for (const bool pick : {true, false})
    for (std::size_t i = 0; i < scene.instances.size(); ++i) {
      if (holds[i] != pick) continue;
      const FlatInstance& inst = scene.instances[i];
      const std::uint32_t level = inst.first_level + (which == RootLevel::Coarsest ? 0 : inst.level_count - 1);
      if (level > NU_WALK_LEVEL_MASK) throw std::invalid_argument("more than 65535 LOD levels in one scene");
      const gpu::GpuLodLevel& l = scene.levels[level];
      for (std::uint32_t done = 0; done < l.triangle_count; done += NU_WALK_MAX_COUNT) {
        const std::uint32_t count = std::min<std::uint32_t>(NU_WALK_MAX_COUNT, l.triangle_count - done);
        out.ranges.push_back(gpu::nu_walk_entry(l.first_triangle + done, count, level));
        if (pick) ++out.see_through;
      }
    }
  return out;
}

WalkRoots walk_roots(const FlatScene& scene, bool lod) {
  if (lod && !scene.cluster_tree.empty())
    return WalkRoots{scene.cluster_tree.roots, scene.cluster_tree.see_through_roots};
  return instance_roots(scene, lod ? RootLevel::Coarsest : RootLevel::Finest);
}

}  // namespace nusselt::scene
