// The display's cut: bounds and neighbours once, then a walk per frame (render/display_lod.h).
#include "engine/render/display_lod.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace nusselt::render {

DisplayLod::DisplayLod(const scene::FlatScene& scene) {
  if (scene.points.size() > NU_SKIRT_HANG)
    throw std::invalid_argument(fmt::format("display levels of detail: {} points, at most {}", scene.points.size(),
                                            NU_SKIRT_HANG));
  const std::size_t n = scene.triangles.size();
  nodes_.resize(n);
  drawn_in_.assign(n, 0);
  for (std::size_t t = 0; t < n; ++t) {
    const gpu::GpuTriangle& tri = scene.triangles[t];
    const gpu::GpuChildRange& c = scene.children[t];
    const std::uint32_t kind = scene.materials[tri.material].kind;
    Node& node = nodes_[t];
    node.corners[0] = tri.a;
    node.corners[1] = tri.b;
    node.corners[2] = tri.c;
    // The refinement distance is 16 x the error (gpu_layout.h, GpuChildRange).
    node.error = c.count > 0 ? c.distance_threshold / 16.0f : 0.0f;
    node.first_child = c.first;
    node.child_count = c.count;
    std::fill(std::begin(node.neighbours), std::end(node.neighbours), ~0u);
    node.drawn = kind < NU_MATERIAL_TRANSPARENT;
    node.surface = kind == NU_MATERIAL_DIFFUSE;
  }
  bound(scene, 0, std::uint32_t(n));
  // Neighbours on each level: the triangles that share an edge's two points (the first two where
  // more do).
  std::unordered_map<std::uint64_t, std::uint32_t> open_edges;
  for (const gpu::GpuLodLevel& level : scene.levels) {
    open_edges.clear();
    for (std::uint32_t t = level.first_triangle; t < level.first_triangle + level.triangle_count; ++t) {
      Node& node = nodes_[t];
      if (!node.surface) continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t u = node.corners[k], v = node.corners[(k + 1) % 3];
        const std::uint64_t key = std::uint64_t(std::min(u, v)) << 32 | std::max(u, v);
        const auto [it, inserted] = open_edges.try_emplace(key, t);
        if (inserted || it->second == ~0u) continue;
        Node& other = nodes_[it->second];
        for (int j = 0; j < 3; ++j) {
          const std::uint32_t a = other.corners[j], b = other.corners[(j + 1) % 3];
          if (std::min(a, b) == std::min(u, v) && std::max(a, b) == std::max(u, v)) other.neighbours[j] = t;
        }
        node.neighbours[k] = it->second;
        it->second = ~0u;  // paired
      }
    }
  }
  for (const scene::FlatInstance& instance : scene.instances) {
    if (instance.level_count == 0) continue;
    const gpu::GpuLodLevel& coarsest = scene.levels[instance.first_level];
    for (std::uint32_t t = coarsest.first_triangle; t < coarsest.first_triangle + coarsest.triangle_count; ++t)
      roots_.push_back(t);
  }
}

void DisplayLod::bound(const scene::FlatScene& scene, std::uint32_t first, std::uint32_t end) {
  for (std::uint32_t t = first; t < end; ++t) {
    Node& node = nodes_[t];
    const glm::vec3 p[3] = {scene.points[node.corners[0]].position, scene.points[node.corners[1]].position,
                            scene.points[node.corners[2]].position};
    node.centre = (p[0] + p[1] + p[2]) / 3.0f;
    node.radius = std::max({glm::distance(node.centre, p[0]), glm::distance(node.centre, p[1]),
                            glm::distance(node.centre, p[2])});
  }
  // A triangle's children lie on the next level, later in the table.
  for (std::uint32_t t = end; t-- > first;) {
    Node& node = nodes_[t];
    for (std::uint32_t k = 0; k < node.child_count; ++k) {
      const Node& child = nodes_[node.first_child + k];
      node.radius = std::max(node.radius, glm::distance(node.centre, child.centre) + child.radius);
    }
  }
}

void DisplayLod::refit(const scene::FlatScene& scene, const scene::FlatInstance& instance) {
  if (instance.level_count == 0) return;
  const gpu::GpuLodLevel& coarsest = scene.levels[instance.first_level];
  const gpu::GpuLodLevel& finest = scene.levels[instance.first_level + instance.level_count - 1];
  bound(scene, coarsest.first_triangle, finest.first_triangle + finest.triangle_count);
}

void DisplayLod::cut(const glm::mat4& view_projection, float focal, float max_error_px, DisplayCut& out) {
  out.triangles.clear();
  out.elements.clear();
  out.skirts.clear();
  out.culled = 0;
  if (++cuts_ == 0) {  // the stamps wrapped round
    std::fill(drawn_in_.begin(), drawn_in_.end(), 0);
    cuts_ = 1;
  }
  glm::vec4 row[4];
  for (int i = 0; i < 4; ++i) row[i] = glm::vec4(view_projection[0][i], view_projection[1][i], view_projection[2][i],
                                                 view_projection[3][i]);
  // The frustum's sides and near plane (clip-space -w <= x, y, z and x, y <= w), unit normals.
  glm::vec4 planes[5] = {row[3] + row[0], row[3] - row[0], row[3] + row[1], row[3] - row[1], row[3] + row[2]};
  for (glm::vec4& plane : planes) plane /= glm::length(glm::vec3(plane));
  // 1 / cos of the frame's corner angle: tan of the half angles is 1 / the projection's scales.
  const float sx = glm::length(glm::vec3(row[0])), sy = glm::length(glm::vec3(row[1]));
  const float stretch = std::sqrt(1.0f + 1.0f / (sx * sx) + 1.0f / (sy * sy));
  const float depth_per_error = focal * stretch / max_error_px;  // refine nearer than error x this
  const glm::vec4& axis = row[3];                                // w: the view depth

  stack_.assign(roots_.rbegin(), roots_.rend());
  while (!stack_.empty()) {
    const std::uint32_t t = stack_.back();
    stack_.pop_back();
    const Node& node = nodes_[t];
    bool outside = false;
    for (const glm::vec4& plane : planes)
      outside = outside || glm::dot(glm::vec3(plane), node.centre) + plane.w < -node.radius;
    if (outside) {
      ++out.culled;
      continue;
    }
    const float depth = glm::dot(glm::vec3(axis), node.centre) + axis.w - node.radius;
    if (node.child_count > 0 && depth < node.error * depth_per_error) {
      for (std::uint32_t k = node.child_count; k-- > 0;) stack_.push_back(node.first_child + k);
      continue;
    }
    if (!node.drawn) continue;
    out.triangles.push_back(t);
    drawn_in_[t] = cuts_;
    out.elements.insert(out.elements.end(), std::begin(node.corners), std::end(node.corners));
  }
  // Skirts on the edges whose neighbour on the same level is not drawn.
  for (const std::uint32_t t : out.triangles) {
    const Node& node = nodes_[t];
    if (!node.surface) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t other = node.neighbours[k];
      if (other == ~0u || drawn_in_[other] == cuts_) continue;
      const std::uint32_t u = node.corners[k], v = node.corners[(k + 1) % 3];
      out.skirts.insert(out.skirts.end(), {u, v, v | NU_SKIRT_HANG, u, v | NU_SKIRT_HANG, u | NU_SKIRT_HANG});
    }
  }
}

}  // namespace nusselt::render
