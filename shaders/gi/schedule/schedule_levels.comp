#version 430
// Scheduler pass 2 (per point): the lighting level from the distance to the player camera (the
// coarsest level whose lighting distance, times u_lod_scale, the point is beyond), whether the
// point is in the view frustum, and whether its inputs changed (inputs_changed). Then it
// marks whose views that level needs: the point itself at a level it is a vertex of, else the
// three corners of its source triangle. atomicOr, so that the marks are the same whatever the
// order; the last frame's resolve pass cleared them.
#include "gi/schedule/schedule_buffers.glsl"

layout(local_size_x = NU_SCHEDULE_GROUP) in;

uniform vec3 u_camera;
uniform mat4 u_view_projection;
uniform float u_lod_scale;
uniform uint u_lights_moved;  // everything changed
uniform uint u_visible_only;  // only the points in the frustum mark what they need (FrameInput::visible_only)
// The point ranges the host moved since the last frame, and their new bounding spheres.
uniform uint u_move_count;
uniform uvec2 u_move_ranges[NU_MAX_MOVES_PER_FRAME];  // first, count
uniform vec4 u_move_bounds[NU_MAX_MOVES_PER_FRAME];   // centre, radius
uniform float u_origin_slack;  // metres: how far a view origin may lie from its point

// Whether point p's view may see something else than its last view did: everything changed; a
// view of the last frame changed its point beyond the tolerance in a region p's last view walked
// into (gi/change_regions.h), or moved points were there (the begin pass adds their regions); p
// moved; or moved points are now above p's horizon, where its next view's walk will enter them
// (the kernel's node_visible, widened by the view origin's slack).
bool inputs_changed(uint p, GpuPointState state, GpuPoint point) {
  if (u_lights_moved != 0u || any_bit(state.seen & counters.changed_regions_before)) return true;
  for (uint m = 0u; m < u_move_count; ++m) {
    if (p - u_move_ranges[m].x < u_move_ranges[m].y) return true;
    vec4 b = u_move_bounds[m];
    float slack = u_origin_slack + 1e-4 * (distance(b.xyz, point.position) + b.w);
    if (dot(point.normal, b.xyz - point.position) + b.w + slack > 0.0) return true;
  }
  return false;
}

void main() {
  uint p = point_index();
  if (p >= u_point_count) return;
  GpuPointLod lod = point_lods[p];
  GpuPoint point = points[p];
  vec3 x = point.position;
  float d = distance(x, u_camera);
  uint level = lod.level_count - 1u;
  for (uint l = 0u; l + 1u < lod.level_count; ++l)
    if (d >= levels[lod.first_level + l].lighting_distance * u_lod_scale) {
      level = l;
      break;
    }
  vec4 clip = u_view_projection * vec4(x, 1.0);
  // A little margin, so that points just outside (whose triangles reach in) count as visible.
  bool visible = clip.w > 0.0 && all(lessThanEqual(abs(clip.xy), vec2(1.1 * clip.w)));
  GpuPointState state = states[p];
  if (inputs_changed(p, state, point)) state.flags |= NU_POINT_DIRTY;
  state.flags = visible ? state.flags | NU_POINT_VISIBLE : state.flags & ~NU_POINT_VISIBLE;
  state.level = level;
  states[p] = state;

  if ((lod.flags & NU_POINT_RECEIVER) == 0u) return;
  // Visible only: see-through meshes (atmosphere shells, clouds) are marked whole, few points whose
  // large triangles reach into view from corners far outside it.
  if (u_visible_only != 0u && !visible && materials[point.material].kind < NU_MATERIAL_TRANSPARENT) return;
  uint mark = visible ? 3u : 1u;
  GpuPointSource s = sources[lod.first_source + level];
  atomicOr(marks[s.a].x, mark);
  if (s.direct == 0u) {
    atomicOr(marks[s.b].x, mark);
    atomicOr(marks[s.c].x, mark);
  }
}
