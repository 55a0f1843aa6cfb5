#version 430
// See-through surfaces, summed additively in any order (the kernel's model, per screen pixel):
// target 0 gathers the radiance and the number of crossings in front of the opaque surface,
// target 1 the optical depth tau in front of it: -ln(1 - opacity) per sheet; for a volume bounded
// by a closed mesh with outward normals, extinction times the eye distance, negative where the
// ray enters (front faces) and positive where it leaves, clamped to the opaque surface, which sums
// to extinction times the length inside, also with the eye inside.
#include "gpu_layout.h"

layout(std430, binding = NU_DISPLAY_BIND_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };

uniform vec3 u_eye;
uniform sampler2D u_opaque;  // rgb radiance, a distance

in vec3 v_world;
in vec3 v_radiance;
flat in uint v_material;

layout(location = 0) out vec4 o_glow;  // sum of radiance, crossings
layout(location = 1) out float o_tau;

void main() {
  GpuMaterial m = materials[v_material];
  float surface = texelFetch(u_opaque, ivec2(gl_FragCoord.xy), 0).a;
  float t = distance(v_world, u_eye);
  bool in_front = t < surface;
  float tau = 0.0;
  if (m.kind == NU_MATERIAL_TRANSPARENT) {
    tau = in_front ? min(-log(max(1.0 - m.param, 1e-7)), NU_MAX_SHEET_OPTICAL_DEPTH) : 0.0;
  } else {
    tau = (gl_FrontFacing ? -1.0 : 1.0) * m.param * min(t, surface);
  }
  o_glow = in_front ? vec4(v_radiance, 1.0) : vec4(0.0);
  o_tau = tau;
}
