#version 430
// The hemisphere view kernel: one workgroup renders the Nusselt-projected hemisphere above one
// point and writes the point's irradiance E and outgoing radiance L = Le + albedo * E / pi.
// Visibility is deterministic (docs/visibility.md): a depth pass (atomicMin on the bits of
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
// Triangle selection (gi/lod_walk.glsl, docs/lod.md): the depth pass walks the cut.
// The walk starts from the roots the host gives: the top of the scene's view hierarchy (a tree of
// clusters of every instance's coarsest level, engine/scene/cluster_tree.h), or plain triangle
// ranges. A node whose bounds lie wholly below the view's horizon, or whose every triangle faces
// away from the view origin, is skipped with everything below it; other nodes hand on their
// children. A triangle with children whose nearest point is closer to the view origin than its
// own refinement distance (GpuChildRange; scaled by the view's resolution and the host's
// tolerance in pixels: the stored distance is the one at which the triangle's geometric error is
// a pixel of an R = 32 view) hands its child range on to the next round's list in shared memory;
// every other triangle is drawn. Positions in the next list follow the items' order (a ballot of
// the invocations that emit, each counting the bits below its own; never an atomic counter), so
// the cut, the thread that draws each triangle and therefore every sum are the same on every run.
// A range that begins where the range of the item before it ends (neighbouring triangles' children
// are neighbours) joins that item's entry: the list holds fewer entries for the same items in the
// same order.
// When a round's refinements do not fit in the list, the round is decided again with its
// refinement distances halved until they do (the nearest triangles keep theirs); the parents left
// are drawn and counted as overflows. Roots at the finest levels turn LOD off.
//
// One walk per view: the walk records every triangle it would draw in its invocation's share of a
// scratch table (binding 14: entry n of invocation i at slot n * NU_VIEW_THREADS + i), and the depth
// pass then draws each invocation's share (not inside the walk's steps: see "Cost on a CPU
// rasterizer"), storing each entry's weight a_T / c_T, or -a_T when it covers no pixel centre,
// and its pixel box. The id pass then claims pixels with record slots (atomicMin: the smallest
// slot at the final depth, as deterministic as the smallest index), but only for the triangles
// that were in front at some pixel when the depth pass drew them, dealt out evenly (the others
// cannot win a pixel; draw_recorded_depth). The shade pass sums per pixel, the winner's radiance times
// its weight, which is the per-triangle sum below gathered in another order; the see-through and
// sub-pixel triangles are shaded per triangle from one list. A view whose cut some invocation's
// share of the record cannot hold writes nothing: once the workgroup has rendered its views,
// it renders each such view again with every pass walking the cut (the path of a kernel without
// a record, u_cut_slots = 0), bit for bit what that kernel gives. Not inside render_view: llvmpipe
// runs every branch's code, so a fallback walk in each pass cost every view a masked lap of the
// walk per pass (6 % of the kernel's instructions on the valley), where one masked lap of the
// walking render per workgroup is all that is left. Workgroup g renders views g, g + groups, ...
// of the dispatch, reusing its share of the scratch tables.
//
// Each pixel's winner is set up once: after the id pass the set-up of the triangle each pixel
// shows goes to a scratch table (binding 16), which the optical-depth, glow and shade passes and
// the sub-pixel depth tests read instead of loading and setting up the winner again for every
// see-through layer and every sub-pixel neighbour (fill_winners).
//
// See-through materials (NU_TRANSMITTANCE = 1; the host compiles this variant only for scenes
// that have transparent sheets, clouds or atmospheres, so that others never pay for it). They take
// no part in the depth and id passes: they hide nothing. After the id pass the depth buffer is
// reused for optical depth (see NU_OPTICAL_DEPTH_STEPS in gpu_layout.h): every see-through
// triangle adds, at each pixel centre it covers, what it does to the optical depth tau in front of
// the opaque surface t_o the pixel shows (from the winner's set-up, bit-identical to the depth
// pass):
// - a sheet of opacity a in front of t_o adds -ln(1 - a);
// - a volume of extinction s bounded by a closed mesh with outward normals adds s * t where the
//   ray leaves it and -s * t where it enters, with t clamped to t_o: the sum is s times the length
//   of ray inside the volume before t_o, also when the view point or the opaque surface is inside.
// Integer atomics make the sum independent of the order. Without a record these passes walk only
// the roots of the instances that hold see-through materials (the host puts them first). The opaque surface (or the background)
// is then seen with transmittance exp(-tau), and each see-through crossing in front of it glows
// with its interpolated vertex radiance times (1 - exp(-tau)) / (crossings in front): exact for
// one layer, an order-independent share of the absorbed light for several. A card is opaque and
// shows its back face with the radiance of its corners' backs (two-sided points, NU_SIDE_* in
// gpu_layout.h), which gi/two_sided.comp gives the light the card lets through.
//
// Sharp emitters (NU_SHARP_EMITTERS = 1, `nusselt irradiance --sharp-emitters`; area-weighted, R up
// to 32): the opaque emitting triangles of a recorded cut are shaded from samples inside them,
// tested exactly against the triangles that may stand in front, instead of from the pixels they
// win: their partial occlusion no longer depends on R (gi/sharp_emitters.glsl).
//
// Cost on a CPU rasterizer: llvmpipe runs eight invocations in the lanes of one SIMD register, and
// every read or write of a table or of shared memory whose address is not a constant, every
// atomic too, becomes a loop over the lanes (about three quarters of the kernel's time on the
// valley). So the kernel reads each table entry once where it can and passes it on (a triangle,
// its corners, a row of the disk table, a see-through triangle's material and corner radiance),
// reads a winner's set-up only as far as a test needs it, and counts per invocation instead of
// with an atomic per triangle. An array written at a per-invocation index is such a loop too
// (projected_solid_angle.glsl builds its clipped polygon with selects instead). And llvmpipe never
// skips code: both sides of every branch run, under a mask, for every SIMD register of
// invocations, and every loop body at least once; so what the walk's steps know alike in every
// invocation (the list's fill, whether it refused a range) stays in registers, not in shared
// memory, and its scans read wide words (gi/lod_walk.glsl). On a GPU these cost little either way.
//
// Defines: NU_VIEW_RES (8, 16, 32, 64; default 32), NU_COVERAGE (default NU_COVERAGE_AREA),
// NU_PROFILE_STAGE (see below), NU_TRANSMITTANCE (0 or 1; default 0), NU_SHARP_EMITTERS (0 or 1;
// default 0), NU_CAPTURE (0 or 1; default 0: 1 also writes every pixel's radiance, what the view
// shows, to binding 12 for display; the sums are unchanged), NU_TEXEL_TABLES (0 or 1; default 0:
// 1 reads the point, triangle, radiance, material, child-range, node, root and level tables as
// buffer textures and the winner table as an image, the engine's choice and the Python harness's
// default).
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
#ifndef NU_SHARP_EMITTERS
#define NU_SHARP_EMITTERS 0
#endif
#ifndef NU_TEXEL_TABLES
#define NU_TEXEL_TABLES 0
#endif
// For profiling only (`nusselt irradiance --profile`): how far the view gets, so that the time of
// each pass is the difference between two stages. 0 walks the cut without drawing, 1 adds the
// depth pass, 2 the id pass, 3 the optical-depth pass, 4 (the default) is the whole kernel. Below
// 4 the output is not the irradiance.
#ifndef NU_PROFILE_STAGE
#define NU_PROFILE_STAGE 4
#endif

