// Where a view's walk starts (shaders/gi/hemisphere_view.comp, docs/lod.md): with LOD the roots
// of the scene's view hierarchy (cluster_tree.h) where it has one, else the coarsest level of
// every instance; without, the finest level of every instance (every view then draws the source
// meshes, nothing culled); triangle ranges of at most NU_WALK_MAX_COUNT. The instances that hold
// see-through materials come first (`see_through` entries), so that the kernel's see-through
// passes walk only them. The GI path uploads them (gi/gpu_scene.h); `nusselt scene flatten`
// writes the instances' roots into flat.json, from which the harness takes them.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/scene/flatten.h"

namespace nusselt::scene {

struct WalkRoots {
  std::vector<glm::uvec2> ranges;  // nu_walk_entry packing (shaders/gpu_layout.h)
  std::uint32_t see_through = 0;   // the first this many hold see-through materials
};

enum class RootLevel { Coarsest, Finest };

// Every instance's coarsest or finest level, the view hierarchy aside. Throws
// std::invalid_argument beyond 65535 levels.
WalkRoots instance_roots(const FlatScene& scene, RootLevel level);

// The roots the kernel starts from: the view hierarchy's with `lod` where the scene has one, else
// instance_roots at the coarsest (`lod`) or finest level.
WalkRoots walk_roots(const FlatScene& scene, bool lod);

}  // namespace nusselt::scene
