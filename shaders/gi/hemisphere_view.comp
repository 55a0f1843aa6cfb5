#version 430
// The hemisphere view kernel: one workgroup renders the Nusselt-projected hemisphere above one
// point and writes the point's irradiance E and outgoing radiance L = Le + albedo * E / pi.
// Visibility is deterministic (DESIGN-NOTES section 2): a depth pass (atomicMin on the bits of
// positive float distances, which order like the floats), an id pass (the smallest triangle
// index among those at the winning depth), a shade pass and a fixed-order reduction. The same
// input gives bit-identical output.
//
// Shading (NU_COVERAGE, see gpu_layout.h):
// - point-sampled: per pixel, E = pi * sum(L) / N_disk;
// - area-weighted (default): per triangle T, with a_T its exact projected solid angle in pixel
//   units (projected_solid_angle.glsl), c_T the pixel centres it covers and w_T those it wins,
//   T adds a_T * (sum of L over its won pixels) / c_T: its exact size, times the share of it
//   the pixels see. A triangle that covers no pixel centre (a sun at R = 32) adds a_T * L at its
//   centroid if it is in front of the surface its centroid's pixel shows there. With W the sum
//   of the triangles' weights a_T w_T / c_T: where some pixel sees the background, the rest of
//   the disk, max(0, N_disk - W), sees it, E = pi * (sum_T contributions + rest * background)
//   / N_disk; where every pixel sees a triangle, E = pi * sum_T contributions / W, so that a
//   closed surface of uniform radiance (a furnace) gives pi * L to rounding whatever the float
//   error of the areas. Unoccluded emitters are exact at any resolution, a uniform environment
//   stays exactly pi * L, and a moving sun changes smoothly instead of popping at pixel centres.
//
// Triangle selection (DESIGN-NOTES section 3): every pass walks the same LOD cut. The walk
// starts from the roots (ranges of the coarsest level of every mesh instance, from the host)
// and goes level by level: a triangle with children whose nearest point is closer to the view
// origin than its level's refinement distance hands its child range on to the next round's
// list in shared memory; every other triangle is drawn. Positions in the next list come from a
// workgroup prefix sum over the triangles in order, never from atomics, so the cut, the thread
// that draws each triangle and therefore every sum are the same on every run. When the list is
// full, the parent is drawn instead and the overflow counted. Roots at the finest levels turn
// LOD off.
//
// See-through materials (NU_TRANSMITTANCE = 1; the host compiles this variant only for scenes
// that have transparent sheets, clouds or atmospheres, so that others never pay for it). They take
// no part in the depth and id passes: they hide nothing. After the id pass the depth buffer is
// reused for optical depth (see NU_OPTICAL_DEPTH_STEPS in gpu_layout.h): every see-through
// triangle adds, at each pixel centre it covers, what it does to the optical depth tau in front of
// the opaque surface t_o the pixel shows (recomputed from the winning triangle, bit-identical to the
// depth pass):
// - a sheet of opacity a in front of t_o adds -ln(1 - a);
// - a volume of extinction s bounded by a closed mesh with outward normals adds s * t where the
//   ray leaves it and -s * t where it enters, with t clamped to t_o: the sum is s times the length
//   of ray inside the volume before t_o, also when the view point or the opaque surface is inside.
// Integer atomics make the sum independent of the order. These passes walk only the roots of the
// instances that hold see-through materials (the host puts them first). The opaque surface (or the background)
// is then seen with transmittance exp(-tau), and each see-through crossing in front of it glows
// with its interpolated vertex radiance times (1 - exp(-tau)) / (crossings in front): exact for
// one layer, an order-independent share of the absorbed light for several. A card is opaque and
// shows its back face at its transmission times its vertex radiance.
//
// Defines: NU_VIEW_RES (8, 16, 32, 64; default 32), NU_COVERAGE (default NU_COVERAGE_AREA),
// NU_TRANSMITTANCE (0 or 1; default 0), NU_CAPTURE (0 or 1; default 0: 1 also writes every pixel's
// radiance, what the view shows, to binding 12 for display; the sums are unchanged).
#include "gpu_layout.h"

