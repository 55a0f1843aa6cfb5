#version 430
// Opaque surfaces into the HDR target: radiance, and the distance from the eye in alpha (the
// see-through pass clamps its crossings to it). A card's back face shows its corners' backs'
// radiance, as in the hemisphere kernel.
#include "gpu_layout.h"

layout(std430, binding = 0) readonly buffer Materials { GpuMaterial materials[]; };

uniform vec3 u_eye;

in vec3 v_world;
in vec3 v_radiance;
in vec3 v_back_radiance;
flat in uint v_material;

layout(location = 0) out vec4 o_colour;

void main() {
  GpuMaterial m = materials[v_material];
  vec3 shown = m.kind == NU_MATERIAL_CARD && !gl_FrontFacing ? v_back_radiance : v_radiance;
  o_colour = vec4(shown, distance(v_world, u_eye));
}
