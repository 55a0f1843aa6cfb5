// The LOD builder's error estimation (see level_error.h).
#include "content/lod/level_error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <set>

#include <glm/geometric.hpp>

#include "content/lod/point_index.h"

namespace nusselt::content {
namespace {

// Distance from p to triangle (a, b, c) (Ericson, Real-Time Collision Detection, 5.1.5).
float point_triangle_distance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const float denom = 1.0f / (va + vb + vc);
  return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

// Distance from each query point (every `step`-th) to the nearest of `triangles`, searched among
// the triangles whose centroids are nearest to it.
std::vector<float> nearest_distances(const std::vector<glm::vec3>& queries, const std::vector<glm::vec3>& p,
                                     const Triangles& triangles, std::size_t step = 1) {
  std::vector<float> out;
  if (queries.empty() || triangles.empty()) return out;
  std::vector<glm::vec3> centres;
  centres.reserve(triangles.size());
  for (const auto& t : triangles) centres.push_back(centroid(p, t));
  const PointIndex index(std::move(centres));
  for (std::size_t i = 0; i < queries.size(); i += step) {
    float best = INFINITY;
    for (std::uint32_t k : index.nearest(queries[i], kCandidates)) {
      const auto& t = triangles[k];
      best = std::min(best, point_triangle_distance(queries[i], p[t[0]], p[t[1]], p[t[2]]));
    }
    out.push_back(best);
  }
  return out;
}

}  // namespace

float one_sided_distance(const std::vector<glm::vec3>& queries, const std::vector<glm::vec3>& p, const Triangles& triangles) {
  const std::vector<float> d = nearest_distances(queries, p, triangles);
  return d.empty() ? 0.0f : *std::max_element(d.begin(), d.end());
}

float mean_distance(const std::vector<glm::vec3>& queries, const std::vector<glm::vec3>& p, const Triangles& triangles) {
  const std::vector<float> d = nearest_distances(queries, p, triangles, std::max<std::size_t>(1, queries.size() / 4096));
  return d.empty() ? 0.0f : float(std::accumulate(d.begin(), d.end(), 0.0) / double(d.size()));
}

float geometric_error(const std::vector<glm::vec3>& p, const Triangles& level, const Triangles& source) {
  std::vector<glm::vec3> level_centres;
  for (const auto& t : level) level_centres.push_back(centroid(p, t));
  std::set<std::uint32_t> used;
  for (const auto& t : source) used.insert(t.begin(), t.end());
  std::vector<glm::vec3> source_points;
  for (std::uint32_t v : used) source_points.push_back(p[v]);
  return std::max(one_sided_distance(source_points, p, level), one_sided_distance(level_centres, p, source));
}

}  // namespace nusselt::content
