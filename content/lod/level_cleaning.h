// Cleaning a level the LOD builder made (remeshed or simplified, then snapped to source points):
// degenerate and repeated triangles out, fronts turned to agree with the points' normals.
#pragma once
#include "content/lod/level_triangles.h"
#include "engine/scene/mesh.h"

namespace nusselt::content {

// Drops triangles that repeat a corner or repeat another triangle (in any rotation or winding).
Triangles clean(const Triangles& in);
// Turns each triangle so that its front agrees with its points' mean normal.
void orient(Triangles& triangles, const scene::MeshPoints& points);

}  // namespace nusselt::content
