#version 430
// Scheduler pass 9 (per point): the irradiance of every point at its chosen level (its own lit
// value, or its source triangle's corners' weighted), the radiance it sends out, L = Le + albedo
// * E / pi (what the next frame's views see), and the displayed radiance, which moves towards L by
// the fraction u_blend of the way each frame and snaps to it within 1e-4. Needed points still
// waiting count one more frame, and every point's need mark is cleared. A card's two sides also
// send out the light they let through of each other's (NU_SIDE_* in gpu_layout.h).
#include "gi/schedule/schedule_buffers.glsl"
#include "gi/two_sided.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

uniform float u_blend;  // 1 - exp(-frame time / blend time); 1 shows new values at once

// The irradiance of point p at the level `level` of its instance: its own lit value, or its
// source triangle's corners' weighted.
vec3 irradiance_at_level(uint p, uint level) {
  GpuPointSource s = sources[point_lods[p].first_source + level];
  return s.direct != 0u ? lit[p].xyz
                        : s.weight.x * lit[s.a].xyz + s.weight.y * lit[s.b].xyz + s.weight.z * lit[s.c].xyz;
}

void main() {
  uint p = point_index();
  if (p >= u_point_count) return;
  GpuPointLod lod = point_lods[p];
  GpuPointState state = states[p];
  GpuPoint point = points[p];
  GpuMaterial m = materials[point.material];
  vec3 e = vec3(0.0), sent = vec3(0.0);  // E, and the light the point sends out diffusely (/ albedo * pi)
  if ((lod.flags & NU_POINT_RECEIVER) != 0u) {
    e = irradiance_at_level(p, state.level);
    sent = e;
    // A card's side also sends out what it lets through of its other side's light
    // (shaders/gi/two_sided.comp: the same expression); both sides share the level.
    if (is_two_sided(point) && let_through(m) > 0.0) {
      uint other = other_side(p, point);
      sent = e + let_through(m) * irradiance_at_level(other, states[other].level);
    }
    if (marks[p].x != 0u && (state.flags & NU_POINT_DIRTY) != 0u) states[p].wait = min(state.wait + 1u, 0xffffu);
  }
  marks[p].x = 0u;  // for the next frame's pass 2, which marks the needed points with atomics
  vec3 l = m.emission + m.albedo * sent * NU_INV_PI;
  irradiance[p] = vec4(e, 0.0);
  radiance[p] = vec4(l, 0.0);
  vec3 shown = display[p].xyz;
  vec3 next = shown + (l - shown) * u_blend;
  if (max3(abs(l - next)) <= 1e-4 * max3(abs(l))) next = l;
  display[p] = vec4(next, 0.0);
}
