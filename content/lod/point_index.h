// Nearest-point queries over a fixed set of 3D points (a k-d tree, nanoflann): snapping coarse
// vertices to the source's points, and finding candidate triangles by their centroids.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

namespace nusselt::content {

class PointIndex {
 public:
  explicit PointIndex(std::vector<glm::vec3> points);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  // Index of the point nearest to p (ties: the smallest index the tree finds first).
  std::uint32_t nearest(const glm::vec3& p) const;
  // Up to k nearest points, nearest first.
  std::vector<std::uint32_t> nearest(const glm::vec3& p, std::size_t k) const;
  std::size_t size() const { return points_.size(); }

 private:
  struct Tree;
  std::vector<glm::vec3> points_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace nusselt::content
