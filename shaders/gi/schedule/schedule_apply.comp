#version 430
// Scheduler pass 8 (per queued view, after the kernel): the new irradiance becomes the point's lit
// value, the regions its view walked into its `seen`; the point is up to date. A change beyond
// the tolerance (relative to the point's own irradiance, or to a hundredth of the scene's peak
// where that is larger) marks the regions it affects changed for the next frame: the points whose
// last view walked into one of them wake (schedule_levels.comp).
#define NU_SCHEDULE_VIEW_STATS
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
  if (first || max3(abs(e - before)) > u_tolerance * scale) {
    atomicOr(counters.changed, 1u);
    uvec2 affects = states[p].affects;
    if (affects.x != 0u) atomicOr(counters.changed_regions.x, affects.x);
    if (affects.y != 0u) atomicOr(counters.changed_regions.y, affects.y);
  }
  // Positive floats order like their bits.
  atomicMax(counters.peak_irradiance, floatBitsToUint(max(max3(e), 0.0)));
  lit[p] = vec4(e, 0.0);
  states[p].flags = (states[p].flags & ~NU_POINT_DIRTY) | NU_POINT_LIT;
  states[p].wait = 0u;
  states[p].lit_frame = u_frame;
  states[p].seen = view_stats[i].regions_seen;
}
