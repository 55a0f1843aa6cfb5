#version 430
// Scheduler pass 5 (per block of NU_SCHEDULE_GROUP points): how many points of the block are in a
// class above the threshold, and how many in it.
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

shared uint above, at;

void main() {
  if (gl_LocalInvocationID.x == 0u) {
    above = 0u;
    at = 0u;
  }
  barrier();
  uint p = point_index();
  uint bucket = p < u_point_count ? marks[p].y : NU_PRIORITY_NONE;
  if (bucket != NU_PRIORITY_NONE) {
    if (bucket > counters.threshold_bucket) atomicAdd(above, 1u);
    else if (bucket == counters.threshold_bucket) atomicAdd(at, 1u);
  }
  barrier();
  if (gl_LocalInvocationID.x == 0u) blocks[gl_WorkGroupID.x] = uvec4(above, at, 0u, 0u);
}