#include "gi/view_frame.glsl"
#include "gi/disk_pixels.glsl"
#include "gi/spherical_triangle.glsl"
#include "gi/projected_solid_angle.glsl"
#include "gi/closest_point.glsl"

// The passes over the cut. See-through triangles take part in PASS_SHADE to PASS_GLOW only, opaque
// ones in PASS_DEPTH to PASS_SHADE.
#define PASS_DEPTH 0          // lowers each covered pixel's depth (atomicMin on float bits)
#define PASS_ID 1             // claims the pixel for the smallest triangle index at the final depth
#define PASS_SHADE 2          // area-weighted shading of every triangle
#define PASS_OPTICAL_DEPTH 3  // NU_TRANSMITTANCE: see-through triangles add their optical depth
#define PASS_GLOW 4           // NU_TRANSMITTANCE, point-sampled: the glow of see-through crossings
#define PASS_RECORD 5         // the depth pass's walk: records the cut, which the depth pass then draws

// What the caller of rasterize, shade_triangle or shade_sub_pixel knows of the triangle's
// material: a constant at every call, so that the code it rules out is not compiled into that
// copy (llvmpipe would run it, masked, for every triangle: see "Cost on a CPU rasterizer").
#define MATERIAL_UNKNOWN 0      // read from the triangle's material
#define MATERIAL_OPAQUE 1       // opaque (recorded as such)
#define MATERIAL_SEE_THROUGH 2  // see-through (recorded as such)

// Entries per LOD list (two lists, ping-pong). A 64 x 64 view's pixels leave little shared memory.
#if NU_VIEW_RES == 64
#define NU_LOD_LIST_CAPACITY 192u
#else
#define NU_LOD_LIST_CAPACITY (NU_LOD_QUEUE_CAPACITY / 2u)
#endif
// Sharp emitters (gi/sharp_emitters.glsl), area-weighted only: at most this many per view (what
// shared memory leaves beside the pixels and the LOD lists; none at R = 64, whose pixels leave none).
// (NU_SHARP_ON: the variant has them. Preprocessor conditions take no `u` suffix in glslang.)
#if NU_SHARP_EMITTERS && NU_COVERAGE == NU_COVERAGE_AREA && NU_VIEW_RES <= 32
#define NU_SHARP_ON 1
#else
#define NU_SHARP_ON 0
#endif
#if NU_VIEW_RES <= 16
#define NU_SHARP_CAPACITY 128u
#else
#define NU_SHARP_CAPACITY 64u
#endif
#define NU_SHARP_PER_THREAD ((NU_SHARP_CAPACITY + NU_VIEW_THREADS - 1u) / NU_VIEW_THREADS)
// Rows of the scratch tables a workgroup keeps for the sharp emitters' occluders (the host
// allocates them only for this variant: gi::HemisphereKernel::bind_scratch).
#if NU_SHARP_EMITTERS
#define NU_SHARP_OCCLUDER_ROWS NU_SHARP_OCCLUDERS
#else
#define NU_SHARP_OCCLUDER_ROWS 0u
#endif
// Samples per side of a triangle, at least and at most, and at least for one that an occluder may
// hide (within the budget): a sun smaller than a pixel has a few dozen triangles, and its visible
// share must change smoothly as its rings pass behind an edge (8 x 8 keeps each 0.05 degree step
// within 0.55 % of the exact change, 4 x 4 within 1.2 %: tests/python/test_sharp_emitters.py).
#define NU_SHARP_MIN_SIDE 4.0
#define NU_SHARP_MIN_TESTED_SIDE 8.0
#define NU_SHARP_MAX_SIDE 32.0
// Halvings of the refinement distances a round that overflows its list may try (gi/lod_walk.glsl).
#define NU_LOD_TIGHTENINGS 32u

layout(local_size_x = NU_VIEW_THREADS) in;

layout(std430, binding = NU_BIND_POINTS) readonly buffer Points { GpuPoint points[]; };
layout(std430, binding = NU_BIND_TRIANGLES) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = NU_BIND_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = NU_BIND_RADIANCE_IN) readonly buffer RadianceIn { vec4 radiance_in[]; };  // per point: what it sends out now
layout(std430, binding = NU_BIND_VIEWS) readonly buffer Views { uint view_points[]; };       // the points to render
layout(std430, binding = NU_BIND_IRRADIANCE_OUT) writeonly buffer IrradianceOut { vec4 irradiance_out[]; };  // per point
layout(std430, binding = NU_BIND_RADIANCE_OUT) writeonly buffer RadianceOut { vec4 radiance_out[]; };      // per point
layout(std430, binding = NU_BIND_STATS) writeonly buffer Stats { GpuViewStats stats[]; };           // per view
// Per point, world space: how far the view origin moves into the point's own triangles (w unused).
layout(std430, binding = NU_BIND_NUDGES) readonly buffer Nudges { vec4 point_nudge[]; };
layout(std430, binding = NU_BIND_CHILDREN) readonly buffer Children { GpuChildRange children[]; };  // per triangle
layout(std430, binding = NU_BIND_LEVELS) readonly buffer Levels { GpuLodLevel levels[]; };
// Where the walk starts: walk entries (nu_walk_entry, gpu_layout.h); level
// NU_NODE_LEVEL: a range of nodes of the view hierarchy (binding 13), else of triangles.
layout(std430, binding = NU_BIND_ROOTS) readonly buffer Roots { uvec2 roots[]; };
layout(std430, binding = NU_BIND_NODES) readonly buffer Nodes { GpuClusterNode nodes[]; };
// Scratch: per workgroup, 2 * NU_VIEW_THREADS * u_cut_slots + NU_SHARP_OCCLUDER_ROWS entries: the record of
// its view's cut (see "One walk per view" in the header; entry n of invocation i at
// n * NU_VIEW_THREADS + i), the shade pass's list of copies of its entries (shade_recorded), and the sharp
// emitters' occluder list (gi/sharp_emitters.glsl).
layout(std430, binding = NU_BIND_CUTS) coherent buffer Cuts { GpuCutEntry cut[]; };
// Scratch: per workgroup, NU_WINNER_VEC4S per disk pixel, the winner table (fill_winners), then as
// many per occluder of the sharp emitters (gi/sharp_emitters.glsl).
layout(std430, binding = NU_BIND_WINNERS) coherent buffer Winners { vec4 winner_table[]; };
// Its reads and writes: with NU_TEXEL_TABLES through image unit 0, a view of the same buffer
// (imageLoad and imageStore cost llvmpipe less than storage-buffer accesses), else as above.
#if NU_TEXEL_TABLES
layout(rgba32f, binding = NU_IMAGE_WINNERS) coherent uniform imageBuffer winner_image;
vec4 winner_get(uint i) { return imageLoad(winner_image, int(i)); }
void winner_put(uint i, vec4 v) { imageStore(winner_image, int(i), v); }
#else
vec4 winner_get(uint i) { return winner_table[i]; }
void winner_put(uint i, vec4 v) { winner_table[i] = v; }
#endif
#if !NU_CAPTURE
// With u_view_count_slot >= 0, the number of views is view_count_table[u_view_count_slot] (the
// update scheduler's counters, written on the GPU) less u_view_base, else u_view_count.
layout(std430, binding = NU_BIND_VIEW_COUNT) readonly buffer ViewCount { uint view_count_table[]; };
#endif  // the capture variant renders one view of a direct dispatch (and stays within 16 storage blocks)
#if NU_CAPTURE
// R x R pixels, row by row: the radiance each pixel shows (w = 1 inside the disk, 0 outside).
layout(std430, binding = NU_BIND_CAPTURE) writeonly buffer Capture { vec4 capture[]; };
#endif

