// Linking by parent (see linking.h).
#include "engine/lod/linking.h"

#include <algorithm>
#include <numeric>

namespace nusselt::lod {

Links link_by_parent(const std::vector<std::uint32_t>& parent, std::size_t parent_count) {
  Links links;
  links.order.resize(parent.size());
  std::iota(links.order.begin(), links.order.end(), 0u);
  std::stable_sort(links.order.begin(), links.order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return parent[a] < parent[b]; });
  links.ranges.assign(parent_count, ChildRange{});
  for (std::uint32_t k = 0; k < links.order.size(); ++k) {
    ChildRange& range = links.ranges[parent[links.order[k]]];
    if (range.count == 0) range.first = k;
    ++range.count;
  }
  return links;
}

}  // namespace nusselt::lod
