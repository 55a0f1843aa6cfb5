#version 430
// Two-sided points (NU_SIDE_FRONT / NU_SIDE_BACK in gpu_layout.h) after a kernel pass: each side
// of a card sends out L_side = Le + albedo / pi * (E_this_side + transmission * E_other_side),
// what it reflects of the light on its own side and what it lets through from the other (seed 000:
// a card is rendered once from the front and once from the back, the back's light attenuated by
// the card's translucency). The kernel wrote Le + albedo * E / pi from a point's own view; once
// both sides' E are in, this pass rewrites the radiance of the two-sided points among views
// [u_view_base, u_view_base + u_view_count). Other points keep theirs. One invocation per view.
#include "gpu_layout.h"
#include "gi/two_sided.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

layout(std430, binding = NU_BIND_POINTS) readonly buffer Points { GpuPoint points[]; };
layout(std430, binding = NU_BIND_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = NU_BIND_VIEWS) readonly buffer Views { uint view_points[]; };
layout(std430, binding = NU_BIND_IRRADIANCE_OUT) readonly buffer Irradiance { vec4 irradiance[]; };  // per point
layout(std430, binding = NU_BIND_RADIANCE_OUT) buffer RadianceOut { vec4 radiance_out[]; };         // per point

uniform uint u_view_base;
uniform uint u_view_count;

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= u_view_count) return;
  uint p = view_points[u_view_base + v];
  GpuPoint point = points[p];
  if (!is_two_sided(point)) return;
  uint other = other_side(p, point);
  GpuMaterial m = materials[point.material];
  float through = let_through(m);
  // The kernel's expression (hemisphere_view.comp) with the light let through added: with no
  // transmission, the same bits.
  vec3 e = irradiance[p].xyz + through * irradiance[other].xyz;
  radiance_out[p] = vec4(m.emission + m.albedo * e * NU_INV_PI, 0.0);
}
