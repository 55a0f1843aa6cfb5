#version 430
// Scheduler pass 6 (one workgroup): exclusive prefix sums of the block counts, in chunks of
// NU_SCHEDULE_GROUP blocks with a running carry.
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

uniform uint u_block_count;

shared uvec2 scan[NU_SCHEDULE_GROUP];
shared uvec2 carry;

void main() {
  uint t = gl_LocalInvocationID.x;
  if (t == 0u) carry = uvec2(0u);
  barrier();
  for (uint first = 0u; first < u_block_count; first += NU_SCHEDULE_GROUP) {
    uint k = first + t;
    uvec2 own = k < u_block_count ? blocks[k].xy : uvec2(0u);
    scan[t] = own;
    barrier();
    for (uint offset = 1u; offset < NU_SCHEDULE_GROUP; offset <<= 1u) {
      uvec2 add = t >= offset ? scan[t - offset] : uvec2(0u);
      barrier();
      scan[t] += add;
      barrier();
    }
    if (k < u_block_count) blocks[k].zw = carry + scan[t] - own;
    barrier();
    if (t == 0u) carry += scan[NU_SCHEDULE_GROUP - 1u];
    barrier();
  }
}