#ifndef NU_VIEW_RES
#define NU_VIEW_RES 32
#endif
#ifndef NU_COVERAGE
#define NU_COVERAGE NU_COVERAGE_AREA
#endif
#ifndef NU_TRANSMITTANCE
#define NU_TRANSMITTANCE 0
#endif
#ifndef NU_CAPTURE
#define NU_CAPTURE 0
#endif

#include "gi/view_frame.glsl"
#include "gi/disk_pixels.glsl"
#include "gi/spherical_triangle.glsl"
#include "gi/projected_solid_angle.glsl"
#include "gi/closest_point.glsl"

// Entries per LOD list (two lists, ping-pong). A 64 x 64 view's pixels leave little shared memory.
#if NU_VIEW_RES == 64
#define NU_LOD_LIST_CAPACITY 192u
#else
#define NU_LOD_LIST_CAPACITY (NU_LOD_QUEUE_CAPACITY / 2u)
#endif

layout(local_size_x = NU_VIEW_THREADS) in;

layout(std430, binding = 0) readonly buffer Points { GpuPoint points[]; };
layout(std430, binding = 1) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = 2) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = 3) readonly buffer RadianceIn { vec4 radiance_in[]; };  // per point: what it sends out now
layout(std430, binding = 4) readonly buffer Views { uint view_points[]; };       // the points to render
layout(std430, binding = 5) writeonly buffer IrradianceOut { vec4 irradiance_out[]; };  // per point
layout(std430, binding = 6) writeonly buffer RadianceOut { vec4 radiance_out[]; };      // per point
layout(std430, binding = 7) writeonly buffer Stats { GpuViewStats stats[]; };           // per view
// Per point, world space: how far the view origin moves into the point's own triangles (w unused).
layout(std430, binding = 8) readonly buffer Nudges { vec4 point_nudge[]; };
layout(std430, binding = 9) readonly buffer Children { GpuChildRange children[]; };  // per triangle
layout(std430, binding = 10) readonly buffer Levels { GpuLodLevel levels[]; };
// Where the walk starts: (first triangle, count << 16 | level), count at most 65535.
layout(std430, binding = 11) readonly buffer Roots { uvec2 roots[]; };
#if NU_CAPTURE
// R x R pixels, row by row: the radiance each pixel shows (w = 1 inside the disk, 0 outside).
layout(std430, binding = 12) writeonly buffer Capture { vec4 capture[]; };
#endif

uniform uint u_view_base;        // index into view_points of this dispatch's first view
uniform uint u_root_count;
// The first roots belong to the instances that hold see-through materials (the host orders them
// so): the optical-depth and glow passes walk only those, not the whole cut again.
uniform uint u_see_through_root_count;
uniform vec3 u_background;       // radiance seen where no triangle is
uniform float u_origin_offset;   // metres between the point and its view origin, along the normal

// This invocation's view: world -> view rotation, the point, and the origin's offset from it in
// view space (set once in main).
mat3 view_rotation;
vec3 view_point;
vec3 view_offset;

// Corner `v` of a triangle in view space.
vec3 view_corner(uint v) { return to_view_space(view_rotation, points[v].position, view_point, view_offset); }

shared uint pixel_depth[NU_DISK_PIXELS];     // float bits of the nearest distance
// After the id pass, with NU_TRANSMITTANCE: the optical depth in front (see the header).
#define pixel_optics pixel_depth
shared uint pixel_triangle[NU_DISK_PIXELS];  // winning triangle, NU_NO_TRIANGLE for background
shared vec3 partial_sum[NU_VIEW_THREADS];
shared float partial_weight[NU_VIEW_THREADS];  // area mode: disk share the triangles took, in pixels
#if NU_TRANSMITTANCE
shared float partial_sky[NU_VIEW_THREADS];  // area mode: transmittance summed over background pixels
#endif
shared uint rasterized;
shared uint visited;
shared uint overflows;
shared uint background_pixels;  // area mode: pixel centres that see no triangle
shared uvec2 lod_list[2][NU_LOD_LIST_CAPACITY];  // entries as in Roots
shared uint lod_prefix[NU_LOD_LIST_CAPACITY + 1u];  // triangles before each entry of the list walked now
shared uint lod_filled[2];
shared bool lod_can_refine;  // some entry of this round is of a level with a refinement distance
shared uint emit_scan[NU_VIEW_THREADS];

