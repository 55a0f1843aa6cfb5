// The LOD invariants (see lod_check.h).
#include "content/lod/lod_check.h"

#include <fmt/format.h>

namespace nusselt::content {

LodCheck check_lod(const scene::Mesh& mesh) {
  LodCheck out;
  if (std::string why = scene::validate(mesh); !why.empty()) out.problems.push_back(why);
  for (const scene::LodLevel& level : mesh.levels)
    out.levels.push_back({level.triangles.size(), level.geometric_error, level.distance_threshold});
  if (!out.problems.empty() || mesh.levels.empty()) return out;
  // (validate(Mesh) has already checked that every triangle below the coarsest level has exactly
  // one parent, in a contiguous non-empty range.)
  for (std::size_t l = 0; l + 1 < mesh.levels.size(); ++l) {
    if (mesh.levels[l].triangles.size() > mesh.levels[l + 1].triangles.size())
      out.problems.push_back(fmt::format("level {} has more triangles than the finer level {}", l, l + 1));
    if (!(mesh.levels[l].distance_threshold > 0))
      out.problems.push_back(fmt::format("level {}: no refinement distance", l));
  }
  // Coarse levels live on the finest level's points.
  std::vector<bool> finest_point(mesh.points.size(), false);
  for (const scene::MeshTriangle& t : mesh.levels.back().triangles)
    for (std::uint32_t v : t.v) finest_point[v] = true;
  for (std::size_t l = 0; l + 1 < mesh.levels.size(); ++l) {
    std::size_t foreign = 0;
    for (const scene::MeshTriangle& t : mesh.levels[l].triangles)
      for (std::uint32_t v : t.v) foreign += !finest_point[v];
    if (foreign) out.problems.push_back(fmt::format("level {}: {} corners use points the finest level does not", l, foreign));
  }
  return out;
}

}  // namespace nusselt::content
