#version 430
// Scheduler pass 1 (one invocation): starts a frame's counters. The regions the last frame's
// views changed become what this frame reads, with the regions whose views saw the points the
// host moved since; the peak irradiance is kept.
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = 1) in;

uniform uvec2 u_moved_regions;

void main() {
  uint peak = counters.peak_irradiance;
  uvec2 regions = counters.changed_regions | u_moved_regions;
  counters = GpuScheduleCounters(0u, 1u, 1u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, peak, 0u, uvec2(0u), regions);
  for (uint k = 0u; k < NU_PRIORITY_BUCKETS + NU_STALENESS_BINS; ++k) histogram[k] = 0u;
}
