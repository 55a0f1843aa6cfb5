// Flat patches refined by the radiance they show. A coarse triangle of a flat patch is exact in
// shape; what it loses is lighting detail: a view shows it with its corners' radiance interpolated
// where the finer points below it have their own. Its level's shading error makes it refine
// wherever a cell would span more than a few pixels, whatever the light: a black wall refines
// like a lit one. With the radiance known, as before each bounce pass, the refinement follows the
// light instead: a triangle whose finer points depart from its interpolation by less than
// scene::kRadianceTolerance of the patches' brightest radiance refines closer in proportion (not
// at all where the light is even), one that departs by more refines as before, and its geometric
// refinement distance stays whatever the radiance.
#pragma once
#include <vector>

#include <glm/vec4.hpp>

#include "shaders/gpu_layout.h"
#include "engine/scene/flatten.h"

namespace nusselt::gi {

// The scene's children table with the shaded triangles' refinement distances (FlatScene::
// shaded_refinements) for `radiance` (per point, xyz): the larger of the geometric distance and
// the shading distance times min(1, departure / scene::kRadianceTolerance), where the departure is the
// largest channel difference between a sample point's radiance and the triangle's interpolation
// there, over the brightest channel of every sample. The same for the same input, bit for bit.
void refine_by_radiance(const scene::FlatScene& scene, const std::vector<glm::vec4>& radiance,
                        std::vector<gpu::GpuChildRange>& children);

}  // namespace nusselt::gi
