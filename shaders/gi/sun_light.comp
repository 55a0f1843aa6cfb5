#version 430
// The sun pass: every sun's direct irradiance at one point, exact below the views' pixels.
//
// A sun is a far sphere of a fraction of a degree. In a hemisphere view it falls in a few pixels
// of the horizon ring at low elevation (at R = 16 that ring spans 0 to 29 degrees), where a wall
// top and the sun below it share pixels: the view cannot say which hides which, and the views'
// levels of detail are chosen for their pixels, not for the sun's size. So the views leave the
// suns' triangles out (the kernel's u_sun_count) and this pass gives each point
//   E_sun = L_sun * sum over rays k of w_k * V_k * T_k,
// NU_SUN_RAYS rays over the sun's disk as seen from the point's view origin (the sphere's cap of
// half-angle asin(radius / distance), parallax included), each of solid angle Omega / NU_SUN_RAYS
// and weight w_k = that times max(0, n . d_k): V_k is 0 where an opaque triangle (a card
// included: its light through comes from gi/two_sided.comp) is hit before the sun, T_k the
// transmittance exp(-tau) of the see-through crossings on the way (gi/optical_depth.glsl).
// Unoccluded, the sum is the exact cosine-weighted solid angle to within the spiral's quadrature
// of a smooth integrand; a sun partly below the horizon loses exactly the rays below it.
//
// The rays are tested against the finest triangles, whatever the views draw: one workgroup per
// point walks the scene's hierarchy (tree nodes, then every LOD level down through the child
// ranges) keeping only what can reach the disk's cone (the nodes' spheres, and per triangle a
// sphere around everything below it, engine/scene/sun_table.h), and hands the finest triangles
// that reach it to every invocation, which tests its rays against them exactly (Moeller-Trumbore).
// A ray's outcome is an OR of hits and an integer sum of optical-depth steps, so the order in
// which the walk finds triangles (atomic appends) changes no bit of the result; the sums over
// rays are reduced in a fixed order. Bit-identical run to run.
#include "gpu_layout.h"
#include "gi/optical_depth.glsl"

layout(local_size_x = NU_SUN_THREADS) in;

layout(std430, binding = NU_BIND_POINTS) readonly buffer Points { GpuPoint points[]; };
layout(std430, binding = NU_BIND_TRIANGLES) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = NU_BIND_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = NU_BIND_VIEWS) readonly buffer Views { uint view_points[]; };  // the points to light
layout(std430, binding = NU_BIND_NUDGES) readonly buffer Nudges { vec4 point_nudge[]; };
layout(std430, binding = NU_BIND_CHILDREN) readonly buffer Children { GpuChildRange children[]; };
layout(std430, binding = NU_BIND_ROOTS) readonly buffer Roots { uvec2 roots[]; };
layout(std430, binding = NU_BIND_NODES) readonly buffer Nodes { GpuClusterNode nodes[]; };
layout(std430, binding = NU_BIND_SUNS) readonly buffer Suns { GpuSun suns[]; };
// Per triangle: a sphere around it and everything below it (xyz centre, w radius; world space).
layout(std430, binding = NU_BIND_TRIANGLE_BOUNDS) readonly buffer TriangleBounds { vec4 triangle_bounds[]; };
layout(std430, binding = NU_BIND_SUN_LIGHT_OUT) writeonly buffer SunLight { vec4 sun_light[]; };  // per point
layout(std430, binding = NU_BIND_SUN_STATS) writeonly buffer SunStats { GpuSunStats sun_stats[]; };  // per workgroup

uniform uint u_view_base;       // index into view_points of this dispatch's first point
uniform uint u_view_count;      // points from there; workgroup g lights point g
uniform uint u_root_count;      // walk entries in `roots` (the kernel's)
uniform uint u_sun_count;       // suns in `suns`, at most NU_MAX_SUNS
uniform float u_origin_offset;  // metres between the point and its view origin, along the normal

shared uvec2 stack[NU_SUN_STACK];  // walk entries still to visit (nu_walk_entry)
shared uint stack_size;
shared uint candidates[NU_SUN_CANDIDATES];  // finest triangles that reach the cone, not yet tested
shared uint candidate_count;
// This round's items: the ranges taken from the top of the stack, and where each starts among them.
shared uvec2 picked[NU_SUN_THREADS];
shared uint picked_start[NU_SUN_THREADS + 1u];
shared uint picked_ranges;
shared uint pass_flags;
shared uint tested_count;
shared vec3 partial[NU_SUN_THREADS];
shared uint loop_probe_trips;

// This invocation's point, relative to which every position is taken (precise far from the origin).
vec3 point_position;
vec3 origin;       // the view origin, relative to the point
vec3 cone_axis;    // towards the sun's centre from the origin
float cone_angle;  // the disk's angular radius, a little widened

// Whether a sphere (world space) can meet the cone of rays towards the sun.
bool cone_meets(vec3 centre, float radius) {
  vec3 w = centre - point_position - origin;
  float dist = length(w);
  if (dist <= radius) return true;
  float angle = atan(length(cross(w, cone_axis)), dot(w, cone_axis));
  // float rounding of the positions (relative to their size) and of the angle: far below this slack.
  float slack = 2e-5 + 1e-6 * (length(centre) + length(point_position)) / dist;
  return angle <= cone_angle + asin(min(1.0, radius / dist)) + slack;
}

