// The procedural generators' registry: each generator by name, with its parameters' summary (the
// generators themselves are in engine/scene/generators/: shapes, terrain, foliage).
#include "engine/scene/procedural.h"

#include <string>

#include <fmt/format.h>

#include "engine/scene/generators/generators.h"
#include "engine/scene/scene_error.h"

namespace nusselt::scene {

using namespace procedural;

const std::vector<Generator>& generators() {
  static const std::vector<Generator> all{
      {"quad", "p0..p3 (corners, counter-clockwise from the front), subdivisions=1, levels=1, material; each coarser level has half the cells per side", make_quad},
      {"disk", "centre, normal=[0,1,0], radius=1, segments=32, rings=4, material", make_disk},
      {"box", "min, max, subdivisions=1, inward=false, material", make_box},
      {"sphere",
       "centre, radius=1, scale=[1,1,1], segments=32, rings=16, inward=false, levels=1, material; each coarser level "
       "halves segments and rings",
       make_sphere},
      {"heightfield",
       "size=2000, amplitude=120, valley_depth=150, feature_size=400, seed=1, base_cells=45, levels=4, material; "
       "(base_cells * 2^(levels-1))^2 * 2 triangles at the finest level, a triangle-linked LOD hierarchy",
       make_heightfield},
      {"foliage",
       "the heightfield's terrain parameters, count=2000, card_width=1.5, card_height=2, margin=50, "
       "placement_seed=7, levels=1, lighting_angle=0.25, material; each coarser level stands in for runs of four "
       "cards by an upright triangle of their area, and lights them where its stand-ins are lighting_angle "
       "radians apart (0: where its geometry refines)",
       make_foliage},
      {"clouds",
       "count=5, extent=1600, altitude=450, min_radius=80, max_radius=200, segments=16, seed=3, levels=1, material; "
       "each coarser level halves the segments",
       make_clouds},
  };
  return all;
}

Mesh generate(std::string_view name, const ParamSet& params, std::size_t max_triangles) {
  for (const Generator& g : generators()) {
    if (g.name != name) continue;
    Mesh mesh = g.make(params, max_triangles);
    params.reject_unused(fmt::format("generator '{}'", name));
    mesh.source = fmt::format("generator:{}", name);
    if (std::string why = validate(mesh); !why.empty())
      throw SceneError(fmt::format("generator '{}' made an invalid mesh ({}): the parameters are out of its range", name, why));
    return mesh;
  }
  std::string known;
  for (const Generator& g : generators()) known += (known.empty() ? "" : ", ") + std::string(g.name);
  throw SceneError(fmt::format("unknown generator '{}' (known: {})", name, known));
}

}  // namespace nusselt::scene
