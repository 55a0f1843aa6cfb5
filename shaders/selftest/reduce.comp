#version 430
// Compute self-test: each workgroup sums its slice of 32-bit words with a shared-memory tree
// reduction. Integer arithmetic makes the answer exact, so the host compares bit for bit.
// It exercises the loader (#include, injected defines), SSBOs, shared memory and barriers.
#include "gpu_layout.h"

// Every word is multiplied by SELFTEST_SCALE, a define the host injects (tests vary it).
#ifndef SELFTEST_SCALE
#define SELFTEST_SCALE 1u
#endif

layout(local_size_x = NU_SELFTEST_GROUP_SIZE) in;

layout(std430, binding = 0) readonly buffer Input { uint values[]; };
layout(std430, binding = 1) writeonly buffer Output { uint group_sums[]; };

shared uint partial[NU_SELFTEST_GROUP_SIZE];

void main() {
  uint i = gl_GlobalInvocationID.x;
  partial[gl_LocalInvocationID.x] = i < uint(values.length()) ? values[i] * SELFTEST_SCALE : 0u;
  barrier();
  for (uint stride = NU_SELFTEST_GROUP_SIZE / 2u; stride > 0u; stride /= 2u) {
    if (gl_LocalInvocationID.x < stride)
      partial[gl_LocalInvocationID.x] += partial[gl_LocalInvocationID.x + stride];
    barrier();
  }
  if (gl_LocalInvocationID.x == 0u) group_sums[gl_WorkGroupID.x] = partial[0];
}