// Loads triangle `index` into view space and sets it up; false when it cannot cover a pixel.
// With `want_bounds` it also computes the pixel bound the rasterizer walks (shading skips it).
bool load_triangle(uint index, bool want_bounds, out SphericalTriangle t, out vec4 bounds) {
  GpuTriangle tri = triangles[index];
  vec3 a = view_corner(tri.a), b = view_corner(tri.b), c = view_corner(tri.c);
  bounds = vec4(0.0);
  if (!spherical_triangle_setup(a, b, c, t)) return false;
  if (want_bounds) bounds = spherical_triangle_bounds(a, b, c, t);
  return true;
}

// Pixel index range [lo, hi] of the centres inside the bound [xmin, xmax].
uvec2 pixel_range(float lo, float hi) {
  float scale = 0.5 * float(NU_VIEW_RES);
  int first = int(ceil((lo + 1.0) * scale - 0.5));
  int last = int(floor((hi + 1.0) * scale - 0.5));
  return uvec2(clamp(first, 0, NU_VIEW_RES - 1), clamp(last, -1, NU_VIEW_RES - 1));
}

vec3 interpolate_radiance(uint index, SphericalTriangle t, vec3 d) {
  GpuTriangle tri = triangles[index];
  vec3 w = spherical_triangle_barycentrics(t, d);
  return w.x * radiance_in[tri.a].rgb + w.y * radiance_in[tri.b].rgb + w.z * radiance_in[tri.c].rgb;
}

#if NU_TRANSMITTANCE
bool see_through(uint index) { return materials[triangles[index].material].kind >= NU_MATERIAL_TRANSPARENT; }

// Distance to the opaque surface pixel k shows along d (+inf for the background): recomputed
// from the winning triangle exactly as the depth pass computed it.
float opaque_depth(uint k, vec3 d) {
  uint shown = pixel_triangle[k];
  if (shown == NU_NO_TRIANGLE) return uintBitsToFloat(0x7f800000u);
  SphericalTriangle s;
  vec4 unused;
  load_triangle(shown, false, s, unused);
  return spherical_triangle_depth(s, d);
}

// Optical depth in front of what pixel k shows, and the see-through crossings there.
float pixel_tau(uint k) { return max(0.0, float(int(pixel_optics[k]) >> int(NU_OPTICAL_COUNT_BITS)) / NU_OPTICAL_DEPTH_STEPS); }
uint pixel_crossings(uint k) { return pixel_optics[k] & ((1u << NU_OPTICAL_COUNT_BITS) - 1u); }
float pixel_transmittance(uint k) { return exp(-pixel_tau(k)); }

// What see-through triangle `index`, hit at distance t_hit along d from the side given by
// `facing` (dot of its normal with d), adds to the optical depth of a pixel showing t_o.
int optical_depth_steps(uint index, float t_hit, float facing, float t_o) {
  GpuMaterial m = materials[triangles[index].material];
  if (m.kind == NU_MATERIAL_TRANSPARENT) {
    if (!(t_hit < t_o)) return 0;
    float tau = min(-log(max(1.0 - m.param, 0.0)), NU_MAX_SHEET_OPTICAL_DEPTH);
    return int(round(tau * NU_OPTICAL_DEPTH_STEPS));
  }
  float signed_extinction = facing < 0.0 ? -m.param : m.param;  // entering : leaving
  return int(round(signed_extinction * min(t_hit, t_o) * NU_OPTICAL_DEPTH_STEPS));
}
#else
float pixel_transmittance(uint k) { return 1.0; }
#endif

