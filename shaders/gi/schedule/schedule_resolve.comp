#version 430
// Scheduler pass 9 (per point): the irradiance of every point at its chosen level (its own lit
// value, or its source triangle's corners' weighted), the radiance it sends out, L = Le + albedo
// * E / pi (what the next frame's views see), and the displayed radiance, which moves towards L by
// the fraction u_blend of the way each frame and snaps to it within 1e-4. Needed points still
// waiting count one more frame, and every point's need mark is cleared.
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

uniform float u_blend;  // 1 - exp(-frame time / blend time); 1 shows new values at once

void main() {
  uint p = point_index();
  if (p >= u_point_count) return;
  GpuPointLod lod = point_lods[p];
  GpuPointState state = states[p];
  GpuMaterial m = materials[points[p].material];
  vec3 e = vec3(0.0);
  if ((lod.flags & NU_POINT_RECEIVER) != 0u) {
    GpuPointSource s = sources[lod.first_source + state.level];
    e = s.direct != 0u ? lit[p].xyz : s.weight.x * lit[s.a].xyz + s.weight.y * lit[s.b].xyz + s.weight.z * lit[s.c].xyz;
    if (marks[p].x != 0u && (state.flags & NU_POINT_DIRTY) != 0u) states[p].wait = min(state.wait + 1u, 0xffffu);
  }
  marks[p].x = 0u;  // for the next frame's pass 2, which marks the needed points with atomics
  vec3 l = m.emission + m.albedo * e * 0.318309886183791;
  irradiance[p] = vec4(e, 0.0);
  radiance[p] = vec4(l, 0.0);
  vec3 shown = display[p].xyz;
  vec3 next = shown + (l - shown) * u_blend;
  if (max3(abs(l - next)) <= 1e-4 * max3(abs(l))) next = l;
  display[p] = vec4(next, 0.0);
}