uniform uint u_view_base;        // index into view_points of this dispatch's first view
// Views from there (workgroup g renders g, g + groups, ..., at most NU_MAX_VIEWS_PER_GROUP: see
// gpu_layout.h); with u_view_count_slot >= 0, at most that many.
uniform uint u_view_count;
uniform int u_view_count_slot;
uniform uint u_cut_slots;        // record entries per invocation (0: never record, every pass walks)
uniform uint u_root_count;
// The first roots belong to the instances that hold see-through materials (the host orders them
// so): the optical-depth and glow passes walk only those, not the whole cut again.
uniform uint u_see_through_root_count;
uniform vec3 u_background;       // radiance seen where no triangle is
uniform float u_origin_offset;   // metres between the point and its view origin, along the normal
// Refinement distances are multiplied by this: R / 32 (at most 1/2) for a level's error to stay
// within the host's tolerance in pixels of this view's resolution (gi::lod_scale).
uniform float u_lod_scale;
// The suns from the sun pass (shaders/gi/sun_light.comp), exact at every elevation: with
// u_sun_count > 0 the views leave out the triangles of those suns' materials and add the pass's
// light per point to their irradiance; 0 (no suns, or --suns-in-views) draws every triangle. A
// uniform, not a define: a second variant of every kernel configuration would cost llvmpipe a
// compilation each (about 20 s), for a uniform branch per triangle.
uniform uvec4 u_sun_materials;  // the suns' material indices, the first u_sun_count of them
uniform uint u_sun_count;
layout(binding = NU_UNIT_SUN_LIGHT) uniform samplerBuffer sun_light_texels;  // per point: the suns' E
bool sun_material(uint m) {
  bool sun = false;
  for (uint s = 0u; s < NU_MAX_SUNS; ++s) sun = sun || (s < u_sun_count && u_sun_materials[s] == m);
  return sun;
}

// This invocation's view: world -> view rotation, the point, and the origin's offset from it in
// view space (set once in main).
mat3 view_rotation;
vec3 view_point;
vec3 view_offset;
// This invocation's share of the recorded cut: where the workgroup's record starts, and how many
// entries this invocation wrote; `recorded`: the passes draw the record (render_view's choice).
uint cut_base;
uint cut_count;
bool cut_full;  // this invocation had more to record than its share holds
bool recorded;
// The regions of change detection (GpuClusterNode.region) of the nodes this invocation's part of
// the depth pass's walk entered, a bit each; all when the walk started from triangle ranges.
uvec2 regions_walked;
// What this invocation drew and culled in this view (summed into the shared counters once, at the
// end of the view: an atomic per triangle is a loop over the SIMD lanes on llvmpipe).
uint drawn_count;
uint culled_count;
uint visited_count;   // triangles the depth pass's walk tested
uint overflow_count;  // refinements the depth pass's walk left out for a full list

// The point, triangle, radiance, material, child-range, node, root and level tables, read through
// their accessors: with NU_TEXEL_TABLES as buffer textures over the same buffers (gl::BufferTexture,
// texture units 0 to 4 and 6 to 8), else as the storage buffers above. The same bits either way;
// on llvmpipe a texel fetch is one gather where a storage-buffer read at a varying address is a
// loop over the SIMD lanes (see the header).
#if NU_TEXEL_TABLES
layout(binding = NU_UNIT_POINTS) uniform samplerBuffer point_texels;      // GpuPoint: two RGBA32F texels, position first
layout(binding = NU_UNIT_TRIANGLES) uniform usamplerBuffer triangle_texels;  // GpuTriangle: one RGBA32UI texel
layout(binding = NU_UNIT_RADIANCE_IN) uniform samplerBuffer radiance_texels;   // radiance_in: one RGBA32F texel a point
vec3 point_position(uint v) { return texelFetch(point_texels, int(v * 2u)).xyz; }
GpuTriangle triangle_at(uint i) {
  uvec4 t = texelFetch(triangle_texels, int(i));
  return GpuTriangle(t.x, t.y, t.z, t.w);
}
vec3 radiance_at(uint p) { return texelFetch(radiance_texels, int(p)).rgb; }
layout(binding = NU_UNIT_MATERIALS) uniform samplerBuffer material_texels;   // GpuMaterial: two RGBA32F texels
layout(binding = NU_UNIT_CHILDREN) uniform usamplerBuffer child_texels;     // GpuChildRange: one RGB32UI texel
uint material_kind(uint m) { return floatBitsToUint(texelFetch(material_texels, int(2u * m)).w); }
GpuMaterial material_at(uint m) {
  vec4 a = texelFetch(material_texels, int(2u * m)), b = texelFetch(material_texels, int(2u * m + 1u));
  return GpuMaterial(a.xyz, floatBitsToUint(a.w), b.xyz, b.w);
}
GpuChildRange child_range(uint t) {
  uvec3 c = texelFetch(child_texels, int(t)).xyz;
  return GpuChildRange(c.x, c.y, uintBitsToFloat(c.z));
}
layout(binding = NU_UNIT_NODES) uniform usamplerBuffer node_texels;   // GpuClusterNode: three RGBA32UI texels
layout(binding = NU_UNIT_ROOTS) uniform usamplerBuffer root_texels;   // roots: one RG32UI texel each
layout(binding = NU_UNIT_LEVELS) uniform samplerBuffer level_texels;   // GpuLodLevel: five R32F texels
GpuClusterNode node_at(uint i) {
  uvec4 a = texelFetch(node_texels, int(3u * i)), b = texelFetch(node_texels, int(3u * i + 1u)),
        c = texelFetch(node_texels, int(3u * i + 2u));
  return GpuClusterNode(uintBitsToFloat(a.xyz), uintBitsToFloat(a.w), uintBitsToFloat(b.xyz), uintBitsToFloat(b.w),
                        c.x, c.y, c.z, c.w);
}
uvec2 root_at(uint e) { return texelFetch(root_texels, int(e)).xy; }
float level_distance_threshold(uint level) { return texelFetch(level_texels, int(5u * level + 2u)).x; }
#else
vec3 point_position(uint v) { return points[v].position; }
GpuTriangle triangle_at(uint i) { return triangles[i]; }
vec3 radiance_at(uint p) { return radiance_in[p].rgb; }
uint material_kind(uint m) { return materials[m].kind; }
GpuMaterial material_at(uint m) { return materials[m]; }
GpuChildRange child_range(uint t) { return children[t]; }
GpuClusterNode node_at(uint i) { return nodes[i]; }
uvec2 root_at(uint e) { return roots[e]; }
float level_distance_threshold(uint level) { return levels[level].distance_threshold; }
#endif

// Corner `v` of a triangle in view space.
vec3 view_corner(uint v) { return to_view_space(view_rotation, point_position(v), view_point, view_offset); }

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
shared uint culled;
shared uint background_pixels;  // area mode: pixel centres that see no triangle
shared uint cut_overflow;  // nonzero: some invocation's share of the record is full (record())
shared uint cut_entries;        // entries recorded, all invocations together
shared uint loops_cut;          // some invocation's probe loop ran short (NU_LOOP_PROBE_TRIPS)
shared uint loop_probe_trips;   // NU_LOOP_PROBE_TRIPS, from memory: a constant trip count unrolls
shared uint claimants;          // record slots listed for the id pass (draw_recorded_depth)
shared uint regions_seen[2];    // the invocations' regions_walked together
shared uvec2 lod_list[2][NU_LOD_LIST_CAPACITY];  // entries as in Roots
shared uint lod_prefix[NU_LOD_LIST_CAPACITY];  // triangles before each entry of the list walked now
// Per round parity: nonzero when some entry of the round is a node range or of a level with a
// refinement distance (atomicOr from every invocation).
shared uint lod_refines[2];
shared uvec4 scan_values[NU_VIEW_THREADS / 4u];   // workgroup_scan: each invocation's value
shared uvec4 scan_groups[NU_VIEW_THREADS / 32u];  // workgroup_scan: each group of eight's total
// Per step (ballot_step): each invocation's range end (~0: none to join) and level; per step
// parity, a bit per invocation (NU_VIEW_THREADS = 64: two words each): xy those that start an
// entry, zw those whose range joins the one before.
shared uvec2 step_ends[NU_VIEW_THREADS];
shared uvec4 step_ballot[2];
shared uint list_counts;  // the recorded cut's list: sub-pixel entries | see-through entries << 16

