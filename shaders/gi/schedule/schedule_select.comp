#version 430
// Scheduler pass 4 (one invocation): where the budget runs out. Classes are taken from the highest
// down; the overdue class always, the class where the budget ends (the threshold) only for its
// first points in point order. Writes the frame's indirect dispatches.
#define NU_SCHEDULE_KERNEL_SLICES
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = 1) in;

uniform uint u_budget;       // views per frame
uniform uint u_slice_count;  // entries of kernel_slices
// Views per kernel workgroup (gi::HemisphereKernel::views_per_group: several on a CPU, one on a GPU),
// and per slice (HemisphereKernel::slice_views: NU_KERNEL_SLICE_VIEWS, or NU_KERNEL_GROUPS at R = 64).
uniform uint u_views_per_group;
uniform uint u_slice_views;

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
  // The kernel's slices: each dispatch's workgroups loop over at most NU_MAX_VIEWS_PER_GROUP
  // views of its slice (the kernel reads queued), u_views_per_group where the slice is not full;
  // slices beyond the queue dispatch nothing.
  for (uint s = 0u; s < u_slice_count; ++s) {
    uint first = s * u_slice_views;
    uint views = taken > first ? min(taken - first, u_slice_views) : 0u;
    kernel_slices[3u * s] = min((views + u_views_per_group - 1u) / u_views_per_group, NU_KERNEL_GROUPS);
    kernel_slices[3u * s + 1u] = 1u;
    kernel_slices[3u * s + 2u] = 1u;
  }
  counters.apply_groups_x = (taken + NU_SCHEDULE_GROUP - 1u) / NU_SCHEDULE_GROUP;
}