// Visits every disk pixel inside `bounds` that the triangle covers. Pass 0 lowers the depth,
// pass 1 claims the pixel for the smallest triangle index at the final depth, pass 2 (area
// shading) counts the covered and the won pixels and sums the radiance seen in the won ones
// (back faces weigh `back`), times what lets it through. With NU_TRANSMITTANCE, pass 3 adds a
// see-through triangle's optical depth to the pixels, and in pass 2 (and pass 4, point-sampled
// glow) `seen` sums its glow over the pixels it covers in front of their opaque surface.
void rasterize(uint index, SphericalTriangle t, vec4 bounds, int pass, float back, inout uint covered,
               inout uint won, inout vec3 seen) {
#if NU_TRANSMITTANCE
  bool glows = (pass == 2 || pass == 4) && see_through(index);
#endif
  uvec2 cols = pixel_range(bounds.x, bounds.z);
  uvec2 rows = pixel_range(bounds.y, bounds.w);
  if (int(cols.y) < int(cols.x) || int(rows.y) < int(rows.x)) return;
  for (uint j = rows.x; j <= rows.y; ++j) {
    uint first = max(cols.x, disk_row_first[j]);
    uint last = min(cols.y, uint(NU_VIEW_RES) - 1u - disk_row_first[j]);
    for (uint i = first; i <= last; ++i) {
      vec3 d = disk_direction(i, j);
      if (!spherical_triangle_covers(t, d)) continue;
      uint k = disk_index(i, j);
#if NU_TRANSMITTANCE
      if (glows) {
        ++covered;
        if (!(spherical_triangle_depth(t, d) < opaque_depth(k, d))) continue;
        float absorbed = 1.0 - pixel_transmittance(k);
        if (absorbed > 0.0) seen += interpolate_radiance(index, t, d) * (absorbed / float(pixel_crossings(k)));
        continue;
      }
      if (pass == 3) {
        float t_hit = spherical_triangle_depth(t, d), t_o = opaque_depth(k, d);
        if (!(t_hit > 0.0)) continue;
        int steps = optical_depth_steps(index, t_hit, dot(t.normal, d), t_o);
        uint in_front = uint(t_hit < t_o);
        if (steps != 0 || in_front != 0u) atomicAdd(pixel_optics[k], (uint(steps) << NU_OPTICAL_COUNT_BITS) + in_front);
        continue;
      }
#endif
      if (pass == 2) {
        ++covered;
        if (pixel_triangle[k] != index) continue;
        ++won;
        float side = dot(t.normal, d) < 0.0 ? 1.0 : back;
        if (side > 0.0) seen += interpolate_radiance(index, t, d) * (side * pixel_transmittance(k));
        continue;
      }
      uint depth = floatBitsToUint(spherical_triangle_depth(t, d));
      if (pass == 0)
        atomicMin(pixel_depth[k], depth);
      else if (depth == pixel_depth[k])
        atomicMin(pixel_triangle[k], index);
    }
  }
}

// How much of its vertex radiance an opaque triangle shows from the back: a card its
// transmission, any other surface none (one-sided).
float back_weight(uint index) {
  GpuMaterial m = materials[triangles[index].material];
  return m.kind == NU_MATERIAL_CARD ? m.param : 0.0;
}

// Radiance the pixel sees of what it shows (the see-through glow in front comes from pass 4):
// the triangle's vertex radiance interpolated at the hit, from the back times back_weight, or
// the background where nothing is hit; times the transmittance in front.
vec3 shade(uint k, vec3 d) {
  uint index = pixel_triangle[k];
  if (index == NU_NO_TRIANGLE) return u_background * pixel_transmittance(k);
  SphericalTriangle t;
  vec4 unused;
  load_triangle(index, false, t, unused);
  float side = dot(t.normal, d) < 0.0 ? 1.0 : back_weight(index);
  return side > 0.0 ? interpolate_radiance(index, t, d) * (side * pixel_transmittance(k)) : vec3(0.0);
}