// Brings triangle `tri` into view space (its corners a, b, c) and sets it up; false when it cannot
// cover a pixel. With `want_bounds` it also computes the pixel bound the rasterizer walks (shading
// skips it).
bool load_triangle_corners(GpuTriangle tri, bool want_bounds, out SphericalTriangle t, out vec4 bounds, out vec3 a,
                           out vec3 b, out vec3 c) {
  a = view_corner(tri.a);
  b = view_corner(tri.b);
  c = view_corner(tri.c);
  bounds = vec4(0.0);
  if (!spherical_triangle_setup(a, b, c, t)) return false;
  if (want_bounds) bounds = spherical_triangle_bounds(a, b, c, t);
  return true;
}

// The triangle a pixel's claim stands for (NU_NO_TRIANGLE: the background). With a recorded cut
// the id pass claims pixels with record slots (an order as deterministic as triangle indices),
// else with triangle indices.
uint claimed_triangle(uint claim) {
  return recorded && claim != NU_NO_TRIANGLE ? cut[cut_base + claim].triangle : claim;
}

// The triangle pixel k shows (NU_NO_TRIANGLE: the background).
uint shown_triangle(uint k) { return claimed_triangle(pixel_triangle[k]); }

// The winner table (binding 16): for each disk pixel, the set-up of the triangle it shows, filled
// once after the id pass (fill_winners) for every later use of it (opaque depths, shading, the
// sub-pixel depth tests), and the distance to its nearest corner.
struct PixelWinner {
  SphericalTriangle t;
  float nearest;
};

// Where this workgroup's entry for disk pixel k starts: NU_WINNER_VEC4S vec4, normal and plane first.
uint winner_slot(uint k) {
  return (gl_WorkGroupID.x * (NU_DISK_PIXELS + NU_SHARP_OCCLUDER_ROWS) + k) * NU_WINNER_VEC4S;
}

// Fills the winner table for the pixels that show a triangle; every invocation must call it.
void fill_winners() {
  for (uint k = gl_LocalInvocationID.x; k < NU_DISK_PIXELS; k += NU_VIEW_THREADS) {
    uint shown = shown_triangle(k);
    if (shown == NU_NO_TRIANGLE) continue;
    GpuTriangle tri = triangle_at(shown);
    vec3 a = view_corner(tri.a), b = view_corner(tri.b), c = view_corner(tri.c);
    SphericalTriangle t;
    spherical_triangle_setup(a, b, c, t);  // it won a pixel, so it set up as in the depth pass
    uint at = winner_slot(k);
    winner_put(at, vec4(t.normal, t.plane));
    winner_put(at + 1u, vec4(t.edge[0], min(min(length(a), length(b)), length(c))));
    winner_put(at + 2u, vec4(t.edge[1], 0.0));
    winner_put(at + 3u, vec4(t.edge[2], 0.0));
  }
  groupMemoryBarrier();
  barrier();
}

// The set-up of what pixel k shows (it must show a triangle).
PixelWinner pixel_winner(uint k) {
  uint at = winner_slot(k);
  vec4 plane = winner_get(at), e0 = winner_get(at + 1u);
  PixelWinner w;
  w.t.normal = plane.xyz;
  w.t.plane = plane.w;
  w.t.edge[0] = e0.xyz;
  w.t.edge[1] = winner_get(at + 2u).xyz;
  w.t.edge[2] = winner_get(at + 3u).xyz;
  w.nearest = e0.w;
  return w;
}

// The distance along d to the plane of what pixel k shows (it must show a triangle): at the
// pixel's centre, bit for bit the depth the depth pass kept.
float winner_depth(uint k, vec3 d) {
  vec4 plane = winner_get(winner_slot(k));
  return plane.w / dot(plane.xyz, d);
}

// Whether the triangle whose set-up starts at winner-table entry `at` covers d (its edges alone:
// spherical_triangle_covers without reading the plane).
bool winner_covers(uint at, vec3 d) {
  return inside_edge(winner_get(at + 1u).xyz, d) && inside_edge(winner_get(at + 2u).xyz, d) &&
         inside_edge(winner_get(at + 3u).xyz, d);
}

// Pixel index range [lo, hi] of the centres inside the bound [xmin, xmax].
uvec2 pixel_range(float lo, float hi) {
  float scale = 0.5 * float(NU_VIEW_RES);
  int first = int(ceil((lo + 1.0) * scale - 0.5));
  int last = int(floor((hi + 1.0) * scale - 0.5));
  return uvec2(clamp(first, 0, NU_VIEW_RES - 1), clamp(last, -1, NU_VIEW_RES - 1));
}

// The radiance triangle `tri` (set up as t) sends along d: its corners' interpolated, or with
// `back` (a two-sided triangle seen from behind) that of its corners' backs, the next points.
vec3 interpolate_radiance(GpuTriangle tri, SphericalTriangle t, vec3 d, bool back) {
  uint side = back ? 1u : 0u;
  vec3 w = spherical_triangle_barycentrics(t, d);
  return w.x * radiance_at(tri.a + side) + w.y * radiance_at(tri.b + side) +
         w.z * radiance_at(tri.c + side);
}

#include "gi/see_through.glsl"