bool is_sun_material(uint m) {
  for (uint s = 0u; s < u_sun_count; ++s)
    if (suns[s].material == m) return true;
  return false;
}

void push(uvec2 entry) {
  uint at = atomicAdd(stack_size, 1u);
  if (at < NU_SUN_STACK) stack[at] = entry;
  else atomicOr(pass_flags, NU_SUN_STACK_FULL);
}

// Takes up to NU_SUN_THREADS items off the top of the stack into `picked` (invocation 0 only).
void pick_round() {
  uint taken = 0u, ranges = 0u;
  uint size = min(stack_size, NU_SUN_STACK);
  while (taken < NU_SUN_THREADS && size > 0u) {
    uvec2 top = stack[size - 1u];
    uint count = nu_walk_count(top.y), level = nu_walk_level(top.y);
    uint take = min(count, NU_SUN_THREADS - taken);
    picked[ranges] = nu_walk_entry(top.x + count - take, take, level);
    picked_start[ranges] = taken;
    ++ranges;
    taken += take;
    if (take == count) --size;
    else stack[size - 1u] = nu_walk_entry(top.x, count - take, level);
  }
  picked_start[ranges] = taken;
  picked_ranges = ranges;
  stack_size = size;
}

// Item `k` of this round: hands on what reaches the cone.
void visit(uint k) {
  uint r = 0u;
  while (picked_start[r + 1u] <= k) ++r;
  uvec2 range = picked[r];
  uint index = range.x + (k - picked_start[r]);
  uint level = nu_walk_level(range.y);
  if (level == NU_NODE_LEVEL) {
    GpuClusterNode node = nodes[index];
    if (cone_meets(node.centre, node.radius)) push(uvec2(node.first, node.count_level));
    return;
  }
  if (is_sun_material(triangles[index].material)) return;  // a sun hides no sun
  vec4 bounds = triangle_bounds[index];
  if (!cone_meets(bounds.xyz, bounds.w)) return;
  GpuChildRange below = children[index];
  if (below.count > 0u) {
    push(nu_walk_entry(below.first, below.count, level + 1u));
  } else {
    candidates[atomicAdd(candidate_count, 1u)] = index;  // room for a round: see the walk
  }
}

// One ray of the disk: ray k of the spiral, its direction and weight (solid angle times cosine).
struct SunRay {
  vec3 d;
  float weight;
  bool hidden;
  int tau;  // optical-depth steps in front of the sun
};

SunRay sun_ray(uint k, vec3 e1, vec3 e2, float cap, vec3 normal) {
  // Vogel's spiral: equal solid angle per ray, 1 - cos(theta) = cap * (k + 1/2) / N.
  float one_minus_cos = cap * ((float(k) + 0.5) / float(NU_SUN_RAYS));
  float sin_theta = sqrt(one_minus_cos * (2.0 - one_minus_cos));
  float phi = float(k) * 2.39996322972865332;  // the golden angle
  vec3 d = (1.0 - one_minus_cos) * cone_axis + sin_theta * (cos(phi) * e1 + sin(phi) * e2);
  float solid_angle = 6.28318530717958648 * cap / float(NU_SUN_RAYS);
  float weight = max(0.0, dot(normal, d)) * solid_angle;
  return SunRay(d, weight, !(weight > 0.0), 0);
}

// Ray r against triangle (a, b, c) of material m (relative to the origin), the sun at `far`.
void trace(inout SunRay r, vec3 a, vec3 b, vec3 c, GpuMaterial m, float far) {
  if (r.hidden) return;
  vec3 e1 = b - a, e2 = c - a;
  vec3 p = cross(r.d, e2);
  float det = dot(e1, p);
  if (det == 0.0) return;
  float inv = 1.0 / det;
  vec3 s = -a;  // the origin is 0
  float u = dot(s, p) * inv;
  if (u < 0.0 || u > 1.0) return;
  vec3 q = cross(s, e1);
  float v = dot(r.d, q) * inv;
  if (v < 0.0 || u + v > 1.0) return;
  float t = dot(e2, q) * inv;
  if (!(t > 0.0 && t < far)) return;
  if (m.kind < NU_MATERIAL_TRANSPARENT) {
    r.hidden = true;
  } else {
    r.tau += optical_depth_steps(m, t, dot(cross(e1, e2), r.d), far);
  }
}

// This invocation's rays, k * NU_SUN_THREADS + thread for k below NU_SUN_RAYS_PER_THREAD, as
// separate variables (an array of them is slower on llvmpipe: kept in memory, not in registers).
SunRay r0, r1, r2, r3, r4, r5, r6, r7;
#define NU_EACH_SUN_RAY(F) F(r0) F(r1) F(r2) F(r3) F(r4) F(r5) F(r6) F(r7)

