#version 430
// Scheduler pass 3 (per point): the priority class of every needed point whose inputs changed,
// and the frame's counters and histograms (integer atomics: the same in any order).
// Priority is staleness times the share of the screen the point's lighting covers: the frames
// waited, times its footprint over its squared distance (a vertex of a level `step` levels above the
// finest stands for 4^step finest triangles; the lighting levels follow distance, so far coarse
// vertices and near fine ones weigh alike), for points in the view frustum more, and most for points
// not lit since the lights last moved (their direct light changed; the others wait only for bounce
// light to settle):
//   score = (wait + 1) * 4^step * u_near^2 / (u_near^2 + d^2) * (visible ? 1 : u_offscreen_weight)
//           * (lit since the lights moved ? 1 : 64),
// in classes of one octave (2^-31 .. 2^31). A point that has waited its staleness bound less one
// frame is overdue: its class is taken whatever the budget, so that no point waits longer than its
// bound: u_max_wait frames within u_wait_distance of the camera (or anywhere, when that is 0),
// u_max_wait * d / u_wait_distance beyond (the update rate falls with distance).
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

uniform vec3 u_camera;
uniform float u_near;
uniform float u_offscreen_weight;
uniform uint u_max_wait;         // 0xffffffff: no bound (a time budget, gi/update_scheduler.h)
uniform float u_wait_distance;
uniform uint u_lights_changed_frame;  // the frame the lights last moved

// Frames a point waits at most at distance d. Waits count to 0xffff: a longer bound is none.
uint staleness_bound(float d) {
  if (!(u_wait_distance > 0.0) || d <= u_wait_distance) return u_max_wait;
  return uint(min(float(u_max_wait) * (d / u_wait_distance), 4.0e9));
}

void main() {
  uint p = point_index();
  if (p >= u_point_count) return;
  uint bucket = NU_PRIORITY_NONE;
  uint mark = marks[p].x;
  GpuPointLod lod = point_lods[p];
  GpuPointState state = states[p];
  if (mark != 0u && (lod.flags & NU_POINT_RECEIVER) != 0u) {
    atomicAdd(counters.needed, 1u);
    bool visible = (mark & 2u) != 0u;
    bool behind_the_lights = (state.flags & NU_POINT_LIT) == 0u || state.lit_frame < u_lights_changed_frame;
    if (visible) {
      atomicAdd(counters.visible, 1u);
      if (behind_the_lights) atomicAdd(counters.visible_pending, 1u);
    }
    if ((state.flags & NU_POINT_DIRTY) != 0u) {
      atomicAdd(counters.waiting, 1u);
      atomicAdd(histogram[NU_PRIORITY_BUCKETS + min(state.wait, NU_STALENESS_BINS - 1u)], 1u);
      float d = distance(points[p].position, u_camera);
      if (state.wait + 1u >= staleness_bound(d)) {
        bucket = NU_PRIORITY_OVERDUE;
        atomicAdd(counters.overdue, 1u);
      } else {
        uint level_step = lod.level_count - 1u - state.level;
        float score = float(state.wait + 1u) * exp2(2.0 * float(level_step)) * u_near * u_near / (u_near * u_near + d * d) *
                      (visible ? 1.0 : u_offscreen_weight) * (behind_the_lights ? 64.0 : 1.0);
        bucket = uint(clamp(floor(log2(score)) + 31.0, 0.0, float(NU_PRIORITY_OVERDUE - 1u)));
      }
      atomicAdd(histogram[bucket], 1u);
    }
  }
  marks[p].y = bucket;
}