// Visits every disk pixel inside `bounds` that triangle `tri` (set up as t) covers. PASS_DEPTH lowers the depth,
// PASS_ID claims the pixel for the smallest triangle index at the final depth, PASS_SHADE counts
// the covered and the won pixels and sums the radiance seen in the won ones (back faces only
// when `two_sided`, with their corners' backs' radiance), times what lets it through. With
// NU_TRANSMITTANCE, PASS_OPTICAL_DEPTH adds a see-through triangle's optical depth to the
// pixels, and in PASS_SHADE (and PASS_GLOW, point-sampled) `seen` sums its glow over the pixels
// it covers in front of their opaque surface.
// PASS_ID claims with `claim` (the triangle index, or its slot in the recorded cut) and counts the
// covered pixels. `known`: what the caller knows of the triangle's material (MATERIAL_*).
void rasterize(GpuTriangle tri, uint claim, SphericalTriangle t, vec4 bounds, int pass, int known, bool two_sided,
               inout uint covered, inout uint won, inout vec3 seen) {
#if NU_TRANSMITTANCE
  bool glows = (pass == PASS_SHADE || pass == PASS_GLOW) && known_see_through(known, tri.material);
  // What every covered pixel reads of a see-through triangle, read once (each table read is a
  // loop over the SIMD lanes on llvmpipe): its corners' radiance for the glow, its material for
  // the optical depth.
  vec3 glow_a = vec3(0.0), glow_b = vec3(0.0), glow_c = vec3(0.0);
  if (glows) {
    glow_a = radiance_at(tri.a);
    glow_b = radiance_at(tri.b);
    glow_c = radiance_at(tri.c);
  }
  GpuMaterial clear_material = GpuMaterial(vec3(0.0), 0u, vec3(0.0), 0.0);
  if (pass == PASS_OPTICAL_DEPTH) clear_material = material_at(tri.material);
#endif
  uvec2 cols = pixel_range(bounds.x, bounds.z);
  uvec2 rows = pixel_range(bounds.y, bounds.w);
  if (int(cols.y) < int(cols.x) || int(rows.y) < int(rows.x)) return;
  for (uint j = rows.x; j <= rows.y; ++j) {
    // The row's table entries, read once per row (each shared-memory read is a loop over the
    // SIMD lanes on llvmpipe): disk pixel k of column i is row_base + i.
    uvec2 row = disk_rows[j];
    uint row_first = row.x;
    uint row_base = row.y - row_first;
    uint first = max(cols.x, row_first);
    uint last = min(cols.y, uint(NU_VIEW_RES) - 1u - row_first);
    for (uint i = first; i <= last; ++i) {
      vec3 d = disk_direction(i, j);
      if (!spherical_triangle_covers(t, d)) continue;
      uint k = row_base + i;
#if NU_TRANSMITTANCE
      if (glows) {
        ++covered;
        if (!(spherical_triangle_depth(t, d) < opaque_depth(k, d))) continue;
        uint optics = pixel_optics[k];
        float absorbed = 1.0 - optics_transmittance(optics);
        // A share of the absorbed light per crossing the optical-depth pass counted in front; none
        // counted (a view the driver cut short, NU_LOOP_PROBE_TRIPS): no share, not 1 / 0.
        if (absorbed > 0.0 && optics_crossings(optics) > 0u) {
          vec3 w = spherical_triangle_barycentrics(t, d);
          seen += (w.x * glow_a + w.y * glow_b + w.z * glow_c) * (absorbed / float(optics_crossings(optics)));
        }
        continue;
      }
      if (pass == PASS_OPTICAL_DEPTH) {
        float t_hit = spherical_triangle_depth(t, d), t_o = opaque_depth(k, d);
        if (!(t_hit > 0.0)) continue;
        int steps = optical_depth_steps(clear_material, t_hit, dot(t.normal, d), t_o);
        uint in_front = uint(t_hit < t_o);
        if (steps != 0 || in_front != 0u) atomicAdd(pixel_optics[k], (uint(steps) << NU_OPTICAL_COUNT_BITS) + in_front);
        continue;
      }
#endif
      if (pass == PASS_SHADE) {
        ++covered;
        if (pixel_triangle[k] != claim) continue;
        ++won;
        bool from_back = !(dot(t.normal, d) < 0.0);
        if (!from_back || two_sided) seen += interpolate_radiance(tri, t, d, from_back) * pixel_transmittance(k);
        continue;
      }
      uint depth = floatBitsToUint(spherical_triangle_depth(t, d));
      ++covered;
      if (pass == PASS_DEPTH) {
        // `won`: pixels where the triangle was in front (or level) when it drew; depths only
        // fall, so a triangle with none cannot claim any pixel in the id pass.
        if (atomicMin(pixel_depth[k], depth) >= depth) ++won;
        continue;
      }
      if (depth == pixel_depth[k]) atomicMin(pixel_triangle[k], claim);
    }
  }
}

// Whether an opaque triangle shows anything from the back: a card shows its corners' backs (their
// own points, NU_SIDE_BACK in gpu_layout.h), any other surface nothing (one-sided).
bool two_sided(uint index) { return material_kind(triangle_at(index).material) == NU_MATERIAL_CARD; }
bool two_sided_material(uint material) { return material_kind(material) == NU_MATERIAL_CARD; }

// The radiance pixel k (direction d) sees of triangle `index` set up as t, which it shows.
vec3 shade_set_up(uint index, SphericalTriangle t, uint k, vec3 d) {
  GpuTriangle tri = triangle_at(index);
  bool from_back = !(dot(t.normal, d) < 0.0);
  if (from_back && !two_sided_material(tri.material)) return vec3(0.0);
  return interpolate_radiance(tri, t, d, from_back) * pixel_transmittance(k);
}

// Radiance pixel k (direction d) sees of what it shows (the see-through glow in front comes from
// pass 4): the vertex radiance interpolated at the hit (a card's backs' from behind, nothing from
// behind a one-sided surface), or the background; times the transmittance in front.
vec3 shade(uint k, vec3 d) {
  uint shown = shown_triangle(k);
  if (shown == NU_NO_TRIANGLE) return u_background * pixel_transmittance(k);
  return shade_set_up(shown, pixel_winner(k).t, k, d);
}

// The disk pixel in column i, row j of the R x R square, the column clamped into the row's disk.
uint disk_pixel_at(int i, int j) {
  uint row = uint(clamp(j, 0, NU_VIEW_RES - 1));
  uvec2 at = disk_rows[row];
  return at.y + (clamp(uint(clamp(i, 0, NU_VIEW_RES - 1)), at.x, uint(NU_VIEW_RES) - 1u - at.x) - at.x);
}

// Whether what disk pixel k shows hides sub-pixel triangle `tri` at distance `own` along its
// centroid direction d: exactly, if it covers d and is in front there; with `plane_rule`, also if
// by its plane, taken no nearer than its nearest vertex, it stands more than 1.5 times nearer. A
// neighbour sharing a vertex never hides it.
// The tests run cheapest first, each table read only where the answer still depends on it (a
// read is a loop over the SIMD lanes on llvmpipe): the depth from the winner's plane, its edges
// only where it is in front, its nearest corner only for the plane rule, its corners' indices
// only where it would hide the triangle.
bool hides(uint k, GpuTriangle tri, float own, vec3 d, bool plane_rule) {
  uint claim = pixel_triangle[k];
  if (claim == NU_NO_TRIANGLE) return false;
  float in_front = winner_depth(k, d);
  if (!(in_front > 0.0)) return false;
  uint at = winner_slot(k);
  bool hidden = in_front < own && winner_covers(at, d);
  if (!hidden && plane_rule) hidden = own > 1.5 * max(in_front, winner_get(at + 1u).w);  // .w: its nearest corner
  if (!hidden) return false;
  GpuTriangle other = triangle_at(claimed_triangle(claim));
  uvec3 corners = uvec3(other.a, other.b, other.c);
  return !(any(equal(corners, uvec3(tri.a))) || any(equal(corners, uvec3(tri.b))) ||
           any(equal(corners, uvec3(tri.c))));
}

// Projected solid angle of the triangle with view-space corners a, b, c, in pixels of the disk.
float area_in_pixels(vec3 a, vec3 b, vec3 c) {
  return projected_solid_angle(a, b, c) * (float(NU_DISK_PIXELS) / 3.14159265358979);
}

void shade_sub_pixel(uint index, int known, float area, inout vec3 sum, inout float weight);

// Area-weighted shading of triangle `index` (see the header): adds its radiance contribution to
// `sum` and the disk share it takes, in pixels, to `weight`. With a recorded cut only see-through
// triangles come here (the opaque ones are shaded per pixel, shade_recorded). `known`: what the
// caller knows of its material (MATERIAL_*).
void shade_triangle(uint index, int known, inout vec3 sum, inout float weight) {
  GpuTriangle tri = triangle_at(index);
  vec3 a = view_corner(tri.a), b = view_corner(tri.b), c = view_corner(tri.c);
  SphericalTriangle t;
  if (!spherical_triangle_setup(a, b, c, t)) return;
  float area = area_in_pixels(a, b, c);
  if (!(area > 0.0)) return;
  uint covered = 0u, won = 0u;
  vec3 seen = vec3(0.0);
  rasterize(tri, index, t, spherical_triangle_bounds(a, b, c, t), PASS_SHADE, known,
            known != MATERIAL_SEE_THROUGH && two_sided_material(tri.material), covered, won, seen);
  if (covered > 0u) {
    sum += seen * (area / float(covered));
    weight += area * (float(won) / float(covered));
    return;
  }
  shade_sub_pixel(index, known, area, sum, weight);
}