// The disk pixel in column i, row j of the R x R square, the column clamped into the row's disk.
uint disk_pixel_at(int i, int j) {
  uint row = uint(clamp(j, 0, NU_VIEW_RES - 1));
  uint first = disk_row_first[row];
  return disk_index(clamp(uint(clamp(i, 0, NU_VIEW_RES - 1)), first, uint(NU_VIEW_RES) - 1u - first), row);
}

// Whether the triangle `shown` (what some pixel shows) hides sub-pixel triangle `tri` (set up
// as t) along its centroid direction d: exactly, if `shown` covers d and is in front there;
// with `plane_rule`, also if by its plane, taken no nearer than its nearest vertex, it stands
// more than 1.5 times nearer. A neighbour sharing a vertex never hides it.
bool hides(uint shown, GpuTriangle tri, SphericalTriangle t, vec3 d, bool plane_rule) {
  if (shown == NU_NO_TRIANGLE) return false;
  GpuTriangle other = triangles[shown];
  uvec3 corners = uvec3(other.a, other.b, other.c);
  if (any(equal(corners, uvec3(tri.a))) || any(equal(corners, uvec3(tri.b))) || any(equal(corners, uvec3(tri.c))))
    return false;
  vec3 oa = view_corner(other.a), ob = view_corner(other.b), oc = view_corner(other.c);
  SphericalTriangle s;
  if (!spherical_triangle_setup(oa, ob, oc, s)) return false;
  float own = spherical_triangle_depth(t, d);
  float in_front = spherical_triangle_depth(s, d);
  if (!(in_front > 0.0)) return false;
  if (spherical_triangle_covers(s, d) && in_front < own) return true;
  float occluder = max(in_front, min(min(length(oa), length(ob)), length(oc)));
  return plane_rule && own > 1.5 * occluder;
}

// Area-weighted shading of triangle `index` (see the header): adds its radiance contribution to
// `sum` and the disk share it takes, in pixels, to `weight`.
void shade_triangle(uint index, inout vec3 sum, inout float weight) {
  GpuTriangle tri = triangles[index];
  vec3 a = view_corner(tri.a), b = view_corner(tri.b), c = view_corner(tri.c);
  SphericalTriangle t;
  if (!spherical_triangle_setup(a, b, c, t)) return;
  float area = projected_solid_angle(a, b, c) * (float(NU_DISK_PIXELS) / 3.14159265358979);
  if (!(area > 0.0)) return;
  uint covered = 0u, won = 0u;
  vec3 seen = vec3(0.0);
  float back = back_weight(index);
  rasterize(index, t, spherical_triangle_bounds(a, b, c, t), 2, back, covered, won, seen);
  if (covered > 0u) {
    sum += seen * (area / float(covered));
    weight += area * (float(won) / float(covered));
    return;
  }
#if NU_TRANSMITTANCE
  if (see_through(index)) {
    // A sub-pixel sheet or volume facet glows like the crossings of the pixel its centroid falls
    // in, if it is in front of that pixel's opaque surface (its optical depth is the pixel's).
    vec3 d = normalize(normalize(a) + normalize(b) + normalize(c));
    d.z = max(d.z, 1e-6);
    vec2 at = (d.xy + 1.0) * (0.5 * float(NU_VIEW_RES));
    uint k = disk_pixel_at(int(floor(at.x)), int(floor(at.y)));
    uint crossings = pixel_crossings(k);
    if (crossings > 0u && spherical_triangle_depth(t, d) < opaque_depth(k, d))
      sum += (area * (1.0 - pixel_transmittance(k)) / float(crossings)) *
             (radiance_in[tri.a].rgb + radiance_in[tri.b].rgb + radiance_in[tri.c].rgb) / 3.0;
    return;
  }
#endif
  // Smaller than a pixel: depth-tested along its centroid direction d against what the four
  // pixels around d show (`hides`): any of them that covers d and is in front hides it, and the
  // nearest of them also by the plane rule. The plane rule catches occluders that do not cover d
  // exactly (their tessellation is as fine as the pixel) without letting a curved surface hide
  // its own far side: on a sphere of radius r at distance D the depths differ by at most a factor
  // D / (D - r), and a tangent plane there passes in front of the surface. Back faces of a
  // sub-pixel triangle are left out (but for cards): on a closed object its front faces stand in
  // front of them. What lets it through is the transmittance of the pixel it falls in.
  vec3 d = normalize(normalize(a) + normalize(b) + normalize(c));
  d.z = max(d.z, 1e-6);
  float side = dot(t.normal, d) < 0.0 ? 1.0 : back;
  if (!(side > 0.0)) return;
  vec2 at = (d.xy + 1.0) * (0.5 * float(NU_VIEW_RES));  // in pixels; centres at k + 0.5
  int i0 = int(floor(at.x - 0.5)), j0 = int(floor(at.y - 0.5));
  int ni = int(floor(at.x)), nj = int(floor(at.y));  // the pixel d falls in
  if (hides(pixel_triangle[disk_pixel_at(ni, nj)], tri, t, d, true)) return;
  for (int k = 0; k < 4; ++k) {
    int i = i0 + (k & 1), j = j0 + (k >> 1);
    if ((i != ni || j != nj) && hides(pixel_triangle[disk_pixel_at(i, j)], tri, t, d, false)) return;
  }
  // Its radiance: the mean of its vertices' (it is smaller than a pixel).
  float through = side * pixel_transmittance(disk_pixel_at(ni, nj));
  sum += (area * through) * (radiance_in[tri.a].rgb + radiance_in[tri.b].rgb + radiance_in[tri.c].rgb) / 3.0;
  weight += area;
}

