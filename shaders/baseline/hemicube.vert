#version 430
// A hemicube face (Cohen and Greenberg 1985), for the benchmark's projection variants: the
// ordinary GL pipeline with a 90-degree perspective camera at the view origin looking along the
// face's axis; five faces (the top and the upper halves of four sides) make one hemisphere view,
// weighted per pixel by the cosine-weighted solid angle it covers (harness hemicube.py). The
// face frame (right, up, forward) is right-handed like the view frame, so fronts arrive with the
// same winding as in hemisphere_raster.vert and its fragment shader applies unchanged.
#include "gi/view_frame.glsl"

layout(location = 0) in vec3 a_position;  // world space
layout(location = 1) in vec3 a_radiance;

uniform mat3 u_view_rotation;  // world -> view (the kernel's view_basis of the point's normal)
uniform vec3 u_view_point;
uniform vec3 u_view_offset;    // view space, as in the kernel
uniform mat3 u_face;           // view -> face (rows right, up, forward)
uniform float u_near;
uniform float u_far;

out vec3 v_radiance;

void main() {
  vec3 q = u_face * to_view_space(u_view_rotation, a_position, u_view_point, u_view_offset);
  float depth = (u_far + u_near) / (u_far - u_near) * q.z - 2.0 * u_far * u_near / (u_far - u_near);
  gl_Position = vec4(q.x, q.y, depth, q.z);
  v_radiance = a_radiance;
}
