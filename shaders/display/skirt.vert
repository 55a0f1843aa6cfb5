#version 430
// The skirts that close the display's cracks between levels of detail (render/display_lod.h): a
// quad per edge where the cut changes level, hung from the edge into the surface, along minus its
// corners' normals, by u_hang_per_depth times their view depth (twice the pixels of error the cut
// allows, in metres at that depth). Its corners show their points' radiance, as the edge does.
#include "gpu_layout.h"

layout(std430, binding = NU_DISPLAY_BIND_RADIANCE) readonly buffer Radiance { vec4 radiance[]; };
layout(std430, binding = NU_DISPLAY_BIND_POINTS) readonly buffer Points { GpuPoint points[]; };
layout(std430, binding = NU_DISPLAY_BIND_SKIRTS) readonly buffer Skirts { uint skirts[]; };  // point index | NU_SKIRT_HANG

uniform mat4 u_view_projection;
uniform float u_hang_per_depth;

out vec3 v_world;
out vec3 v_radiance;
out vec3 v_back_radiance;

void main() {
  uint corner = skirts[gl_VertexID], p = corner & ~NU_SKIRT_HANG;
  GpuPoint point = points[p];
  vec3 x = point.position;
  if ((corner & NU_SKIRT_HANG) != 0u) {
    float depth = (u_view_projection * vec4(x, 1.0)).w;
    x -= point.normal * (u_hang_per_depth * max(depth, 0.0));
  }
  v_world = x;
  v_radiance = radiance[p].rgb;
  v_back_radiance = v_radiance;
  gl_Position = u_view_projection * vec4(x, 1.0);
}
