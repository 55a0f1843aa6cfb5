// nanoflann behind PointIndex.
#include "content/lod/point_index.h"

#include <stdexcept>

#include <nanoflann.hpp>

namespace nusselt::content {

namespace {
struct Cloud {
  const std::vector<glm::vec3>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][int(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud, 3, std::uint32_t>;
}  // namespace

struct PointIndex::Tree {
  Cloud cloud;
  ::nusselt::content::Tree tree;
  explicit Tree(const std::vector<glm::vec3>* points)
      : cloud{points}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}  // builds the index
};

PointIndex::PointIndex(std::vector<glm::vec3> points) : points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("a point index needs at least one point");
  tree_ = std::make_unique<Tree>(&points_);
}

PointIndex::~PointIndex() = default;

std::uint32_t PointIndex::nearest(const glm::vec3& p) const {
  std::uint32_t index = 0;
  float distance = 0;
  tree_->tree.knnSearch(&p.x, 1, &index, &distance);
  return index;
}

std::vector<std::uint32_t> PointIndex::nearest(const glm::vec3& p, std::size_t k) const {
  k = std::min(k, points_.size());
  std::vector<std::uint32_t> indices(k);
  std::vector<float> distances(k);
  const std::size_t found = tree_->tree.knnSearch(&p.x, k, indices.data(), distances.data());
  indices.resize(found);
  return indices;
}

}  // namespace nusselt::content
