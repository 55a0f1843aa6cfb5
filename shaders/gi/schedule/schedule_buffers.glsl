// The update scheduler's buffers (gi/update_scheduler.h binds them): one binding per table for
// every pass, so that a pass declares what it touches by using it. Per point unless noted.
#include "gpu_layout.h"

layout(std430, binding = NU_SCHEDULE_BIND_POINTS) readonly buffer Points { GpuPoint points[]; };
layout(std430, binding = NU_SCHEDULE_BIND_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = NU_SCHEDULE_BIND_POINT_LODS) readonly buffer PointLods { GpuPointLod point_lods[]; };
layout(std430, binding = NU_SCHEDULE_BIND_SOURCES) readonly buffer Sources { GpuPointSource sources[]; };
layout(std430, binding = NU_SCHEDULE_BIND_LEVELS) readonly buffer Levels { GpuLodLevel levels[]; };
layout(std430, binding = NU_SCHEDULE_BIND_STATES) buffer States { GpuPointState states[]; };
// x: whose lighting the chosen levels need (1 = needed, 2 = needed by a point in the view frustum);
// y: the point's priority class this frame (NU_PRIORITY_NONE when it is not waiting).
layout(std430, binding = NU_SCHEDULE_BIND_MARKS) buffer Marks { uvec2 marks[]; };
// The frame's counters, then the priority histogram and the staleness histogram.
layout(std430, binding = NU_SCHEDULE_BIND_COUNTERS) buffer Counters {
  GpuScheduleCounters counters;
  uint histogram[NU_PRIORITY_BUCKETS + NU_STALENESS_BINS];
};
// Per NU_SCHEDULE_GROUP points: (taken above the threshold class, in it, and the exclusive prefix
// sums of both over the blocks before).
layout(std430, binding = NU_SCHEDULE_BIND_BLOCKS) buffer Blocks { uvec4 blocks[]; };
layout(std430, binding = NU_SCHEDULE_BIND_QUEUE) buffer Queue { uint queue[]; };  // per view: the point it renders
layout(std430, binding = NU_SCHEDULE_BIND_LIT) buffer Lit { vec4 lit[]; };     // E of the point's latest view
layout(std430, binding = NU_SCHEDULE_BIND_FRESH) buffer Fresh { vec4 fresh[]; }; // E the kernel wrote this frame
layout(std430, binding = NU_SCHEDULE_BIND_IRRADIANCE) buffer Irradiance { vec4 irradiance[]; };  // resolved E
layout(std430, binding = NU_SCHEDULE_BIND_RADIANCE) buffer Radiance { vec4 radiance[]; };      // resolved L: the kernel's input
layout(std430, binding = NU_SCHEDULE_BIND_DISPLAY) buffer Display { vec4 display[]; };        // L blended in over time
// The last two only where a pass defines their names before the include: a compute shader may
// declare at most 16 storage blocks (llvmpipe counts the unused ones too).
#ifdef NU_SCHEDULE_KERNEL_SLICES
// Not per point: the kernel's indirect dispatches, one group count (x, 1, 1) per slice of
// gi::HemisphereKernel::slice_views() queued views (see NU_MAX_VIEWS_PER_GROUP in gpu_layout.h).
layout(std430, binding = NU_SCHEDULE_BIND_KERNEL_SLICES) buffer KernelSlices { uint kernel_slices[]; };
#endif
#ifdef NU_SCHEDULE_VIEW_STATS
// Per queued view: the kernel's counters, with the regions of change detection it walked into.
layout(std430, binding = NU_SCHEDULE_BIND_VIEW_STATS) readonly buffer ViewStats { GpuViewStats view_stats[]; };
#endif

uniform uint u_point_count;

uint point_index() { return gl_GlobalInvocationID.x; }
float max3(vec3 v) { return max(v.x, max(v.y, v.z)); }
bool any_bit(uvec2 mask) { return (mask.x | mask.y) != 0u; }
