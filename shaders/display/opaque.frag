#version 430
// Opaque surfaces into the HDR target: radiance, and the distance from the eye in alpha (the
// see-through pass clamps its crossings to it). A back face shows v_back_radiance: a card's
// corners' backs' radiance, as in the hemisphere kernel; for one-sided points the vertex shader
// gives the same as the front (so that no fragment loads its material).
#include "gpu_layout.h"

uniform vec3 u_eye;

in vec3 v_world;
in vec3 v_radiance;
in vec3 v_back_radiance;

layout(location = 0) out vec4 o_colour;

void main() {
  vec3 shown = gl_FrontFacing ? v_radiance : v_back_radiance;
  o_colour = vec4(shown, distance(v_world, u_eye));
}
