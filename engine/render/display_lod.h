// Display levels of detail: the triangles of every opaque mesh's LOD levels that a frame needs,
// cut anew each frame on the CPU. The levels are the lighting's own (scene/mesh.h: one point table
// shared by every level), so a coarse triangle shows its corners' radiance as the scheduler
// resolved it (every point resolves at its lighting level, gi/lighting_lod.h).
//
// The cut walks from each instance's coarsest level. A triangle is refined where its error could
// show as more than `max_error_px` pixels: its error (GpuChildRange::distance_threshold / 16, the
// geometric error, or the shading error of a flat patch where larger) times the frame's pixels per
// unit of tan(angle), over the nearest view depth of its subtree's bounding sphere, times 1 / cos
// of the frame's corner angle: a displacement e at view depth z and angle theta from the view axis
// moves its pixel by at most e * focal / (z cos theta), so no drawn surface is farther from the
// finest one than max_error_px on screen. A subtree entirely outside the view frustum is dropped
// whole.
//
// Cracks: where the cut passes from a coarse triangle A to finer ones, the finer edge's extra
// vertices lie off A's edge (T-junctions), by at most A's error (they are points of the finer
// surface), and the background would show through. Skirts close them: every edge of a drawn
// triangle whose neighbour across it on the same level is not drawn (it was refined, or a coarser
// ancestor of it was drawn) hangs a quad from the edge, into the surface (along minus the points'
// normals), 2 * max_error_px pixels deep at each end: A's error and the finer side's own, each
// within max_error_px at that depth. Skirts lie behind the surface, so they show only through
// cracks, and never beyond a silhouette by more than the error allowed. Cards are no surface:
// they hang no skirts.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/scene/flatten.h"

namespace nusselt::render {

// One frame's cut.
struct DisplayCut {
  std::vector<std::uint32_t> triangles;  // drawn, indices into the scene's triangle table
  std::vector<std::uint32_t> elements;   // their corners' point indices, three per triangle
  // Skirt corners, six per crack-closing edge (two triangles): a point index, with NU_SKIRT_HANG
  // set on the corners that hang into the surface (shaders/display/skirt.vert).
  std::vector<std::uint32_t> skirts;
  std::uint32_t culled = 0;  // subtrees dropped outside the frustum
};

class DisplayLod {
 public:
  // The cut is of the opaque triangles of `scene` (kinds below NU_MATERIAL_TRANSPARENT: the
  // see-through ones are drawn whole, few and additive); diffuse ones hang skirts. Keeps no
  // reference to `scene`. Throws std::invalid_argument if a point index has NU_SKIRT_HANG's bit.
  explicit DisplayLod(const scene::FlatScene& scene);

  // The cut for `view_projection` (a perspective projection of a rigid view: its last row's xyz
  // is the unit view axis) at `focal` pixels per unit of tan(angle), allowing `max_error_px`
  // pixels (> 0).
  void cut(const glm::mat4& view_projection, float focal, float max_error_px, DisplayCut& out);

  // The bounds of `instance`'s triangles (every level) from its points in `scene` as they are now
  // (a moving sun); the triangles and levels must be those the cut was built from.
  void refit(const scene::FlatScene& scene, const scene::FlatInstance& instance);

 private:
  struct Node {
    glm::vec3 centre;       // of the triangle's subtree's bounding sphere
    float radius;
    float error;            // metres; 0 on finest levels
    std::uint32_t first_child, child_count;
    std::uint32_t corners[3];
    std::uint32_t neighbours[3];  // across edge (corners[k], corners[k + 1]) on the same level; ~0u: none
    bool drawn;             // opaque
    bool surface;           // hangs skirts
  };
  // Each triangle's sphere in [first, end) from its corners, then its subtree's, finest first.
  void bound(const scene::FlatScene& scene, std::uint32_t first, std::uint32_t end);

  std::vector<Node> nodes_;               // parallel to the scene's triangle table
  std::vector<std::uint32_t> roots_;      // every instance's coarsest-level triangles
  // Scratch of cut(): per triangle the last cut that drew it, and the walk's stack.
  std::vector<std::uint32_t> drawn_in_;
  std::uint32_t cuts_ = 0;
  std::vector<std::uint32_t> stack_;
};

}  // namespace nusselt::render
