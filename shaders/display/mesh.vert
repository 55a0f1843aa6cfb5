#version 430
// The vertex-lit display: every finest-level triangle drawn with the radiance its points send
// out (the scheduler's blended table), interpolated across it like the GI's own radiance model.
layout(location = 0) in vec3 a_position;  // GpuPoint.position (world space)
layout(location = 1) in uint a_material;  // GpuPoint.material
layout(location = 2) in vec4 a_radiance;  // displayed radiance of the point

uniform mat4 u_view_projection;

out vec3 v_world;
out vec3 v_radiance;
flat out uint v_material;

void main() {
  v_world = a_position;
  v_radiance = a_radiance.rgb;
  v_material = a_material;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