// What a pass does with a drawn triangle: 0 depth, 1 id, 2 area-weighted shading; with
// NU_TRANSMITTANCE, 3 optical depth and 4 point-sampled glow. See-through triangles take part
// in passes 2 to 4 only, opaque ones in passes 0 to 2.
void draw(uint index, int pass, inout vec3 sum, inout float weight) {
#if NU_TRANSMITTANCE
  if (pass != 2 && see_through(index) != (pass >= 3)) return;
#endif
  if (pass == 2) {
    shade_triangle(index, sum, weight);
    return;
  }
  SphericalTriangle t;
  vec4 bounds;
  if (!load_triangle(index, true, t, bounds)) return;
  if (pass == 0 || pass == 3) atomicAdd(rasterized, 1u);
  uint unused_covered = 0u, unused_won = 0u;
  vec3 seen = vec3(0.0);
  rasterize(index, t, bounds, pass, 0.0, unused_covered, unused_won, seen);
  sum += seen;  // point-sampled glow (pass 4); zero otherwise
}

bool refine(uint index, uint level) {
  GpuTriangle tri = triangles[index];
  return distance_to_triangle(view_corner(tri.a), view_corner(tri.b), view_corner(tri.c)) < levels[level].distance_threshold;
}

uvec2 lod_entry(uint list, uint e) { return list == 2u ? roots[e] : lod_list[list][e]; }

// The entry e of the list walked now that holds its k-th triangle: lod_prefix[e] <= k < lod_prefix[e + 1].
uint lod_entry_of(uint k, uint entries) {
  uint lo = 0u, hi = entries - 1u;
  while (lo < hi) {
    uint mid = (lo + hi + 1u) / 2u;
    if (lod_prefix[mid] <= k) lo = mid; else hi = mid - 1u;
  }
  return lo;
}

