#version 430
// Layout probe: declares one runtime array of every shared struct so that the host can ask the
// driver (program interface queries) for std430 offsets and strides and compare them with the
// C++ side of gpu_layout.h. It is never dispatched for results; the writes keep members live.
#include "gpu_layout.h"

layout(local_size_x = 1) in;

layout(std430, binding = 0) buffer Points { GpuPoint points[]; };
layout(std430, binding = 1) buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = 2) buffer Stats { GpuViewStats stats[]; };
layout(std430, binding = 3) buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = 4) buffer Levels { GpuLodLevel levels[]; };
layout(std430, binding = 5) buffer Children { GpuChildRange children[]; };

void main() {
  points[0].position += points[1].normal;
  points[0].material += points[1].flags;
  materials[0].albedo += materials[1].emission;
  materials[0].kind += uint(materials[1].param);
  triangles[0].a += triangles[1].b + triangles[1].c + triangles[1].material;
  levels[0].first_triangle += levels[1].triangle_count + uint(levels[1].distance_threshold + levels[1].geometric_error);
  children[0].first += children[1].count;
  stats[0].triangles_visited += stats[1].triangles_rasterized + stats[1].queue_overflows + stats[1].reserved;
}
