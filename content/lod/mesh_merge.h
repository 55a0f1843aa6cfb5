// Several LOD meshes as one (`nusselt import a.obj b.ply -o set.numeta`): points concatenated,
// level l of the result holding level l of every part (parts with fewer levels repeat their
// coarsest level above it, linked one to one), child ranges and material indices renumbered,
// materials united by id.
#pragma once
#include <vector>

#include "engine/scene/mesh.h"

namespace nusselt::content {

// Throws scene::SceneError if two parts define the same material id differently.
scene::Mesh merge_meshes(const std::vector<scene::Mesh>& parts);

}  // namespace nusselt::content
