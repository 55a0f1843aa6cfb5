// Lighting on a coarser LOD level (docs/scheduler.md: far meshes interpolate lighting from a coarser
// LOD through barycentric coordinates in the parent triangle). Every level of a mesh indexes the
// one shared point table, so a level's vertices are real points whose views can be rendered; a
// point that is not a vertex of a level takes its irradiance from the level's triangle nearest to
// it: the ancestor, at that level, of one of its own finest triangles, weighted by the barycentric
// coordinates of the closest point of that triangle; a card's side takes the side of that triangle
// that faces its way (foliage stand-ins turn at random). The scheduler (gi/update_scheduler.h) picks a
// level per point by its distance to the player camera and renders views only for the vertices
// that the chosen levels need.
#pragma once
#include <vector>

#include "shaders/gpu_layout.h"
#include "engine/scene/flatten.h"

namespace nusselt::gi {

struct LightingLod {
  std::vector<gpu::GpuPointLod> points;      // parallel to FlatScene::points
  std::vector<gpu::GpuPointSource> sources;  // each point's level_count sources, coarsest first
};

// Builds every point's sources from the scene's levels and parent -> child links. Points with no
// finest triangle (isolated vertices) light themselves at every level. A point receives light
// (NU_POINT_RECEIVER) when its material reflects some.
LightingLod build_lighting_lod(const scene::FlatScene& scene);

}  // namespace nusselt::gi
