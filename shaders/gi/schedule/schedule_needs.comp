#version 430
// Scheduler pass 3 (per point): marks whose views the chosen levels need: the point itself at a
// level it is a vertex of, else the three corners of its source triangle. atomicOr, so that the
// marks are the same whatever the order.
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

void main() {
  uint p = point_index();
  if (p >= u_point_count) return;
  GpuPointLod lod = point_lods[p];
  if ((lod.flags & NU_POINT_RECEIVER) == 0u) return;
  GpuPointState state = states[p];
  uint mark = (state.flags & NU_POINT_VISIBLE) != 0u ? 3u : 1u;
  GpuPointSource s = sources[lod.first_source + state.level];
  atomicOr(marks[s.a].x, mark);
  if (s.direct == 0u) {
    atomicOr(marks[s.b].x, mark);
    atomicOr(marks[s.c].x, mark);
  }
}
