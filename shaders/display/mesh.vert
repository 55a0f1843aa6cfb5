#version 430
// The vertex-lit display: every triangle drawn (the display's cut of the levels of detail, or the
// finest levels) with the radiance its points send out (the scheduler's blended table),
// interpolated across it like the GI's own radiance model.
// A two-sided point's back (the next point, NU_SIDE_BACK in gpu_layout.h) gives what the back
// face shows.
#include "gpu_layout.h"

layout(location = 0) in vec3 a_position;  // GpuPoint.position (world space)
layout(location = 1) in uint a_material;  // GpuPoint.material
layout(location = 2) in vec4 a_radiance;  // displayed radiance of the point
layout(location = 3) in uint a_flags;     // GpuPoint.flags

layout(std430, binding = NU_DISPLAY_BIND_RADIANCE) readonly buffer Radiance { vec4 radiance[]; };  // what a_radiance reads

uniform mat4 u_view_projection;

out vec3 v_world;
out vec3 v_radiance;
out vec3 v_back_radiance;
flat out uint v_material;

void main() {
  v_world = a_position;
  v_radiance = a_radiance.rgb;
  // gl_VertexID is the point's index (indexed draws from the point table, no base vertex).
  v_back_radiance = (a_flags & NU_SIDE_FRONT) != 0u ? radiance[gl_VertexID + 1].rgb : a_radiance.rgb;
  v_material = a_material;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
