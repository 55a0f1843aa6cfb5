#version 430
// Scheduler pass 7 (per block): writes the queue in point order. A point is taken when its class
// is above the threshold, or is the threshold and fewer than threshold_take points of it come
// before; its slot is the number of taken points before it. Prefix sums, never atomics: the
// queue is the same on every run.
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

shared uvec2 scan[NU_SCHEDULE_GROUP];

void main() {
  // A block that takes no point writes nothing: the test is the workgroup's own, so the whole
  // group leaves before the scan's barriers (with a small budget nearly every block does).
  uvec4 block = blocks[gl_WorkGroupID.x];
  if (block.x == 0u && (block.y == 0u || block.w >= counters.threshold_take)) return;
  uint t = gl_LocalInvocationID.x;
  uint p = point_index();
  uint bucket = p < u_point_count ? marks[p].y : NU_PRIORITY_NONE;
  uint threshold = counters.threshold_bucket, take = counters.threshold_take;
  uvec2 own = uvec2(bucket != NU_PRIORITY_NONE && bucket > threshold ? 1u : 0u, bucket == threshold ? 1u : 0u);
  scan[t] = own;
  barrier();
  for (uint offset = 1u; offset < NU_SCHEDULE_GROUP; offset <<= 1u) {
    uvec2 add = t >= offset ? scan[t - offset] : uvec2(0u);
    barrier();
    scan[t] += add;
    barrier();
  }
  uvec2 before = block.zw + scan[t] - own;  // above and at the threshold, before this point
  bool taken = own.x == 1u || (own.y == 1u && before.y < take);
  if (taken) queue[before.x + min(before.y, take)] = p;
}