// Shading of triangle `index` that covers no pixel centre, of projected solid angle `area` in
// pixels (> 0).
void shade_sub_pixel(uint index, int known, float area, inout vec3 sum, inout float weight) {
  GpuTriangle tri = triangle_at(index);
  vec3 a = view_corner(tri.a), b = view_corner(tri.b), c = view_corner(tri.c);
  SphericalTriangle t;
  if (!spherical_triangle_setup(a, b, c, t)) return;
#if NU_TRANSMITTANCE
  if (known_see_through(known, tri.material)) {
    // A sub-pixel sheet or volume facet glows like the crossings of the pixel its centroid falls
    // in, if it is in front of that pixel's opaque surface (its optical depth is the pixel's).
    vec3 d = normalize(normalize(a) + normalize(b) + normalize(c));
    d.z = max(d.z, 1e-6);
    vec2 at = (d.xy + 1.0) * (0.5 * float(NU_VIEW_RES));
    uint k = disk_pixel_at(int(floor(at.x)), int(floor(at.y)));
    uint optics = pixel_optics[k];
    uint crossings = optics_crossings(optics);
    if (crossings > 0u && spherical_triangle_depth(t, d) < opaque_depth(k, d))
      sum += (area * (1.0 - optics_transmittance(optics)) / float(crossings)) *
             (radiance_at(tri.a) + radiance_at(tri.b) + radiance_at(tri.c)) / 3.0;
    return;
  }
#endif
  // Smaller than a pixel: depth-tested along its centroid direction d against what the four
  // pixels around d show (`hides`): any of them that covers d and is in front hides it, and the
  // nearest of them also by the plane rule. The plane rule catches occluders that do not cover d
  // exactly (their tessellation is as fine as the pixel) without letting a curved surface hide
  // its own far side: on a sphere of radius r at distance D the depths differ by at most a factor
  // D / (D - r), and a tangent plane there passes in front of the surface. Back faces of a
  // sub-pixel triangle are left out (but for cards, which show their backs'): on a closed object
  // its front faces stand in front of them. What lets it through is the transmittance of the
  // pixel it falls in.
  vec3 d = normalize(normalize(a) + normalize(b) + normalize(c));
  d.z = max(d.z, 1e-6);
  bool from_back = !(dot(t.normal, d) < 0.0);
  if (from_back && !two_sided_material(tri.material)) return;
  uint side = from_back ? 1u : 0u;  // a card's back face: its corners' backs
  vec2 at = (d.xy + 1.0) * (0.5 * float(NU_VIEW_RES));  // in pixels; centres at k + 0.5
  int i0 = int(floor(at.x - 0.5)), j0 = int(floor(at.y - 0.5));
  int ni = int(floor(at.x)), nj = int(floor(at.y));  // the pixel d falls in
  float own = spherical_triangle_depth(t, d);
  if (hides(disk_pixel_at(ni, nj), tri, own, d, true)) return;
  for (int k = 0; k < 4; ++k) {
    int i = i0 + (k & 1), j = j0 + (k >> 1);
    if ((i != ni || j != nj) && hides(disk_pixel_at(i, j), tri, own, d, false)) return;
  }
  // Its radiance: the mean of its vertices' (it is smaller than a pixel).
  float through = pixel_transmittance(disk_pixel_at(ni, nj));
  sum += (area * through) *
         (radiance_at(tri.a + side) + radiance_at(tri.b + side) + radiance_at(tri.c + side)) / 3.0;
  weight += area;
}

// The pixels a triangle of bound `bounds` touches, a pixel wider than the centres it can cover on
// every side (a direction anywhere in a pixel), clamped to the view: columns lo, rows lo, columns
// hi, rows hi, 8 bits each (GpuCutEntry.pixels).
uint pack_pixel_box(vec4 bounds) {
  uvec2 cols = pixel_range(bounds.x, bounds.z), rows = pixel_range(bounds.y, bounds.w);
  int top = NU_VIEW_RES - 1;
  uint x0 = uint(clamp(int(cols.x) - 1, 0, top)), y0 = uint(clamp(int(rows.x) - 1, 0, top));
  uint x1 = uint(clamp(int(cols.y) + 1, 0, top)), y1 = uint(clamp(int(rows.y) + 1, 0, top));
  return x0 | (y0 << 8) | (x1 << 16) | (y1 << 24);
}

// Appends `entry` (a triangle index, | NU_CUT_SEE_THROUGH) to this invocation's share of the
// recorded cut (the depth pass fills in the rest of its entry), or marks the share as full.
void record(uint entry) {
  if (cut_count < u_cut_slots) {
    cut[cut_base + cut_count * NU_VIEW_THREADS + gl_LocalInvocationID.x].triangle = entry;
    ++cut_count;
  } else {
    cut_full = true;
  }
}

// The weight an opaque triangle's record entry holds, from the `covered` pixel centres the depth
// pass counted: area-weighted, a_T / c_T, or -a_T when it covers none (0 or -0 when its area is
// not positive); point-sampled, 1 or -0. Its sign bit says that it covers no pixel centre (then
// it claims none): the shade pass shades it per triangle.
float recorded_weight(vec3 a, vec3 b, vec3 c, uint covered) {
#if NU_COVERAGE == NU_COVERAGE_AREA
  float area = area_in_pixels(a, b, c);
  if (!(area > 0.0)) area = 0.0;
  return covered > 0u ? area / float(covered) : -area;
#else
  return covered > 0u ? 1.0 : uintBitsToFloat(0x80000000u);  // -0
#endif
}

// What a pass does with a drawn triangle (see the PASS_ names). PASS_RECORD appends it to the
// record where a later pass can see it: an opaque triangle that sets up, a see-through one with a
// corner above the horizon (else no pixel can see it, as for most of an atmosphere shell's lower
// half). The depth pass draws the record after the walk (draw_recorded_depth), not inside the
// walk's steps: llvmpipe runs draw() for every SIMD register in every step, whether or not a lane
// of it draws, and a step draws only some of its items.
void draw(uint index, int pass, inout vec3 sum, inout float weight) {
#if NU_PROFILE_STAGE == 0
  return;
#endif
  GpuTriangle tri = triangle_at(index);
  if (u_sun_count > 0u && sun_material(tri.material)) return;  // the sun pass lights the point from it
  if (pass == PASS_RECORD) {
    vec3 a = view_corner(tri.a), b = view_corner(tri.b), c = view_corner(tri.c);
#if NU_TRANSMITTANCE
    if (see_through_material(tri.material)) {
      if (a.z > 0.0 || b.z > 0.0 || c.z > 0.0) record(index | NU_CUT_SEE_THROUGH);
      return;
    }
#endif
    SphericalTriangle t;
    if (spherical_triangle_setup(a, b, c, t)) record(index);
    return;
  }
#if NU_TRANSMITTANCE
  bool see_through_pass = pass == PASS_OPTICAL_DEPTH || pass == PASS_GLOW;
  if (pass != PASS_SHADE && see_through_material(tri.material) != see_through_pass) return;
#endif
  if (pass == PASS_SHADE) {
    shade_triangle(index, MATERIAL_UNKNOWN, sum, weight);
    return;
  }
  SphericalTriangle t;
  vec4 bounds;
  vec3 a, b, c;
  if (!load_triangle_corners(tri, true, t, bounds, a, b, c)) return;
  if (pass == PASS_DEPTH || pass == PASS_OPTICAL_DEPTH) ++drawn_count;
  uint covered = 0u, unused_won = 0u;
  vec3 seen = vec3(0.0);
  rasterize(tri, index, t, bounds, pass, MATERIAL_UNKNOWN, false, covered, unused_won, seen);
  sum += seen;  // point-sampled glow (PASS_GLOW); zero otherwise
}

