#version 430
// Scheduler pass 8 (per queued view, after the kernel): the new irradiance becomes the point's lit
// value; the point is up to date. A change beyond the tolerance (relative to the point's own
// irradiance, or to a hundredth of the scene's peak where that is larger) marks every point's
// inputs changed for the next frame: any of them may see this one.
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

uniform uint u_frame;
uniform float u_tolerance;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= counters.queued) return;
  uint p = queue[i];
  vec3 e = fresh[p].xyz, before = lit[p].xyz;
  float peak = uintBitsToFloat(counters.peak_irradiance);
  float scale = max(max(max3(e), max3(before)), 0.01 * peak);
  bool first = (states[p].flags & NU_POINT_LIT) == 0u;
  if (first || max3(abs(e - before)) > u_tolerance * scale) atomicOr(counters.changed, 1u);
  // Positive floats order like their bits.
  atomicMax(counters.peak_irradiance, floatBitsToUint(max(max3(e), 0.0)));
  lit[p] = vec4(e, 0.0);
  states[p].flags = (states[p].flags & ~NU_POINT_DIRTY) | NU_POINT_LIT;
  states[p].wait = 0u;
  states[p].lit_frame = u_frame;
}
