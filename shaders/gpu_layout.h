// GPU layouts and limits shared by C++ and GLSL: the single source of truth for every constant
// and std430 struct that crosses the CPU/GPU boundary. C++ includes it directly; shaders include
// it through the Nusselt shader loader (an include of gpu_layout.h). Only types whose std430 layout
// equals their C++ layout appear here (vec3 is always followed by one 4-byte member, uvec2 sits at
// a multiple of 8 bytes), and the
// C++ side checks every size with static_assert; tests also compare the offsets against what the
// GL driver reports for shaders/selftest/layout_probe.comp.
#ifdef __cplusplus
#pragma once
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
namespace nusselt::gpu {
using uint = std::uint32_t;
using glm::dot;
using glm::uvec2;
using glm::uvec4;
using glm::vec3;
using glm::vec4;
#endif
// Constants are macros, not typed constants: GLSL 4.30 accepts only literals and macros in
// layout qualifiers (local_size_x) and #if, and both languages read them the same way.

// ---- Limits --------------------------------------------------------------------------------
// Compute shared memory every supported driver grants (GL 4.3 minimum; llvmpipe's maximum).
#define NU_SHARED_MEMORY_BYTES 32768u
// Invocations per workgroup of the compute self-test (a power of two for its tree reduction).
#define NU_SELFTEST_GROUP_SIZE 128u
// Capacity of a view's shared-memory LOD refinement queue, in child ranges (docs/lod.md):
// two lists of half of it each (the walk's current and next level); at R = 64 the pixels leave
// room for 192 per list only (shaders/gi/hemisphere_view.comp).
#define NU_LOD_QUEUE_CAPACITY 2048u
// llvmpipe ends every loop of a shader invocation once its loops together have run 65,535
// iterations (gallivm's loop limiter: one count per SIMD group for the whole of a workgroup's
// dispatch, never reset), and a view past it silently loses triangles and pixels: the valley at
// R = 32 with LOD off, about 150,000 triangles drawn per view. The kernel ends every view with a
// probe loop of this many trips; a shorter run sets GpuViewStats.loops_cut, and the hosts refuse
// the pass (gi/irradiance_solver.cpp, harness/nusselt_harness/hemisphere.py).
#define NU_LOOP_PROBE_TRIPS 4u
// Once the limit is spent, the loop over a workgroup's views ends too, and its later views are not
// rendered at all: the hosts fill the stats table with this word before a pass, and a view whose
// loops_cut still holds it was never written.
#define NU_VIEW_UNRENDERED 0xffffffffu
// Most LOD levels a mesh set may hold (level 0 is the coarsest).
#define NU_MAX_LOD_LEVELS 8u
// The view hierarchy (engine/scene/cluster_tree.h): a tree of GpuClusterNode over clusters of
// the coarsest level of every instance. A walk entry whose level field is NU_NODE_LEVEL is a range
// of nodes, not of triangles.
#define NU_NODE_LEVEL 0xffffu
// A walk entry (uvec2): .x the first node or triangle of a range, .y its count << 16 | its level
// (NU_NODE_LEVEL for nodes). A range holds at most NU_WALK_MAX_COUNT entries, a scene at most
// 65535 levels. The walk's roots, the tree's nodes and the refinement queue all pack them so; the
// functions below (GLSL and C++ alike) are the one place that knows how.
#define NU_WALK_COUNT_SHIFT 16u
#define NU_WALK_LEVEL_MASK 0xffffu
#define NU_WALK_MAX_COUNT 0xffffu
// Refinement distances scale with a view's resolution R as min(R, this) / 32 (gi::lod_scale, and
// the harness): finer views keep this resolution's cut (BENCHMARKS.md says why).
#define NU_LOD_FINEST_CUT_RES 16u
// Children per inner node of the tree.
#define NU_CLUSTER_TREE_FANOUT 8u
// Most clusters a tree holds: one walk round queues one entry per visible cluster, and at R = 64
// a list holds 192 entries (shaders/gi/hemisphere_view.comp).
#define NU_MAX_CLUSTERS 128u
// Deepest tree: NU_CLUSTER_TREE_FANOUT^4 clusters is more than NU_MAX_CLUSTERS.
#define NU_MAX_CLUSTER_TREE_DEPTH 4u
// Triangles per cluster that meshoptimizer's meshlet builder aims for; clusters of consecutive
// meshlets are merged when a scene would exceed NU_MAX_CLUSTERS.
#define NU_CLUSTER_TRIANGLES 64u
// The same for meshes whose clusters carry normal cones (closed, opaque, one-sided): smaller
// clusters bend less, so more of them face away whole (a far sun's back half).
#define NU_CONE_CLUSTER_TRIANGLES 16u
// Regions of change detection (engine/scene/cluster_tree.h): subtrees of the view hierarchy, at
// most this many, one bit each of a uvec2 mask. A view reports the regions it walked into; the
// scheduler wakes a point when a region its last view walked into changed.
#define NU_CHANGE_REGIONS 64u
#define NU_NO_REGION 0xffffffffu  // GpuClusterNode.region of the nodes above the regions

// ---- Hemisphere views -------------------------------------------------------------------------
// Invocations per view workgroup (one workgroup renders one view at a time).
#define NU_VIEW_THREADS 64u
// One walk per view: the walk records the triangles it hands each invocation in a scratch table
// (binding 14, GpuCutEntry), and the depth, id and shade passes draw that record instead of
// walking again. Each invocation has this many entries; a view whose cut has more (some
// invocation's share overflows) is rendered again after its workgroup's other views, every pass
// walking, as it would be without a record (hemisphere_view.comp).
#define NU_CUT_SLOTS_PER_THREAD 64u
// Workgroups one kernel dispatch runs at most: each renders views g, g + groups, ... so that the
// scratch table holds NU_KERNEL_GROUPS views' records whatever the number of views.
#define NU_KERNEL_GROUPS 1024u
// Views one workgroup renders in one dispatch, at most; more views take more dispatches (the
// solver's chunks, the scheduler's slices). llvmpipe (Mesa's gallivm) gives each invocation 65,535
// loop iterations over its whole run, all loops together, and then leaves every loop at once, so
// a workgroup that looped over many views would silently stop rendering them. A view takes 1,000
// (valley, R = 8) to 5,500 (valley, R = 64) of them per invocation (measured by rendering views in
// one workgroup until they stop: tests/python/test_recorded_cut.py), so four stay within a third.
#define NU_MAX_VIEWS_PER_GROUP 4u
// Views one dispatch renders at most: a scheduler slice.
#define NU_KERNEL_SLICE_VIEWS (NU_KERNEL_GROUPS * NU_MAX_VIEWS_PER_GROUP)
// GpuCutEntry.triangle: the triangle index, with this bit set for a see-through triangle.
#define NU_CUT_SEE_THROUGH 0x80000000u
// Opaque triangles per view that may hide an emitter shaded below the pixel lattice (those that
// touch its pixels; shaders/gi/sharp_emitters.glsl), at most: an entry each after a view's record
// and list in the scratch table (binding 14), and a set-up each after its pixels' in the winner
// table (binding 16).
#define NU_SHARP_OCCLUDERS 256u
// Samples of the emitters shaded below the pixel lattice per view, at most, and occluder tests per
// invocation, at most (the samples shrink as the occluders an emitter may meet grow): each
// invocation tests its share of the samples against the occluders that reach their emitter, and
// llvmpipe allows an invocation 65,535 loop iterations in all (NU_MAX_VIEWS_PER_GROUP), so a view
// keeps within an eighth of it.
#define NU_SHARP_SAMPLES_PER_VIEW 16384u
#define NU_SHARP_TESTS_PER_INVOCATION 8192u
// vec4 per disk pixel in the kernel's winner table (binding 16): the set-up of the triangle the
// pixel shows.
#define NU_WINNER_VEC4S 4u
// Pixel centres inside the unit disk of an R x R view: #{(i, j) : (2i+1-R)^2 + (2j+1-R)^2 < R^2}.
// Only these pixels are stored, so a 64 x 64 view's depth and id buffers fit in 32 KiB.
#define NU_DISK_PIXELS_8 52u
#define NU_DISK_PIXELS_16 208u
#define NU_DISK_PIXELS_32 812u
#define NU_DISK_PIXELS_64 3228u
// The view resolutions the kernel is built for (R x R pixels, each with its NU_DISK_PIXELS_R).
#define NU_VIEW_RESOLUTIONS 8, 16, 32, 64
// Where a point's hemisphere view starts: this many metres along its normal from the point,
// besides its nudge (engine/scene/flatten.h), so that the view does not see its own triangles.
#define NU_VIEW_ORIGIN_OFFSET 1e-5
// 1 / pi: a Lambertian surface of albedo a under irradiance E sends out radiance a E / pi.
#define NU_INV_PI 0.318309886183791
// Rec. 709 luminance of linear RGB (nu_luminance): what the automatic exposure measures
// (engine/render/exposure.h) and what the reference weighs its emitters by.
#define NU_LUMINANCE_R 0.2126
#define NU_LUMINANCE_G 0.7152
#define NU_LUMINANCE_B 0.0722
// The automatic exposure counts a brighter pixel as this bright: one hot pixel (a sun's disk, an
// overflow) must not set the log mean of a whole frame.
#define NU_EXPOSURE_MAX_LUMINANCE 1e9
// How a view turns pixels into irradiance (NU_COVERAGE, a kernel define):
// point-sampled: every disk pixel centre sees one triangle and weighs 1/N_disk of the disk;
// area-weighted: every visible triangle weighs its exact cosine-weighted solid angle, times the
// share of its covered pixel centres that it wins; triangles that cover no pixel centre (a far
// sun) are depth-tested at their centroid instead of vanishing (docs/coverage.md).
#define NU_COVERAGE_POINT 0
#define NU_COVERAGE_AREA 1
// Triangle id of a pixel that sees no triangle (it shows the background radiance).
#define NU_NO_TRIANGLE 0xffffffffu
// See-through materials (transparent sheets, clouds, atmospheres; NU_TRANSMITTANCE, a kernel define
// the host sets when a scene has any): per pixel, the optical depth tau in front of the opaque
// surface it shows, summed with integer atomics (so in any order, to the same bits) in units of
// 1 / NU_OPTICAL_DEPTH_STEPS, and in the low NU_OPTICAL_COUNT_BITS bits the number of see-through
// crossings in front of that surface. The sum must stay below 2^(31 - 6) / 4096 = 8192, so the
// host refuses a volume whose extinction times the scene's extent exceeds NU_MAX_VOLUME_OPTICAL_DEPTH,
// and one sheet adds at most NU_MAX_SHEET_OPTICAL_DEPTH (transmittance 1e-7).
#define NU_OPTICAL_DEPTH_STEPS 4096.0
#define NU_OPTICAL_COUNT_BITS 6u
#define NU_MAX_VOLUME_OPTICAL_DEPTH 2048.0
#define NU_MAX_SHEET_OPTICAL_DEPTH 16.0

// ---- Sunlight (shaders/gi/sun_light.comp, gi/sun_light_pass.h) -------------------------------
// A sun is a distant emissive sphere on a known orbit (engine/scene/sun.h). Its direct light is not
// left to the hemisphere views' pixels, whose horizon ring spans up to 29 degrees at R = 16 and so
// cannot tell a 0.53 degree sun from the wall top below it: the sun pass casts rays over the sun's
// disk from every view origin against the finest triangles inside the disk's cone, and the views
// leave the suns' triangles out (u_sun_count in the kernel). Most suns a scene may have.
#define NU_MAX_SUNS 4u
// Invocations per workgroup of the sun pass (one workgroup per point): a warp on a GPU; on
// llvmpipe about 1.2x faster a point than 64 (fewer lanes wait at each of the walk's barriers),
// and 16 no faster than 32 (BENCHMARKS.md, "The sun pass").
#define NU_SUN_THREADS 32u
// Rays over a sun's disk per point: NU_SUN_RAYS_PER_THREAD per invocation, on a Vogel spiral of
// equal solid angle per ray. 256 leave at most 0.4 % of a point's unoccluded E behind a straight
// edge (the wall of tests/cpp/gi/sun_light_test.cpp, nusselt_harness.bench_sun).
#define NU_SUN_RAYS_PER_THREAD 8u
#define NU_SUN_RAYS (NU_SUN_THREADS * NU_SUN_RAYS_PER_THREAD)
// The sun pass's walk: a stack of walk entries (nu_walk_entry) in shared memory, and the finest
// triangles that reach the disk's cone, tested in batches of at most this many against the rays.
// Each round pushes at most NU_SUN_THREADS entries, one per item, so the stack stays within
// NU_SUN_THREADS entries per level of the hierarchy (tree and LOD levels) plus the roots.
#define NU_SUN_STACK 1536u
#define NU_SUN_CANDIDATES 512u
// GpuSunStats.flags.
#define NU_SUN_STACK_FULL 1u    // the walk's stack overflowed: the point's sunlight is not exact
#define NU_SUN_LOOPS_CUT 2u     // the driver ended the pass's loops early (NU_LOOP_PROBE_TRIPS)
// ---- Update scheduler (shaders/gi/schedule_*.comp, gi/update_scheduler.h) ----------------------
// Invocations per workgroup of the scheduler's per-point passes (a power of two: their scans).
#define NU_SCHEDULE_GROUP 256u
// Point ranges that may move in one frame with regional change detection (set_points: a sun on
// its orbit); more moves in a frame count as a change of everything.
#define NU_MAX_MOVES_PER_FRAME 8u
// Priority classes of the scheduler's histogram; the last one holds the overdue points (waited the
// staleness bound), which are always taken.
#define NU_PRIORITY_BUCKETS 64u
#define NU_PRIORITY_OVERDUE (NU_PRIORITY_BUCKETS - 1u)
#define NU_PRIORITY_NONE 0xffffffffu  // a point that is not waiting (not needed, or up to date)
// Bins of the staleness histogram (frames waited, the last bin: that many or more).
#define NU_STALENESS_BINS 16u
// GpuPointLod.flags: the point receives light (some albedo, or see-through): others only emit.
#define NU_POINT_RECEIVER 1u
// GpuPointState.flags.
#define NU_POINT_DIRTY 1u    // an input changed since the point was last lit
#define NU_POINT_VISIBLE 2u  // inside the player camera's view frustum this frame
#define NU_POINT_LIT 4u      // lit at least once
// ---- Material kinds (GpuMaterial.kind) ------------------------------------------------------
#define NU_MATERIAL_DIFFUSE 0u      // opaque Lambertian: albedo, emission
// Kinds from NU_MATERIAL_TRANSPARENT on are see-through: they hide nothing, they attenuate and glow.
#define NU_MATERIAL_CARD 1u         // two-sided translucent card: param = transmission
#define NU_MATERIAL_TRANSPARENT 2u  // blended sheet: param = opacity
#define NU_MATERIAL_CLOUD 3u        // cloud volume (closed, normals outward): param = extinction per metre
#define NU_MATERIAL_ATMOSPHERE 4u   // atmosphere volume (closed, normals outward): param = extinction per metre

// GpuPoint.flags: the two sides of a two-sided point (a card's vertex). The front is followed by
// its back, at the next index: the same position, the opposite normal, its own view; a card's
// back face shows its corners' backs. Each side sends out Le + albedo / pi * (E_this_side +
// transmission * E_other_side) (gi/two_sided.comp, the scheduler's resolve pass). One-sided
// points have neither flag.
#define NU_SIDE_FRONT 1u
#define NU_SIDE_BACK 2u

// The display's crack-closing skirts (render/display_lod.h, shaders/display/skirt.vert): a corner
// is a point index, with this bit set where it hangs into the surface.
#define NU_SKIRT_HANG 0x80000000u

// ---- Bindings -------------------------------------------------------------------------------
// The hemisphere view kernel's storage buffers (shaders/gi/hemisphere_view.comp; gi/two_sided.comp
// reads and writes the same tables at the same bindings, and so do the hosts that bind them).
#define NU_BIND_POINTS 0
#define NU_BIND_TRIANGLES 1
#define NU_BIND_MATERIALS 2
#define NU_BIND_RADIANCE_IN 3
#define NU_BIND_VIEWS 4
#define NU_BIND_IRRADIANCE_OUT 5
#define NU_BIND_RADIANCE_OUT 6
#define NU_BIND_STATS 7
#define NU_BIND_NUDGES 8
#define NU_BIND_CHILDREN 9
#define NU_BIND_LEVELS 10
#define NU_BIND_ROOTS 11
#define NU_BIND_CAPTURE 12
#define NU_BIND_NODES 13
#define NU_BIND_CUTS 14
#define NU_BIND_VIEW_COUNT 15
#define NU_BIND_WINNERS 16
// The sun pass's own tables (shaders/gi/sun_light.comp; it reads the points, triangles, materials,
// views, nudges, child ranges, roots and nodes at the kernel's bindings above).
#define NU_BIND_SUNS 17
#define NU_BIND_TRIANGLE_BOUNDS 18
#define NU_BIND_SUN_LIGHT_OUT 19
#define NU_BIND_SUN_STATS 20
// The texture units of the tables the kernel reads as buffer textures (NU_TEXEL_TABLES), and the
// image unit of the winner table.
#define NU_UNIT_POINTS 0
#define NU_UNIT_TRIANGLES 1
#define NU_UNIT_RADIANCE_IN 2
#define NU_UNIT_MATERIALS 3
#define NU_UNIT_CHILDREN 4
#define NU_UNIT_WINNERS 5
#define NU_UNIT_NODES 6
#define NU_UNIT_ROOTS 7
#define NU_UNIT_LEVELS 8
#define NU_IMAGE_WINNERS 0
// The kernel (with u_sun_count > 0) reads each point's direct sunlight here.
#define NU_UNIT_SUN_LIGHT 9
// The update scheduler's storage buffers (shaders/gi/schedule/schedule_buffers.glsl).
#define NU_SCHEDULE_BIND_POINTS 0
#define NU_SCHEDULE_BIND_MATERIALS 1
#define NU_SCHEDULE_BIND_POINT_LODS 2
#define NU_SCHEDULE_BIND_SOURCES 3
#define NU_SCHEDULE_BIND_LEVELS 4
#define NU_SCHEDULE_BIND_STATES 5
#define NU_SCHEDULE_BIND_MARKS 6
#define NU_SCHEDULE_BIND_COUNTERS 7
#define NU_SCHEDULE_BIND_BLOCKS 8
#define NU_SCHEDULE_BIND_QUEUE 9
#define NU_SCHEDULE_BIND_LIT 10
#define NU_SCHEDULE_BIND_FRESH 11
#define NU_SCHEDULE_BIND_IRRADIANCE 12
#define NU_SCHEDULE_BIND_RADIANCE 13
#define NU_SCHEDULE_BIND_DISPLAY 14
#define NU_SCHEDULE_BIND_KERNEL_SLICES 15
#define NU_SCHEDULE_BIND_VIEW_STATS 16

// The display pass's storage buffers (engine/render/display_pass.cpp, shaders/display/).
#define NU_DISPLAY_BIND_MATERIALS 0
#define NU_DISPLAY_BIND_RADIANCE 1
#define NU_DISPLAY_BIND_POINTS 2
#define NU_DISPLAY_BIND_SKIRTS 3

// ---- std430 structs -------------------------------------------------------------------------
// One lit point: a vertex of an LOD level (every level's vertices are points).
struct GpuPoint {
  vec3 position;  // metres, world space
  uint material;  // index into the material table
  vec3 normal;    // unit length
  uint flags;     // NU_SIDE_FRONT, NU_SIDE_BACK or zero
};

// One material; colours are linear RGB.
struct GpuMaterial {
  vec3 albedo;    // diffuse reflectance, each channel in [0, 1)
  uint kind;      // NU_MATERIAL_*
  vec3 emission;  // emitted radiance Le, W/(m^2 sr) per channel
  float param;    // kind-specific parameter (see the kinds above)
};

// One triangle of a mesh level: three indices into the point table and a material index.
// Winding is counter-clockwise seen from the front (the side whose radiance the points carry).
struct GpuTriangle {
  uint a, b, c;
  uint material;
};

// One level of one mesh instance in the flattened triangle table. Level 0 is the coarsest; a
// triangle of a non-finest level is replaced by its children when the view point is closer than
// distance_threshold (docs/lod.md).
struct GpuLodLevel {
  uint first_triangle;       // index of the level's first triangle in the triangle table
  uint triangle_count;
  float distance_threshold;  // metres; refine closer than this (0 on the finest level)
  float geometric_error;     // metres; largest distance of the finer surface from this level
  // Metres: the scheduler lights a point from this level (or a coarser one) where it is at least
  // this far from the player camera (gi/update_scheduler.h); at most distance_threshold, nearer
  // where the level lights what it stands for from farther than its geometry must show it.
  float lighting_distance;
};

// The children of one triangle of a non-finest level: a contiguous range of the next level, as
// indices into the triangle table. Parallel to the triangle table (count 0 on finest levels).
struct GpuChildRange {
  uint first;
  uint count;
  // A view refines the triangle where its nearest point is closer than this times the view's
  // scale (gi::lod_scale): 16 x the triangle's own geometric error (the largest distance of a
  // finest-level point below it from it: a pixel of an R = 32 view), at most its level's
  // distance_threshold; metres, world space; 0 on finest levels.
  float distance_threshold;
};

// Counters one view writes for the host's statistics.
struct GpuViewStats {
  uint triangles_visited;     // triangles tested against LOD thresholds
  uint triangles_rasterized;  // triangles that reached the rasterizer
  uint queue_overflows;       // refinements refused because the queue was full
  uint triangles_culled;      // coarsest-level triangles under the tree nodes the view culled whole
  uint triangles_recorded;    // triangles of the recorded cut (0: it overflowed, every pass walked)
  uint loops_cut;             // nonzero: the driver ended the view's loops early (NU_LOOP_PROBE_TRIPS)
  // The regions of change detection (bit r: NU_CHANGE_REGIONS) of the nodes the view walked into,
  // that is, did not cull; all bits when its walk started from triangle ranges (no hierarchy).
  uvec2 regions_seen;
};

// One triangle of a view's recorded cut (binding 14): its index written by the walk, the rest by
// the depth pass. weight: area-weighted, the triangle's projected solid angle in pixels per pixel
// centre it covers (> 0), minus that solid angle when it covers none (< 0: shaded at its
// centroid), 0 when it adds nothing.
struct GpuCutEntry {
  uint triangle;  // index, | NU_CUT_SEE_THROUGH for see-through materials
  // Opaque triangles, area-weighted: projected solid angle over the pixel centres covered, or its
  // negative when none is covered (the sign bit says so, also for 0: shaded per triangle).
  float weight;
  // Opaque triangles: the pixels its bound touches, a pixel wider on every side than the centres
  // it can cover (columns lo, rows lo, columns hi, rows hi; 8 bits each), for the sharp emitters'
  // occluder list (shaders/gi/sharp_emitters.glsl).
  uint pixels;
};

// One node of the view hierarchy (engine/scene/cluster_tree.h): a cluster (a range of triangles of
// an instance's coarsest level) or an inner node over up to NU_CLUSTER_TREE_FANOUT nodes. The
// bounds hold for everything below the node, every LOD level included, so that a view skips the
// node whole when the sphere lies below its horizon, or when every front normal below faces away
// from the view origin (cone_cos > 0: only for closed, opaque, one-sided meshes, whose back faces
// never show).
struct GpuClusterNode {
  vec3 centre;       // bounding sphere, world space
  float radius;
  vec3 cone_axis;    // unit
  float cone_cos;    // every triangle normal below is within acos(cone_cos) of cone_axis; <= 0: no cone
  uint first;        // the children, as a walk entry: first node or triangle,
  uint count_level;  // count << 16 | level (NU_NODE_LEVEL: a range of nodes)
  uint triangles;    // coarsest-level triangles below (statistics)
  uint region;       // the region of change detection it lies in, NU_NO_REGION above the regions
};

// One sun at the time of a pass (engine/scene/sun_table.h): the sphere's centre and radius seen
// from anywhere in the scene (the disk's angular radius follows from each point's distance), the
// radiance of its surface and its material, whose triangles the views leave out.
struct GpuSun {
  vec3 position;  // world space, metres
  float radius;   // metres
  vec3 radiance;  // W/(m^2 sr) per channel
  uint material;  // index into the material table
};
// What the sun pass did for one point.
struct GpuSunStats {
  uint triangles_tested;  // finest triangles that reached a sun's cone (tested against its rays)
  uint flags;             // NU_SUN_STACK_FULL | NU_SUN_LOOPS_CUT, or NU_VIEW_UNRENDERED before the pass
};

// Where a point's lighting comes from at one LOD level of its instance (gi/lighting_lod.h): the
// point itself when it is a vertex of that level (direct = 1, a = b = c = the point, weight = (1, 0,
// 0)), else the closest point of a triangle of that level, as barycentric weights of its corners.
struct GpuPointSource {
  uint a, b, c;
  uint direct;
  vec3 weight;  // sums to 1, each in [0, 1]
  uint level;   // index into the level table
};
// Per point: its sources, one per level of its instance, coarsest first.
struct GpuPointLod {
  uint first_source;
  uint first_level;  // of its instance, in the level table
  uint level_count;
  uint flags;        // NU_POINT_RECEIVER
};
// The scheduler's per-point state.
struct GpuPointState {
  uint flags;      // NU_POINT_DIRTY | NU_POINT_VISIBLE | NU_POINT_LIT
  uint wait;       // frames waited while needed and dirty
  uint lit_frame;  // frame of the last view rendered for it
  uint level;      // lighting level chosen this frame (0: coarsest of its instance)
  uvec2 seen;      // regions of change detection its last view walked into (all before its first)
  uvec2 affects;   // regions whose views see a change of its irradiance (gi/change_regions.h)
};
// The scheduler's counters for one frame; the first three words are an indirect dispatch (the
// kernel's are in a table of slices of their own, schedule_buffers.glsl).
struct GpuScheduleCounters {
  uint apply_groups_x, apply_groups_y, apply_groups_z;     // NU_SCHEDULE_GROUP views per group
  uint queued;            // views in this frame's queue
  uint threshold_bucket;  // priority class where the budget ran out
  uint threshold_take;    // points taken from that class (the first ones in point order)
  uint needed;            // points whose lighting is needed at their chosen level
  uint waiting;           // needed and dirty
  uint overdue;           // waited the staleness bound: taken whatever the budget
  uint visible;           // needed and inside the view frustum
  uint visible_pending;   // of those, not lit since the last change of the lights
  uint changed;           // some view of this frame changed its point beyond the tolerance
  uint peak_irradiance;   // float bits of the largest irradiance channel any view wrote (kept)
  uint padding;           // the uvec2s at a multiple of 8 bytes
  uvec2 changed_regions;         // the regions those changes affect (GpuPointState.affects)
  uvec2 changed_regions_before;  // the previous frame's, and what the host moved: what this frame reads
};
#ifdef __cplusplus
#define NUSSELT_SHARED_FUNCTION inline
#else
#define NUSSELT_SHARED_FUNCTION
#endif
// Walk entries (NU_WALK_COUNT_SHIFT): packing and unpacking, the same text in both languages.
NUSSELT_SHARED_FUNCTION uvec2 nu_walk_entry(uint first, uint count, uint level) {
  return uvec2(first, (count << NU_WALK_COUNT_SHIFT) | level);
}
NUSSELT_SHARED_FUNCTION uint nu_walk_count(uint count_level) { return count_level >> NU_WALK_COUNT_SHIFT; }
NUSSELT_SHARED_FUNCTION uint nu_walk_level(uint count_level) { return count_level & NU_WALK_LEVEL_MASK; }
NUSSELT_SHARED_FUNCTION float nu_luminance(vec3 c) {
  return dot(c, vec3(NU_LUMINANCE_R, NU_LUMINANCE_G, NU_LUMINANCE_B));
}

#ifdef __cplusplus
// The resolutions as a list, for option checks and loops.
inline constexpr int kViewResolutions[] = {NU_VIEW_RESOLUTIONS};
static_assert(sizeof(GpuPoint) == 32, "GpuPoint must match its std430 layout");
static_assert(sizeof(GpuMaterial) == 32, "GpuMaterial must match its std430 layout");
static_assert(sizeof(GpuTriangle) == 16, "GpuTriangle must match its std430 layout");
static_assert(sizeof(GpuLodLevel) == 20, "GpuLodLevel must match its std430 layout");
static_assert(sizeof(GpuChildRange) == 12, "GpuChildRange must match its std430 layout");
static_assert(sizeof(GpuViewStats) == 32, "GpuViewStats must match its std430 layout");
static_assert(NU_MAX_VIEWS_PER_GROUP <= 32, "the kernel's main() keeps a bit per view of a workgroup's dispatch");
static_assert(sizeof(GpuClusterNode) == 48, "GpuClusterNode must match its std430 layout");
static_assert(sizeof(GpuCutEntry) == 12, "GpuCutEntry must match its std430 layout");
static_assert(sizeof(GpuPointSource) == 32, "GpuPointSource must match its std430 layout");
static_assert(sizeof(GpuPointLod) == 16, "GpuPointLod must match its std430 layout");
static_assert(sizeof(GpuPointState) == 32, "GpuPointState must match its std430 layout");
static_assert(sizeof(GpuScheduleCounters) == 72, "GpuScheduleCounters must match its std430 layout");
static_assert(sizeof(GpuSun) == 32, "GpuSun must match its std430 layout");
static_assert(sizeof(GpuSunStats) == 8, "GpuSunStats must match its std430 layout");
}  // namespace nusselt::gpu
#endif
