#version 430
// Flat-scene probe: reads every element of the flattened scene's tables through the std430
// declarations of gpu_layout.h and writes each member's bits to a plain uint array, so that the
// host can check that the driver reads exactly the bytes the flattener wrote (the GPU half of
// the flattening round-trip test).
#include "gpu_layout.h"

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer Points { GpuPoint points[]; };
layout(std430, binding = 1) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = 2) readonly buffer Children { GpuChildRange children[]; };
layout(std430, binding = 3) readonly buffer Levels { GpuLodLevel levels[]; };
layout(std430, binding = 4) readonly buffer Materials { GpuMaterial materials[]; };
// Per element, the members in declaration order: 8 words a point, 4 a triangle, 3 a child
// range, 4 a level, 8 a material.
layout(std430, binding = 5) writeonly buffer PointWords { uint point_words[]; };
layout(std430, binding = 6) writeonly buffer TriangleWords { uint triangle_words[]; };
layout(std430, binding = 7) writeonly buffer ChildWords { uint child_words[]; };
layout(std430, binding = 8) writeonly buffer LevelWords { uint level_words[]; };
layout(std430, binding = 9) writeonly buffer MaterialWords { uint material_words[]; };

uniform uvec4 u_counts;  // points, triangles (= child ranges), levels, materials

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < u_counts.x) {
    GpuPoint p = points[i];
    uint[8] w = uint[8](floatBitsToUint(p.position.x), floatBitsToUint(p.position.y), floatBitsToUint(p.position.z),
                        p.material, floatBitsToUint(p.normal.x), floatBitsToUint(p.normal.y),
                        floatBitsToUint(p.normal.z), p.flags);
    for (uint k = 0u; k < 8u; ++k) point_words[8u * i + k] = w[k];
  }
  if (i < u_counts.y) {
    GpuTriangle t = triangles[i];
    triangle_words[4u * i + 0u] = t.a;
    triangle_words[4u * i + 1u] = t.b;
    triangle_words[4u * i + 2u] = t.c;
    triangle_words[4u * i + 3u] = t.material;
    child_words[3u * i + 0u] = children[i].first;
    child_words[3u * i + 1u] = children[i].count;
    child_words[3u * i + 2u] = floatBitsToUint(children[i].distance_threshold);
  }
  if (i < u_counts.z) {
    GpuLodLevel l = levels[i];
    level_words[5u * i + 0u] = l.first_triangle;
    level_words[5u * i + 1u] = l.triangle_count;
    level_words[5u * i + 2u] = floatBitsToUint(l.distance_threshold);
    level_words[5u * i + 3u] = floatBitsToUint(l.geometric_error);
    level_words[5u * i + 4u] = floatBitsToUint(l.lighting_distance);
  }
  if (i < u_counts.w) {
    GpuMaterial m = materials[i];
    uint[8] w = uint[8](floatBitsToUint(m.albedo.x), floatBitsToUint(m.albedo.y), floatBitsToUint(m.albedo.z), m.kind,
                        floatBitsToUint(m.emission.x), floatBitsToUint(m.emission.y), floatBitsToUint(m.emission.z),
                        floatBitsToUint(m.param));
    for (uint k = 0u; k < 8u; ++k) material_words[8u * i + k] = w[k];
  }
}