// Tests this invocation's rays against the candidates.
void test_candidates(float far) {
  uint count = candidate_count;
  for (uint n = 0u; n < count; ++n) {
    GpuTriangle tri = triangles[candidates[n]];
    vec3 a = points[tri.a].position - point_position - origin;
    vec3 b = points[tri.b].position - point_position - origin;
    vec3 c = points[tri.c].position - point_position - origin;
    GpuMaterial m = materials[tri.material];
#define NU_TRACE(r) trace(r, a, b, c, m, far);
    NU_EACH_SUN_RAY(NU_TRACE)
  }
}

float ray_light(SunRay r) { return r.hidden ? 0.0 : r.weight * exp(-max(0.0, float(r.tau)) / NU_OPTICAL_DEPTH_STEPS); }

void main() {
  uint thread = gl_LocalInvocationID.x;
  if (thread == 0u) loop_probe_trips = NU_LOOP_PROBE_TRIPS;
  barrier();
  uint view = u_view_base + gl_WorkGroupID.x;
  if (gl_WorkGroupID.x >= u_view_count) return;  // the whole workgroup alike
  uint point_index = view_points[view];
  GpuPoint point = points[point_index];
  point_position = point.position;
  origin = point_nudge[point_index].xyz + u_origin_offset * point.normal;
  bool own_sun = is_sun_material(point.material);  // a sun's own points see no sun
  if (thread == 0u) {
    pass_flags = 0u;
    tested_count = 0u;
  }
  vec3 light = vec3(0.0);

  for (uint s = 0u; s < u_sun_count; ++s) {
    GpuSun sun = suns[s];
    vec3 to_sun = sun.position - point_position - origin;
    float far = length(to_sun);
    cone_axis = to_sun / far;
    float beta = asin(min(1.0, sun.radius / far));
    float cap = 2.0 * sin(0.5 * beta) * sin(0.5 * beta);  // 1 - cos(beta), without its cancellation
    cone_angle = beta * 1.0001;
    // A sun wholly below the point's horizon adds nothing (the same in every invocation).
    if (own_sun || !(dot(point.normal, cone_axis) > -sin(beta))) continue;
    // An orthonormal frame around the axis (Duff et al. 2017, as gi/view_frame.glsl).
    float sgn = cone_axis.z >= 0.0 ? 1.0 : -1.0;
    float ia = -1.0 / (sgn + cone_axis.z);
    float ib = cone_axis.x * cone_axis.y * ia;
    vec3 e1 = vec3(1.0 + sgn * cone_axis.x * cone_axis.x * ia, sgn * ib, -sgn * cone_axis.x);
    vec3 e2 = vec3(ib, sgn + cone_axis.y * cone_axis.y * ia, -cone_axis.y);
    uint k = thread;
#define NU_AIM(r) r = sun_ray(k, e1, e2, cap, point.normal); k += NU_SUN_THREADS;
    NU_EACH_SUN_RAY(NU_AIM)

    barrier();  // the previous sun's walk is done with the shared tables
    uint rooted = min(u_root_count, NU_SUN_STACK);
    for (uint e = thread; e < rooted; e += NU_SUN_THREADS) stack[e] = roots[e];
    if (thread == 0u) {
      stack_size = rooted;
      candidate_count = 0u;
      if (u_root_count > NU_SUN_STACK) pass_flags |= NU_SUN_STACK_FULL;
    }
    // Rounds: take up to a workgroup of items off the stack, hand on what reaches the cone; test
    // the candidates against the rays when a round might not fit them, and at the end.
    for (;;) {
      barrier();  // the last round's pushes and candidates
      uint waiting = candidate_count;
      bool flush = waiting > NU_SUN_CANDIDATES - NU_SUN_THREADS || (stack_size == 0u && waiting > 0u);
      bool done = stack_size == 0u && waiting == 0u;
      barrier();  // everyone has read them before they change
      if (done) break;
      if (flush) {
        test_candidates(far);
        barrier();
        if (thread == 0u) {
          tested_count += waiting;
          candidate_count = 0u;
        }
        continue;
      }
      if (thread == 0u) pick_round();
      barrier();
      if (thread < picked_start[picked_ranges]) visit(thread);
    }
    light += sun.radiance * (((ray_light(r0) + ray_light(r1)) + (ray_light(r2) + ray_light(r3))) +
                             ((ray_light(r4) + ray_light(r5)) + (ray_light(r6) + ray_light(r7))));
  }

  // The driver's loop limit (NU_LOOP_PROBE_TRIPS in gpu_layout.h).
  uint trips = 0u;
  for (uint n = 0u; n < loop_probe_trips; ++n) ++trips;
  if (trips != loop_probe_trips) atomicOr(pass_flags, NU_SUN_LOOPS_CUT);
  partial[thread] = light;
  barrier();
  for (uint stride = NU_SUN_THREADS / 2u; stride > 0u; stride /= 2u) {
    if (thread < stride) partial[thread] += partial[thread + stride];
    barrier();
  }
  if (thread == 0u) {
    sun_light[point_index] = vec4(partial[0], 0.0);
    sun_stats[gl_WorkGroupID.x] = GpuSunStats(tested_count, pass_flags);
  }
}