#include "gi/lod_walk.glsl"

// The record slot of this invocation's entry n.
uint cut_slot(uint n) { return n * NU_VIEW_THREADS + gl_LocalInvocationID.x; }

// Where the second half of the view's scratch starts: the depth pass's list of claimants for the
// id pass, then build_triangle_list's list for the passes after it.
uint list_base() { return cut_base + NU_VIEW_THREADS * u_cut_slots; }

#include "gi/sharp_emitters.glsl"

// The depth pass over recorded entry n: an opaque triangle lowers the depth of the pixels it
// covers, and its entry gets its weight and pixel box (a see-through one's are zero). One that was
// in front at some pixel when it drew goes on the id pass's list of claimants, in the second half
// of the view's scratch (build_triangle_list's list comes later), in whatever order the
// invocations take their places: the claims are atomicMin, so their order changes nothing. A
// triangle already behind at every pixel it covers can win none (depths only fall), and the id
// pass deals the rest out evenly: a tenth of the record on the valley at R = 32 (71 of 687).
void draw_recorded_depth(uint n) {
  uint slot = cut_base + cut_slot(n);
  uint entry = cut[slot].triangle;
  float weight = 0.0;
  uint box = 0u;
  if ((entry & NU_CUT_SEE_THROUGH) == 0u) {
    SphericalTriangle t;
    vec4 bounds;
    vec3 a, b, c;
    GpuTriangle tri = triangle_at(entry);
    load_triangle_corners(tri, true, t, bounds, a, b, c);  // it set up when the walk recorded it
    ++drawn_count;
    uint covered = 0u, in_front = 0u;
    vec3 unused_seen = vec3(0.0);
    rasterize(tri, entry, t, bounds, PASS_DEPTH, MATERIAL_OPAQUE, false, covered, in_front, unused_seen);
    weight = recorded_weight(a, b, c, covered);
    box = pack_pixel_box(bounds);
    if (in_front > 0u) cut[list_base() + atomicAdd(claimants, 1u)].triangle = cut_slot(n);
  }
  cut[slot].weight = weight;
  cut[slot].pixels = box;
}

// The id pass over the record entry at `slot` (one of the depth pass's claimants: an opaque
// triangle that covers a pixel centre): it claims the pixels it wins at their final depth with its
// slot.
void claim_recorded(uint slot) {
  SphericalTriangle t;
  vec4 bounds;
  vec3 a, b, c;
  GpuTriangle tri = triangle_at(cut[cut_base + slot].triangle);
  load_triangle_corners(tri, true, t, bounds, a, b, c);  // it succeeded in the depth pass, which recorded it
  uint unused_covered = 0u, unused_won = 0u;
  vec3 unused_seen = vec3(0.0);
  rasterize(tri, slot, t, bounds, PASS_ID, MATERIAL_OPAQUE, false, unused_covered, unused_won, unused_seen);
}

// Gathers the recorded cut's see-through triangles and the opaque ones that cover no pixel centre
// into one list of the view (copies of their entries, sub-pixel ones first; positions from a workgroup
// prefix sum: the same on every run), for the passes that deal them out round robin, so that
// neighbouring invocations run the same code (SIMD lanes, llvmpipe's as a GPU's, serialise the
// branches they split over). Every invocation must call it.
void build_triangle_list() {
#if NU_SHARP_ON
  gather_sharp_emitters();
#endif
  uint sub_pixel = 0u, clear = 0u;
  for (uint n = 0u; n < cut_count; ++n) {
    GpuCutEntry e = cut[cut_base + cut_slot(n)];
    if ((e.triangle & NU_CUT_SEE_THROUGH) != 0u) ++clear;
    else if (e.weight < 0.0) ++sub_pixel;
  }
  uint mine = sub_pixel | (clear << 16);  // at most NU_VIEW_THREADS * u_cut_slots each
  uvec2 scan = workgroup_scan(mine);
  uint before = scan.x, all = scan.y;
  uint list = list_base();
  uint next_sub_pixel = before & 0xffffu, next_clear = (all & 0xffffu) + (before >> 16);
  for (uint n = 0u; n < cut_count; ++n) {
    GpuCutEntry e = cut[cut_base + cut_slot(n)];
    bool see_through = (e.triangle & NU_CUT_SEE_THROUGH) != 0u;
    // One store for either list (each store is a loop over the SIMD lanes on llvmpipe).
    if (see_through || e.weight < 0.0) cut[list + (see_through ? next_clear++ : next_sub_pixel++)] = e;
  }
  if (gl_LocalInvocationID.x == 0u) list_counts = all;
  groupMemoryBarrier();  // the list
  barrier();
}

// The area-weighted shade pass over a recorded cut: the same sums as shade_triangle over every
// triangle, gathered per pixel. A triangle T of weight a_T / c_T adds a_T / c_T times the radiance
// of each pixel it wins, which is a_T times the share of its covered pixels it wins; see-through
// triangles, and those that cover no pixel centre, are shaded per triangle from the list.
void shade_recorded(inout vec3 sum, inout float weight) {
  uint thread = gl_LocalInvocationID.x;
  uint sub_pixel_total = list_counts & 0xffffu;
  uint clear_total = list_counts >> 16;
  uint list = list_base();
#if NU_SHARP_ON
  shade_sharp_emitters(sum, weight);
#endif
  for (uint i = thread; i < sub_pixel_total; i += NU_VIEW_THREADS) {
    GpuCutEntry e = cut[list + i];
    shade_sub_pixel(e.triangle, MATERIAL_OPAQUE, -e.weight, sum, weight);
  }
  for (uint i = thread; i < clear_total; i += NU_VIEW_THREADS) {
    uint entry = cut[list + sub_pixel_total + i].triangle;
    shade_triangle(entry & ~NU_CUT_SEE_THROUGH, MATERIAL_SEE_THROUGH, sum, weight);
  }
  for (uint p = gl_LocalInvocationID.x; p < uint(NU_VIEW_RES * NU_VIEW_RES); p += NU_VIEW_THREADS) {
    uint i = p % uint(NU_VIEW_RES), j = p / uint(NU_VIEW_RES);
    if (!disk_contains(i, j)) continue;
    uint k = disk_index(i, j);
    uint claim = pixel_triangle[k];
    if (claim == NU_NO_TRIANGLE) continue;
    GpuCutEntry e = cut[cut_base + claim];
    if (!(e.weight > 0.0)) continue;
    weight += e.weight;
    sum += shade_set_up(e.triangle, pixel_winner(k).t, k, disk_direction(i, j)) * e.weight;
  }
}

