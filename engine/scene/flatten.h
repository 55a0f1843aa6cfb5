// Flattening: the scene graph turned into the GPU's buffers, in the std430 layouts of
// shaders/gpu_layout.h. Points are world-space (positions by the node's matrix, normals by its
// inverse transpose, renormalized; a two-sided point, a card's, is followed by its back: the
// same position, the opposite normal, NU_SIDE_* in gpu_layout.h); every LOD level of every
// instance goes into one triangle
// table with global point indices, one level table and one child-range table parallel to the
// triangles; materials are resolved by id (scene/scene.h) into one global table; the view
// hierarchy over the coarsest levels (scene/cluster_tree.h) is built last.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "shaders/gpu_layout.h"
#include "engine/scene/cluster_tree.h"
#include "engine/scene/scene.h"

namespace nusselt::scene {

// One mesh instance in the flat buffers.
struct FlatInstance {
  std::string name;  // node name (mesh name for a sun)
  std::uint32_t first_point = 0, point_count = 0;  // the backs of its two-sided points included
  std::uint32_t first_level = 0, level_count = 0;  // into FlatScene::levels
};

// Where a point's hemisphere view starts: kViewOriginOffset metres along its normal from the
// point, plus its view nudge (FlatScene::view_nudges). The GPU kernel (shaders/gi/view_frame.glsl)
// and the CPU reference (reference/) start there alike.
inline constexpr float kViewOriginOffset = NU_VIEW_ORIGIN_OFFSET;

// How much of an instance's median edge float32's rounding of its world positions may be before
// flattening refuses the scene (chosen by the offset sweep of STABILITY.md).
inline constexpr double kMaxRoundingPerEdge = 0.25;

// What a material carries beyond its GPU record (gpu::GpuMaterial), for the CPU tracer only.
struct MaterialExtra {
  glm::vec3 reflectance{0.0f};
  float ior = 1.0f;
  std::shared_ptr<const Texture> texture;
};

// A coarse triangle whose refinement distance includes its level's shading error (flat patches,
// scene/procedural.h), and the finest-level points below it, for refining it by the radiance it
// shows (gi/radiance_refinement.h).
struct ShadedRefinement {
  std::uint32_t triangle;
  std::uint32_t first_sample, sample_count;  // in FlatScene::shading_samples
  float geometric_distance;  // 16 x its geometric error, within its level's distance_threshold
  float shading_distance;    // 16 x its level's shading error, within the same
};
// A finest-level point below a shaded triangle and its barycentric weights there (of the
// triangle's corners a, b, c: the closest point of the triangle).
struct ShadingSample {
  std::uint32_t point;
  glm::vec3 weights;
};
// The departure from its interpolation, relative to the brightest radiance of any shaded
// triangle's samples, at which a shaded triangle refines at its full shading distance (chosen on
// the Cornell box against the consistent reference: BENCHMARKS.md, "Flat patches refined by
// their radiance"). Written with the flat scene's files for the harness.
inline constexpr float kRadianceTolerance = 0.01f;

struct FlatScene {
  std::vector<gpu::GpuPoint> points;
  std::vector<glm::vec4> point_colours;       // parallel to points; w = 1
  // Parallel to points, world space (w = 0): where a view's origin moves into the point's own
  // finest-level triangles, 1/1000 of its shortest incident edge towards their centroids, so
  // that a point on the edge of a face is not in the plane of the adjacent face
  // (shaders/gi/view_frame.glsl).
  std::vector<glm::vec4> view_nudges;
  std::vector<gpu::GpuTriangle> triangles;    // every level of every instance
  std::vector<gpu::GpuChildRange> children;   // parallel to triangles; count 0 on finest levels
  std::vector<gpu::GpuLodLevel> levels;       // per instance, coarsest first
  // The coarse triangles whose refinement distance includes their level's shading error (flat
  // patches, scene/procedural.h): children[triangle].distance_threshold is the larger of the two
  // distances here, each within the level's. A solver that knows the radiance refines them by
  // how far it departs from what they show instead (gi/radiance_refinement.h).
  std::vector<ShadedRefinement> shaded_refinements;
  std::vector<ShadingSample> shading_samples;
  std::vector<gpu::GpuMaterial> materials;
  std::vector<std::string> material_ids;      // parallel to materials
  std::vector<MaterialExtra> material_extras; // parallel to materials
  std::vector<FlatInstance> instances;
  // The tree a view walks (scene/cluster_tree.h); the coarsest level of every instance is in its
  // clusters' order.
  ClusterTree cluster_tree;
  glm::vec3 background{0.0f};
  Bounds bounds;  // of every point, suns included
  // The scene's suns, whose meshes are the instances named after them (placed at the time of the
  // flattening): the sun pass lights every point from these (engine/scene/sun_table.h).
  std::vector<Sun> suns;
  double time = 0.0;  // seconds: where on their orbits the suns' meshes were placed

  // The finest level of every instance, concatenated: the triangle list of a kernel without LOD.
  std::vector<gpu::GpuTriangle> finest_triangles() const;
};

// Flattens `scene` with its suns placed at `time` seconds. Throws SceneError if the scene fails
// validate(Scene) or the flat tables would exceed 32-bit indices, if a transform maps a normal
// to zero length or a position to a non-finite value, or if an instance lies so far from the
// origin that float32 rounds its positions by more than kMaxRoundingPerEdge of its median edge.
FlatScene flatten(const Scene& scene, double time = 0.0);

// The points of `sun`'s instance in `flat` with the sun placed at `time` seconds: what flatten(scene,
// time) would give them (the same order and materials), for moving the sun without flattening
// again. Throws SceneError if `flat` has no instance of that name and size.
std::vector<gpu::GpuPoint> sun_points(const FlatScene& flat, const Sun& sun, double time);
// A camera that frames the flat scene's bounds from +z (for scenes that have none).
Camera framing_camera(const FlatScene& flat);
// The instance named `name`, or nullptr.
const FlatInstance* find_instance(const FlatScene& flat, const std::string& name);

}  // namespace nusselt::scene
