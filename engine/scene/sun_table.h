// The suns of a flattened scene as the sun pass reads them (gpu::GpuSun, shaders/gpu_layout.h),
// and the bounds its walk needs: per triangle, a sphere around everything below it in the LOD
// hierarchy, so that a walk down the levels never leaves out a finest triangle that a coarse
// one does not reach (the views' refinement rule is for their pixels, not for a 0.53 degree sun).
#pragma once
#include <vector>

#include <glm/vec4.hpp>

#include "shaders/gpu_layout.h"
#include "engine/scene/flatten.h"

namespace nusselt::scene {

// Every sun of `flat` placed at `time` seconds: its sphere's centre and radius, its surface
// radiance and the index of its material. Throws SceneError if `flat` holds more than NU_MAX_SUNS
// suns or lacks a sun's material.
std::vector<gpu::GpuSun> sun_table(const FlatScene& flat, double time);

// Per triangle of `flat` (every level): a sphere (xyz centre, w radius; world space) that holds the
// triangle and every finest-level triangle below it through the child ranges.
std::vector<glm::vec4> triangle_bounds(const FlatScene& flat);

}  // namespace nusselt::scene