// Walks the LOD cut (see the header) and draws it with `pass`. Every invocation must call it.
void walk(int pass, inout vec3 sum, inout float weight) {
  uint thread = gl_LocalInvocationID.x;
  uint source = 2u;  // 2: the roots
  uint entries = pass >= 3 ? u_see_through_root_count : u_root_count;
  for (uint round = 0u; round <= NU_MAX_LOD_LEVELS && entries > 0u; ++round) {
    uint target = round & 1u;
    if (thread == 0u) {
      uint triangles_before = 0u;
      bool can_refine = false;
      for (uint e = 0u; e < entries; ++e) {
        uvec2 entry = lod_entry(source, e);
        lod_prefix[e] = triangles_before;
        triangles_before += entry.y >> 16;
        can_refine = can_refine || levels[entry.y & 0xffffu].distance_threshold > 0.0;
      }
      lod_can_refine = can_refine;
      lod_prefix[entries] = triangles_before;
      lod_filled[target] = 0u;
      if (pass == 0) visited += triangles_before;
    }
    barrier();
    uint total = lod_prefix[entries];
    if (!lod_can_refine) {
      // Finest levels only (or LOD off): draw every triangle, no list to fill.
      for (uint k = thread; k < total; k += NU_VIEW_THREADS) {
        uint e = lod_entry_of(k, entries);
        draw(lod_entry(source, e).x + (k - lod_prefix[e]), pass, sum, weight);
      }
      break;
    }
    for (uint base = 0u; base < total; base += NU_VIEW_THREADS) {
      uint k = base + thread;
      uint index = 0u, emit = 0u;
      uvec2 child = uvec2(0u);
      if (k < total) {
        uint e = lod_entry_of(k, entries);
        uvec2 entry = lod_entry(source, e);
        index = entry.x + (k - lod_prefix[e]);
        uint level = entry.y & 0xffffu;
        GpuChildRange range = children[index];
        if (range.count > 0u && refine(index, level)) {
          emit = 1u;
          child = uvec2(range.first, (range.count << 16) | (level + 1u));
        }
      }
      // Inclusive prefix sum of the emits (Hillis-Steele): slots in triangle order.
      emit_scan[thread] = emit;
      barrier();
      for (uint offset = 1u; offset < NU_VIEW_THREADS; offset <<= 1u) {
        uint add = thread >= offset ? emit_scan[thread - offset] : 0u;
        barrier();
        emit_scan[thread] += add;
        barrier();
      }
      uint slot = lod_filled[target] + emit_scan[thread] - emit;
      bool queued = emit == 1u && slot < NU_LOD_LIST_CAPACITY;
      if (queued) lod_list[target][slot] = child;
      if (k < total && !queued) draw(index, pass, sum, weight);
      if (pass == 0 && emit == 1u && !queued) atomicAdd(overflows, 1u);
      barrier();
      if (thread == 0u) lod_filled[target] = min(lod_filled[target] + emit_scan[NU_VIEW_THREADS - 1u], NU_LOD_LIST_CAPACITY);
      barrier();
    }
    entries = lod_filled[target];
    source = target;
    barrier();
  }
}

