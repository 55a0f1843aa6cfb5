#version 430
// Clouds into their own offscreen targets, to be blurred and feathered by depth before they are
// composited (cloud_blur.frag, composite.frag; seed 000 after Sea of Thieves): target 0 the
// radiance of the crossings in front of the opaque surface and their count, target 1 the optical
// depth (extinction times the signed eye distance, clamped to the opaque surface: summed, the
// extinction times the length inside, as see_through.frag does for every volume), target 2 the
// nearest crossing's distance (MIN blending).
#include "gpu_layout.h"

layout(std430, binding = NU_DISPLAY_BIND_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };

uniform vec3 u_eye;
uniform sampler2D u_opaque;  // rgb radiance, a distance

in vec3 v_world;
in vec3 v_radiance;
flat in uint v_material;

layout(location = 0) out vec4 o_glow;  // sum of radiance, crossings
layout(location = 1) out float o_tau;
layout(location = 2) out float o_near;

void main() {
  GpuMaterial m = materials[v_material];
  float surface = texelFetch(u_opaque, ivec2(gl_FragCoord.xy), 0).a;
  float t = distance(v_world, u_eye);
  bool in_front = t < surface;
  o_glow = in_front ? vec4(v_radiance, 1.0) : vec4(0.0);
  o_tau = (gl_FrontFacing ? -1.0 : 1.0) * m.param * min(t, surface);
  o_near = in_front ? t : 1e30;
}