// Draws the cut with `pass` after the depth pass: by walking it (walk_every_pass, a constant at
// each call), else from the record. Every invocation must call it.
void draw_cut(int pass, bool walk_every_pass, inout vec3 sum, inout float weight) {
  if (walk_every_pass) {
    walk(pass, sum, weight);
  } else if (pass == PASS_ID) {
    uint list = list_base();
    for (uint i = gl_LocalInvocationID.x; i < claimants; i += NU_VIEW_THREADS) claim_recorded(cut[list + i].triangle);
  } else if (pass == PASS_SHADE) {
    shade_recorded(sum, weight);
  } else {
    uint list = list_base() + (list_counts & 0xffffu);
    for (uint i = gl_LocalInvocationID.x; i < (list_counts >> 16); i += NU_VIEW_THREADS) {
      uint entry = cut[list + i].triangle;
      draw(entry & ~NU_CUT_SEE_THROUGH, pass, sum, weight);
    }
  }
}

// Renders view `view` of view_points. Every invocation must call it. With walk_every_pass (a
// constant at each call: the kernel holds both renders) every pass walks the cut; else the walk
// records it and the passes draw the record, and a view whose record cannot hold its cut stops
// after the walk, writes nothing and returns false: main() renders it again walking.
bool render_view(uint view, bool walk_every_pass) {
  uint thread = gl_LocalInvocationID.x;
  uint point_index = view_points[view];
  GpuPoint point = points[point_index];
  view_rotation = view_basis(point.normal);
  view_point = point.position;
  view_offset = view_rotation * point_nudge[point_index].xyz + vec3(0.0, 0.0, u_origin_offset);
  cut_count = 0u;
  cut_full = false;

  barrier();  // the previous view is done with the shared tables
  for (uint k = thread; k < NU_DISK_PIXELS; k += NU_VIEW_THREADS) {
    pixel_depth[k] = 0xffffffffu;
    pixel_triangle[k] = NU_NO_TRIANGLE;
  }
  if (thread == 0u) {
    rasterized = 0u;
    visited = 0u;
    overflows = 0u;
    culled = 0u;
    background_pixels = 0u;
    cut_overflow = 0u;
    cut_entries = 0u;
    loops_cut = 0u;
    claimants = 0u;
    regions_seen[0] = regions_seen[1] = 0u;
  }
  barrier();

  vec3 sum = vec3(0.0);
  float weight = 0.0;
  regions_walked = uvec2(0u);
  drawn_count = 0u;
  culled_count = 0u;
  visited_count = 0u;
  overflow_count = 0u;
  // The first walk counts what the view visits and draws: the depth pass's when every pass
  // walks, else the recording walk, after which the depth pass draws the record.
  walk(walk_every_pass ? PASS_DEPTH : PASS_RECORD, sum, weight);
  if (cut_full) atomicOr(cut_overflow, 1u);
  if (cut_count > 0u) atomicAdd(cut_entries, cut_count);
  if (regions_walked.x != 0u) atomicOr(regions_seen[0], regions_walked.x);
  if (regions_walked.y != 0u) atomicOr(regions_seen[1], regions_walked.y);
  barrier();  // cut_overflow
  if (!walk_every_pass && cut_overflow != 0u) return false;
  recorded = !walk_every_pass;
#if NU_PROFILE_STAGE >= 1
  if (!walk_every_pass)
    for (uint n = 0u; n < cut_count; ++n) draw_recorded_depth(n);
#endif
  groupMemoryBarrier();  // the record (read across invocations: pixels claimed by slot)
  barrier();
#if NU_PROFILE_STAGE >= 2
  draw_cut(PASS_ID, walk_every_pass, sum, weight);
  barrier();  // the claims
  fill_winners();
  if (!walk_every_pass) build_triangle_list();
#endif
#if NU_TRANSMITTANCE && NU_PROFILE_STAGE >= 3
  // The depth buffer becomes the optical-depth buffer (depths are recomputed from the winners).
  for (uint k = thread; k < NU_DISK_PIXELS; k += NU_VIEW_THREADS) pixel_optics[k] = 0u;
  barrier();
  draw_cut(PASS_OPTICAL_DEPTH, walk_every_pass, sum, weight);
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
#if NU_PROFILE_STAGE >= 4
  draw_cut(PASS_SHADE, walk_every_pass, sum, weight);
#endif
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
#elif NU_PROFILE_STAGE >= 4
  for (uint p = thread; p < uint(NU_VIEW_RES * NU_VIEW_RES); p += NU_VIEW_THREADS) {
    uint i = p % uint(NU_VIEW_RES), j = p / uint(NU_VIEW_RES);
    if (disk_contains(i, j)) sum += shade(disk_index(i, j), disk_direction(i, j));
  }
#if NU_TRANSMITTANCE
  draw_cut(PASS_GLOW, walk_every_pass, sum, weight);  // the glow of see-through crossings, per pixel
#endif
#endif
  // The driver's loop limit (NU_LOOP_PROBE_TRIPS): every SIMD group of invocations keeps its own
  // count, so every invocation probes. A plain store, not an atomic (on llvmpipe a loop over the
  // lanes in every view): whoever writes, writes 1.
  uint trips = 0u;
  for (uint n = 0u; n < loop_probe_trips; ++n) ++trips;
  if (trips != loop_probe_trips) loops_cut = 1u;
  if (drawn_count > 0u) atomicAdd(rasterized, drawn_count);
  if (culled_count > 0u) atomicAdd(culled, culled_count);
  if (visited_count > 0u) atomicAdd(visited, visited_count);
  if (overflow_count > 0u) atomicAdd(overflows, overflow_count);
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
    if (u_sun_count > 0u) e += texelFetch(sun_light_texels, int(point_index)).rgb;
    irradiance_out[point_index] = vec4(e, 0.0);
    radiance_out[point_index] = vec4(material.emission + material.albedo * e * NU_INV_PI, 0.0);
    stats[view] = GpuViewStats(visited, rasterized, overflows, culled, walk_every_pass ? 0u : cut_entries,
                               loops_cut, uvec2(regions_seen[0], regions_seen[1]));
  }
  return true;
}

void main() {
  uint view_count = u_view_count;
#if !NU_CAPTURE
  // An indirect dispatch renders one slice of the views the GPU counted: from u_view_base, at
  // most u_view_count of them.
  if (u_view_count_slot >= 0) {
    uint counted = view_count_table[u_view_count_slot];
    view_count = min(counted - min(counted, u_view_base), u_view_count);
  }
#endif
  // The record, then a list (shade_recorded), then the occluder list (gi/sharp_emitters.glsl).
  cut_base = gl_WorkGroupID.x * (2u * NU_VIEW_THREADS * u_cut_slots + NU_SHARP_OCCLUDER_ROWS);
  disk_build_rows(gl_LocalInvocationID.x, NU_VIEW_THREADS);
  // The views whose record could not hold the cut, a bit for each turn of this workgroup (at most
  // NU_MAX_VIEWS_PER_GROUP turns a dispatch, checked in gpu_layout.h), are rendered again walking
  // every pass after the others: on llvmpipe a loop over none still runs its body once, masked,
  // which costs once a workgroup, not once a view. The same in every invocation.
  if (gl_LocalInvocationID.x == 0u) loop_probe_trips = NU_LOOP_PROBE_TRIPS;
  barrier();
  uint walk_again = 0u, turn = 0u;
  for (uint v = gl_WorkGroupID.x; v < view_count && turn < 32u; v += gl_NumWorkGroups.x, ++turn)
    if (!render_view(u_view_base + v, false)) walk_again |= 1u << turn;
  for (; walk_again != 0u; walk_again &= walk_again - 1u)
    render_view(u_view_base + gl_WorkGroupID.x + uint(findLSB(walk_again)) * gl_NumWorkGroups.x, true);
}