void main() {
  uint thread = gl_LocalInvocationID.x;
  uint view = u_view_base + gl_WorkGroupID.x;
  uint point_index = view_points[view];
  GpuPoint point = points[point_index];
  view_rotation = view_basis(point.normal);
  view_point = point.position;
  view_offset = view_rotation * point_nudge[point_index].xyz + vec3(0.0, 0.0, u_origin_offset);

  disk_build_rows(thread, NU_VIEW_THREADS);
  for (uint k = thread; k < NU_DISK_PIXELS; k += NU_VIEW_THREADS) {
    pixel_depth[k] = 0xffffffffu;
    pixel_triangle[k] = NU_NO_TRIANGLE;
  }
  if (thread == 0u) {
    rasterized = 0u;
    visited = 0u;
    overflows = 0u;
    background_pixels = 0u;
  }
  barrier();

  vec3 sum = vec3(0.0);
  float weight = 0.0;
  walk(0, sum, weight);  // depth
  barrier();
  walk(1, sum, weight);  // the winning triangle of every pixel
  barrier();
#if NU_TRANSMITTANCE
  // The depth buffer becomes the optical-depth buffer (depths are recomputed from the winners).
  for (uint k = thread; k < NU_DISK_PIXELS; k += NU_VIEW_THREADS) pixel_optics[k] = 0u;
  barrier();
  walk(3, sum, weight);
  barrier();
#endif

#if NU_CAPTURE
  for (uint p = thread; p < uint(NU_VIEW_RES * NU_VIEW_RES); p += NU_VIEW_THREADS) {
    uint i = p % uint(NU_VIEW_RES), j = p / uint(NU_VIEW_RES);
    capture[p] = disk_contains(i, j) ? vec4(shade(disk_index(i, j), disk_direction(i, j)), 1.0) : vec4(0.0);
  }
#endif

  // Shade and sum in a fixed order per thread, then a tree reduction: the summation order never
  // changes. Point-sampled, thread `thread` owns pixels thread, thread + T, ... of the R x R
  // square; area-weighted, it owns the triangles the walk hands it (always the same ones).
#if NU_COVERAGE == NU_COVERAGE_AREA
  walk(2, sum, weight);
  uint open_sky = 0u;
  float sky_through = 0.0;  // transmittance summed over the background pixels
  for (uint k = thread; k < NU_DISK_PIXELS; k += NU_VIEW_THREADS)
    if (pixel_triangle[k] == NU_NO_TRIANGLE) {
      ++open_sky;
      sky_through += pixel_transmittance(k);
    }
  if (open_sky > 0u) atomicAdd(background_pixels, open_sky);
#if NU_TRANSMITTANCE
  partial_sky[thread] = sky_through;
#endif
#else
  for (uint p = thread; p < uint(NU_VIEW_RES * NU_VIEW_RES); p += NU_VIEW_THREADS) {
    uint i = p % uint(NU_VIEW_RES), j = p / uint(NU_VIEW_RES);
    if (disk_contains(i, j)) sum += shade(disk_index(i, j), disk_direction(i, j));
  }
#if NU_TRANSMITTANCE
  walk(4, sum, weight);  // the glow of see-through crossings, per pixel
#endif
#endif
  partial_sum[thread] = sum;
  partial_weight[thread] = weight;
  barrier();
  for (uint stride = NU_VIEW_THREADS / 2u; stride > 0u; stride /= 2u) {
    if (thread < stride) {
      partial_sum[thread] += partial_sum[thread + stride];
      partial_weight[thread] += partial_weight[thread + stride];
#if NU_TRANSMITTANCE && NU_COVERAGE == NU_COVERAGE_AREA
      partial_sky[thread] += partial_sky[thread + stride];
#endif
    }
    barrier();
  }

  if (thread == 0u) {
    float disk_pixels = float(NU_DISK_PIXELS);
#if NU_COVERAGE == NU_COVERAGE_AREA
    float taken = partial_weight[0];
#if NU_TRANSMITTANCE
    // The rest of the disk sees the background as the background pixels do: attenuated.
    vec3 background = background_pixels > 0u ? u_background * (partial_sky[0] / float(background_pixels)) : u_background;
#else
    vec3 background = u_background;
#endif
    vec3 mean = background_pixels == 0u && taken > 0.0
                    ? partial_sum[0] / taken
                    : (partial_sum[0] + max(0.0, disk_pixels - taken) * background) / disk_pixels;
#else
    vec3 mean = partial_sum[0] / disk_pixels;  // = E / pi
#endif
    GpuMaterial material = materials[point.material];
    // L from E by the same expression as the update scheduler's resolve pass
    // (shaders/gi/schedule/schedule_resolve.comp), so both give the same bits.
    vec3 e = 3.14159265358979 * mean;
    irradiance_out[point_index] = vec4(e, 0.0);
    radiance_out[point_index] = vec4(material.emission + material.albedo * e * 0.318309886183791, 0.0);
    stats[view] = GpuViewStats(visited, rasterized, overflows, 0u);
  }
}
