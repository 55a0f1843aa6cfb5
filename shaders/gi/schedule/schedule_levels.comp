#version 430
// Scheduler pass 2 (per point): the lighting level from the distance to the player camera (the
// coarsest level whose refinement distance, times u_lod_scale, the point is beyond), whether the
// point is in the view frustum, and whether its inputs changed: the lights moved, or some view of
// the last frame changed its point beyond the tolerance (every point may see that one). Then it
// marks whose views that level needs: the point itself at a level it is a vertex of, else the
// three corners of its source triangle. atomicOr, so that the marks are the same whatever the
// order; the last frame's resolve pass cleared them.
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

uniform vec3 u_camera;
uniform mat4 u_view_projection;
uniform float u_lod_scale;
uniform uint u_lights_moved;

void main() {
  uint p = point_index();
  if (p >= u_point_count) return;
  GpuPointLod lod = point_lods[p];
  vec3 x = points[p].position;
  float d = distance(x, u_camera);
  uint level = lod.level_count - 1u;
  for (uint l = 0u; l + 1u < lod.level_count; ++l)
    if (d >= levels[lod.first_level + l].distance_threshold * u_lod_scale) {
      level = l;
      break;
    }
  vec4 clip = u_view_projection * vec4(x, 1.0);
  // A little margin, so that points just outside (whose triangles reach in) count as visible.
  bool visible = clip.w > 0.0 && all(lessThanEqual(abs(clip.xy), vec2(1.1 * clip.w)));
  GpuPointState state = states[p];
  if (u_lights_moved != 0u || counters.changed_before != 0u) state.flags |= NU_POINT_DIRTY;
  state.flags = visible ? state.flags | NU_POINT_VISIBLE : state.flags & ~NU_POINT_VISIBLE;
  state.level = level;
  states[p] = state;

  if ((lod.flags & NU_POINT_RECEIVER) == 0u) return;
  uint mark = visible ? 3u : 1u;
  GpuPointSource s = sources[lod.first_source + level];
  atomicOr(marks[s.a].x, mark);
  if (s.direct == 0u) {
    atomicOr(marks[s.b].x, mark);
    atomicOr(marks[s.c].x, mark);
  }
}
