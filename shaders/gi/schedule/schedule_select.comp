#version 430
// Scheduler pass 5 (one invocation): where the budget runs out. Classes are taken from the highest
// down; the overdue class always, the class where the budget ends (the threshold) only for its
// first points in point order. Writes the two indirect dispatches of the frame.
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = 1) in;

uniform uint u_budget;  // views per frame

void main() {
  uint taken = histogram[NU_PRIORITY_OVERDUE];
  uint threshold = NU_PRIORITY_OVERDUE, take = taken;
  uint left = u_budget > taken ? u_budget - taken : 0u;
  for (int b = int(NU_PRIORITY_OVERDUE) - 1; b >= 0; --b) {
    uint count = histogram[b];
    if (count == 0u) continue;
    threshold = uint(b);
    take = min(count, left);
    taken += take;
    left -= take;
    if (left == 0u) break;
  }
  counters.queued = taken;
  counters.threshold_bucket = threshold;
  counters.threshold_take = take;
  counters.kernel_groups_x = min(taken, NU_KERNEL_GROUPS);  // each loops over views (the kernel reads queued)
  counters.apply_groups_x = (taken + NU_SCHEDULE_GROUP - 1u) / NU_SCHEDULE_GROUP;
}
