#version 430
// The hemisphere view kernel: one workgroup renders the Nusselt-projected hemisphere above one
// point and writes the point's irradiance E = pi * sum(L) / N_disk and outgoing radiance
// L = Le + albedo * E / pi. Visibility is deterministic (DESIGN-NOTES section 2): a depth pass
// (atomicMin on the bits of positive float distances, which order like the floats), an id pass
// (the smallest triangle index among those at the winning depth), then a shade pass per pixel
// and a fixed-order reduction. The same input gives bit-identical output.
//
// Defines: NU_VIEW_RES (8, 16, 32, 64; default 32).
#include "gpu_layout.h"

#ifndef NU_VIEW_RES
#define NU_VIEW_RES 32
#endif

#include "gi/view_frame.glsl"
#include "gi/disk_pixels.glsl"
#include "gi/spherical_triangle.glsl"

layout(local_size_x = NU_VIEW_THREADS) in;

layout(std430, binding = 0) readonly buffer Points { GpuPoint points[]; };
layout(std430, binding = 1) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = 2) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = 3) readonly buffer RadianceIn { vec4 radiance_in[]; };  // per point: what it sends out now
layout(std430, binding = 4) readonly buffer Views { uint view_points[]; };       // the points to render
layout(std430, binding = 5) writeonly buffer IrradianceOut { vec4 irradiance_out[]; };  // per point
layout(std430, binding = 6) writeonly buffer RadianceOut { vec4 radiance_out[]; };      // per point
layout(std430, binding = 7) writeonly buffer Stats { GpuViewStats stats[]; };           // per view

uniform uint u_view_base;        // index into view_points of this dispatch's first view
uniform uint u_triangle_count;
uniform vec3 u_background;       // radiance seen where no triangle is
uniform float u_origin_offset;   // metres between the point and its view origin, along the normal

shared uint pixel_depth[NU_DISK_PIXELS];     // float bits of the nearest distance
shared uint pixel_triangle[NU_DISK_PIXELS];  // winning triangle, NU_NO_TRIANGLE for background
shared vec3 partial_sum[NU_VIEW_THREADS];
shared uint rasterized;

// Loads triangle `index` into view space and sets it up; false when it cannot cover a pixel.
// With `want_bounds` it also computes the pixel bound the rasterizer walks (shading skips it).
bool load_triangle(uint index, mat3 to_view, vec3 origin, bool want_bounds, out SphericalTriangle t,
                   out vec4 bounds) {
  GpuTriangle tri = triangles[index];
  vec3 a = to_view_space(to_view, points[tri.a].position, origin, u_origin_offset);
  vec3 b = to_view_space(to_view, points[tri.b].position, origin, u_origin_offset);
  vec3 c = to_view_space(to_view, points[tri.c].position, origin, u_origin_offset);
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

// Visits every disk pixel inside `bounds` that the triangle covers. Pass 0 lowers the depth,
// pass 1 claims the pixel for the smallest triangle index at the final depth.
void rasterize(uint index, SphericalTriangle t, vec4 bounds, int pass) {
  uvec2 cols = pixel_range(bounds.x, bounds.z);
  uvec2 rows = pixel_range(bounds.y, bounds.w);
  if (int(cols.y) < int(cols.x) || int(rows.y) < int(rows.x)) return;
  for (uint j = rows.x; j <= rows.y; ++j) {
    uint first = max(cols.x, disk_row_first[j]);
    uint last = min(cols.y, uint(NU_VIEW_RES) - 1u - disk_row_first[j]);
    for (uint i = first; i <= last; ++i) {
      vec3 d = disk_direction(i, j);
      if (!spherical_triangle_covers(t, d)) continue;
      uint depth = floatBitsToUint(spherical_triangle_depth(t, d));
      uint k = disk_index(i, j);
      if (pass == 0)
        atomicMin(pixel_depth[k], depth);
      else if (depth == pixel_depth[k])
        atomicMin(pixel_triangle[k], index);
    }
  }
}

// Radiance the pixel sees: the triangle's vertex radiance interpolated at the hit (front side),
// black from the back of an opaque one-sided surface, the background where nothing is hit.
vec3 shade(uint k, vec3 d, mat3 to_view, vec3 origin) {
  uint index = pixel_triangle[k];
  if (index == NU_NO_TRIANGLE) return u_background;
  SphericalTriangle t;
  vec4 unused;
  load_triangle(index, to_view, origin, false, t, unused);
  if (dot(t.normal, d) >= 0.0) return vec3(0.0);
  GpuTriangle tri = triangles[index];
  vec3 w = spherical_triangle_barycentrics(t, d);
  return w.x * radiance_in[tri.a].rgb + w.y * radiance_in[tri.b].rgb + w.z * radiance_in[tri.c].rgb;
}

void main() {
  uint thread = gl_LocalInvocationID.x;
  uint view = u_view_base + gl_WorkGroupID.x;
  uint point_index = view_points[view];
  GpuPoint point = points[point_index];
  mat3 to_view = view_basis(point.normal);
  vec3 origin = point.position;

  disk_build_rows(thread, NU_VIEW_THREADS);
  for (uint k = thread; k < NU_DISK_PIXELS; k += NU_VIEW_THREADS) {
    pixel_depth[k] = 0xffffffffu;
    pixel_triangle[k] = NU_NO_TRIANGLE;
  }
  if (thread == 0u) rasterized = 0u;
  barrier();

  // Pass 0: depth.
  for (uint index = thread; index < u_triangle_count; index += NU_VIEW_THREADS) {
    SphericalTriangle t;
    vec4 bounds;
    if (!load_triangle(index, to_view, origin, true, t, bounds)) continue;
    atomicAdd(rasterized, 1u);
    rasterize(index, t, bounds, 0);
  }
  barrier();
  // Pass 1: the winning triangle of every pixel.
  for (uint index = thread; index < u_triangle_count; index += NU_VIEW_THREADS) {
    SphericalTriangle t;
    vec4 bounds;
    if (load_triangle(index, to_view, origin, true, t, bounds)) rasterize(index, t, bounds, 1);
  }
  barrier();

  // Shade and sum: thread `thread` owns pixels thread, thread + T, ... of the R x R square (in
  // a fixed order), then a tree reduction: the summation order never changes.
  vec3 sum = vec3(0.0);
  for (uint p = thread; p < uint(NU_VIEW_RES * NU_VIEW_RES); p += NU_VIEW_THREADS) {
    uint i = p % uint(NU_VIEW_RES), j = p / uint(NU_VIEW_RES);
    if (disk_contains(i, j)) sum += shade(disk_index(i, j), disk_direction(i, j), to_view, origin);
  }
  partial_sum[thread] = sum;
  barrier();
  for (uint stride = NU_VIEW_THREADS / 2u; stride > 0u; stride /= 2u) {
    if (thread < stride) partial_sum[thread] += partial_sum[thread + stride];
    barrier();
  }

  if (thread == 0u) {
    uint disk_pixels = disk_row_start[NU_VIEW_RES - 1] + disk_row_width(NU_VIEW_RES - 1);
    vec3 mean = partial_sum[0] / float(disk_pixels);  // = E / pi
    GpuMaterial material = materials[point.material];
    irradiance_out[point_index] = vec4(3.14159265358979 * mean, 0.0);
    radiance_out[point_index] = vec4(material.emission + material.albedo * mean, 0.0);
    stats[view] = GpuViewStats(u_triangle_count, rasterized, 0u, 0u);
  }
}
