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
layout(std430, binding = 6) buffer Sources { GpuPointSource sources[]; };
layout(std430, binding = 7) buffer PointLods { GpuPointLod point_lods[]; };
layout(std430, binding = 8) buffer States { GpuPointState states[]; };
layout(std430, binding = 9) buffer Counters { GpuScheduleCounters counters[]; };
layout(std430, binding = 10) buffer Nodes { GpuClusterNode nodes[]; };
layout(std430, binding = 11) buffer Cuts { GpuCutEntry cut[]; };
layout(std430, binding = 12) buffer Suns { GpuSun suns[]; };
layout(std430, binding = 13) buffer SunStats { GpuSunStats sun_stats[]; };

void main() {
  points[0].position += points[1].normal;
  points[0].material += points[1].flags;
  materials[0].albedo += materials[1].emission;
  materials[0].kind += uint(materials[1].param);
  triangles[0].a += triangles[1].b + triangles[1].c + triangles[1].material;
  levels[0].first_triangle += levels[1].triangle_count +
                              uint(levels[1].distance_threshold + levels[1].geometric_error + levels[1].lighting_distance);
  children[0].first += children[1].count + uint(children[1].distance_threshold);
  stats[0].triangles_visited += stats[1].triangles_rasterized + stats[1].queue_overflows + stats[1].triangles_culled +
                              stats[1].triangles_recorded + stats[1].loops_cut + stats[1].regions_seen.y;
  sources[0].weight += vec3(sources[1].a + sources[1].b + sources[1].c + sources[1].direct + sources[1].level);
  point_lods[0].first_source += point_lods[1].first_level + point_lods[1].level_count + point_lods[1].flags;
  states[0].flags += states[1].wait + states[1].lit_frame + states[1].level + states[1].seen.y + states[1].affects.y;
  counters[0].apply_groups_x += counters[1].apply_groups_y + counters[1].apply_groups_z + counters[1].queued +
                                 counters[1].threshold_bucket + counters[1].threshold_take + counters[1].needed +
                                 counters[1].waiting + counters[1].overdue + counters[1].visible +
                                 counters[1].visible_pending + counters[1].changed + counters[1].padding +
                                 counters[1].peak_irradiance + counters[1].changed_regions.y +
                                 counters[1].changed_regions_before.y;
  nodes[0].centre += nodes[1].cone_axis * (nodes[1].radius + nodes[1].cone_cos);
  nodes[0].first += nodes[1].count_level + nodes[1].triangles + nodes[1].region;
  cut[0].triangle += uint(cut[1].weight) + cut[2].pixels;
  suns[0].position += suns[1].radiance * suns[1].radius + vec3(suns[1].material);
  sun_stats[0].triangles_tested += sun_stats[1].flags;
}
