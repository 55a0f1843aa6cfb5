#version 430
// The source write-up's first version of a hemisphere view, kept as the benchmark's baseline:
// the ordinary GL pipeline, one draw call per view, each vertex projected onto the view's
// hemisphere in the vertex shader and the triangle between the projected vertices rasterized
// as a straight-edged 2D triangle. Its known faults are kept on purpose: a 3D edge becomes a
// chord instead of a great-circle arc, and triangles crossing the horizon are clipped wrongly
// (their vertices below the horizon land inside the disk). Depth is the distance.
#include "gi/view_frame.glsl"

layout(location = 0) in vec3 a_position;  // world space
layout(location = 1) in vec3 a_radiance;

uniform mat3 u_view_rotation;  // world -> view (the kernel's view_basis of the point's normal)
uniform vec3 u_view_point;
uniform vec3 u_view_offset;    // view space, as in the kernel
uniform float u_far;           // distances beyond this are clipped

out vec3 v_radiance;

void main() {
  vec3 p = to_view_space(u_view_rotation, a_position, u_view_point, u_view_offset);
  float distance = length(p);
  vec3 d = p / max(distance, 1e-30);
  // Behind the horizon: pushed beyond the far plane, the write-up's partial fix.
  float depth = d.z > 0.0 ? distance / u_far : 2.0;
  gl_Position = vec4(d.x, d.y, 2.0 * depth - 1.0, 1.0);
  v_radiance = a_radiance;
}
