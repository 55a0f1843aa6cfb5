// Parents by nearest centroid (see parent_links.h).
#include "content/lod/parent_links.h"

#include <stdexcept>

#include "content/lod/point_index.h"

namespace nusselt::content {

std::vector<std::uint32_t> assign_parents(const std::vector<glm::vec3>& p, const Triangles& parents, const Triangles& children) {
  std::vector<glm::vec3> parent_centres, child_centres;
  for (const auto& t : parents) parent_centres.push_back(centroid(p, t));
  for (const auto& t : children) child_centres.push_back(centroid(p, t));
  const PointIndex by_parent(parent_centres);
  std::vector<std::uint32_t> parent(children.size());
  std::vector<std::uint32_t> count(parents.size(), 0);
  for (std::size_t c = 0; c < children.size(); ++c) ++count[parent[c] = by_parent.nearest(child_centres[c])];
  if (children.size() < parents.size())
    throw std::logic_error("a coarser level cannot have more triangles than the next finer one");
  const PointIndex by_child(child_centres);
  for (std::uint32_t q = 0; q < parents.size(); ++q) {
    if (count[q] > 0) continue;
    // Take the nearest child whose parent can spare it, searching ever wider.
    bool found = false;
    for (std::size_t k = kCandidates; !found; k *= 4) {
      for (std::uint32_t c : by_child.nearest(parent_centres[q], k)) {
        if (count[parent[c]] < 2) continue;
        --count[parent[c]];
        parent[c] = q;
        count[q] = 1;
        found = true;
        break;
      }
      if (k >= children.size()) break;
    }
    if (!found) throw std::logic_error("no child can be spared for a parent");
  }
  return parent;
}

}  // namespace nusselt::content
