// Scene graph -> flat GPU tables.
#include "engine/scene/flatten.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "engine/scene/scene_error.h"

namespace nusselt::scene {
namespace {

constexpr std::size_t kMaxIndex = std::numeric_limits<std::uint32_t>::max() - 1;

// Point i of `mesh` in world space: the position by the node's matrix, the normal by its inverse
// transpose (`normals`), renormalized. Throws SceneError for a normal mapped to zero length or a
// non-finite position.
gpu::GpuPoint place_point(const Mesh& mesh, std::size_t i, const glm::mat4& world, const glm::mat3& normals,
                          std::uint32_t material, const std::string& name) {
  const glm::vec3 p = glm::vec3(world * glm::vec4(mesh.points.positions[i], 1.0f));
  const glm::vec3 n = normals * mesh.points.normals[i];
  const float length = glm::length(n);
  if (!(length > 0) || !std::isfinite(length))
    throw SceneError(fmt::format("instance '{}' point {}: the transform maps its normal to zero length", name, i));
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    throw SceneError(fmt::format("instance '{}' point {}: the transform makes its position non-finite", name, i));
  return gpu::GpuPoint{p, material, n / length, 0u};
}

class Flattener {
 public:
  explicit Flattener(const Scene& scene) {
    for (const Material& m : scene.materials) add_material(m);
    out_.background = scene.background;
  }

  void instance(const Mesh& mesh, const glm::mat4& world, const std::string& name) {
    if (out_.points.size() + 2 * mesh.points.size() > kMaxIndex ||
        out_.triangles.size() + mesh.triangle_count() > kMaxIndex)
      throw SceneError(fmt::format("instance '{}': the scene exceeds 32-bit point or triangle indices", name));
    std::vector<std::uint32_t> material_map;
    for (const Material& m : mesh.materials) material_map.push_back(resolve(m));

    FlatInstance inst;
    inst.name = name;
    inst.first_point = static_cast<std::uint32_t>(out_.points.size());
    const glm::mat3 normals = normal_matrix(world);
    const std::vector<bool> two_sided = two_sided_points(mesh, material_map);
    // Mesh point i -> its flat index (its front, when it is two-sided: its back follows).
    std::vector<std::uint32_t> flat_of(mesh.points.size());
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
      gpu::GpuPoint p = place_point(mesh, i, world, normals, material_map[mesh.points.materials[i]], name);
      flat_of[i] = static_cast<std::uint32_t>(out_.points.size());
      p.flags = two_sided[i] ? NU_SIDE_FRONT : 0u;
      out_.points.push_back(p);
      out_.point_colours.emplace_back(mesh.points.colours[i], 1.0f);
      out_.bounds.extend(p.position);
      if (two_sided[i]) {
        out_.points.push_back(gpu::GpuPoint{p.position, p.material, -p.normal, NU_SIDE_BACK});
        out_.point_colours.emplace_back(mesh.points.colours[i], 1.0f);
      }
    }
    inst.point_count = static_cast<std::uint32_t>(out_.points.size()) - inst.first_point;
    check_float_resolution(mesh, world, inst, name);
    // A transform with negative determinant mirrors the mesh: swap two indices so that the front
    // stays counter-clockwise.
    const bool mirrored = glm::determinant(glm::mat3(world)) < 0;
    add_view_nudges(mesh.finest(), flat_of, two_sided);
    inst.first_level = static_cast<std::uint32_t>(out_.levels.size());
    inst.level_count = static_cast<std::uint32_t>(mesh.levels.size());
    // World-space distances: the levels' metres scaled by the transform's largest axis scale.
    const float scale = max_scale(world);
    std::uint32_t level_first = static_cast<std::uint32_t>(out_.triangles.size());
    for (std::size_t l = 0; l < mesh.levels.size(); ++l) {
      const LodLevel& level = mesh.levels[l];
      const std::uint32_t next_first = level_first + static_cast<std::uint32_t>(level.triangles.size());
      out_.levels.push_back(gpu::GpuLodLevel{level_first, static_cast<std::uint32_t>(level.triangles.size()),
                                             level.distance_threshold * scale, level.geometric_error * scale,
                                             lighting_distance_of(level) * scale});
      for (std::size_t t = 0; t < level.triangles.size(); ++t) {
        const MeshTriangle& tri = level.triangles[t];
        const std::uint32_t a = flat_of[tri.v[0]], b = flat_of[tri.v[1]], c = flat_of[tri.v[2]];
        out_.triangles.push_back(mirrored ? gpu::GpuTriangle{a, c, b, material_map[tri.material]}
                                          : gpu::GpuTriangle{a, b, c, material_map[tri.material]});
        out_.children.push_back(level.children.empty()
                                    ? gpu::GpuChildRange{0, 0, 0.0f}
                                    : gpu::GpuChildRange{next_first + level.children[t].first, level.children[t].count,
                                                         level.distance_threshold * scale});
      }
      level_first = next_first;
    }
    std::vector<float> shading(mesh.levels.size());
    for (std::size_t l = 0; l < mesh.levels.size(); ++l) shading[l] = mesh.levels[l].shading_error * scale;
    set_refinement_distances(inst, shading);
    out_.instances.push_back(std::move(inst));
  }

  FlatScene take() { return std::move(out_); }

 private:
  // Each non-finest triangle's own refinement distance (GpuChildRange::distance_threshold): 16 x
  // its error, at most its level's (whose error is the largest over the level, or what an
  // imported mesh's builder measured). A triangle's error is the largest world-space distance of
  // a finest-level point below it from it, or of those below a triangle of its level that shares
  // a corner with it: a view point on the fine surface next to a coarse triangle may lie under it
  // by its neighbour's error, and must then see it refined (else the coarse triangle closes the
  // sky over it). A view then refines only where the surface around the triangle is that far
  // off: on the valley's terrain the median triangle of a level is 2 to 6 times closer to its
  // children than the level's worst.
  void set_refinement_distances(const FlatInstance& inst, const std::vector<float>& shading_error) {
    const std::uint32_t finest = inst.first_level + inst.level_count - 1;
    std::vector<float> own;
    // Per point of the instance (every level's corners are its points): the largest error of the
    // level's triangles at it.
    std::vector<float> at_corner;
    for (std::uint32_t l = inst.first_level; l < finest; ++l) {
      const gpu::GpuLodLevel& level = out_.levels[l];
      own.assign(level.triangle_count, 0.0f);
      at_corner.assign(inst.point_count, 0.0f);
      for (std::uint32_t t = level.first_triangle; t < level.first_triangle + level.triangle_count; ++t) {
        const gpu::GpuChildRange& range = out_.children[t];
        if (range.count == 0) continue;
        const gpu::GpuTriangle& tri = out_.triangles[t];
        const glm::dvec3 a = position(tri.a), b = position(tri.b), c = position(tri.c);
        double error = 0;
        for_each_finest_below(t, [&](const gpu::GpuTriangle& f) {
          for (const std::uint32_t v : {f.a, f.b, f.c}) error = std::max(error, point_triangle_distance(position(v), a, b, c));
        });
        own[t - level.first_triangle] = float(error);
        for (const std::uint32_t v : {tri.a, tri.b, tri.c})
          at_corner[v - inst.first_point] = std::max(at_corner[v - inst.first_point], float(error));
      }
      for (std::uint32_t t = level.first_triangle; t < level.first_triangle + level.triangle_count; ++t) {
        gpu::GpuChildRange& range = out_.children[t];
        if (range.count == 0) continue;
        const gpu::GpuTriangle& tri = out_.triangles[t];
        const float geometric = std::max({own[t - level.first_triangle], at_corner[tri.a - inst.first_point],
                                          at_corner[tri.b - inst.first_point], at_corner[tri.c - inst.first_point]});
        const float shading = shading_error[l - inst.first_level];
        const float level_distance = range.distance_threshold;
        range.distance_threshold = std::min(level_distance, distance_threshold_for(std::max(geometric, shading)));
        if (shading > geometric)
          add_shaded_refinement(t, std::min(level_distance, distance_threshold_for(geometric)),
                                std::min(level_distance, distance_threshold_for(shading)));
      }
    }
  }
  glm::dvec3 position(std::uint32_t point) const { return glm::dvec3(out_.points[point].position); }

  // Calls visit(finest triangle) for every finest-level triangle below triangle t, through the
  // child ranges (t itself when it is on the finest level).
  template <class Visit>
  void for_each_finest_below(std::uint32_t t, Visit visit) {
    stack_.assign({t});
    while (!stack_.empty()) {
      const std::uint32_t u = stack_.back();
      stack_.pop_back();
      const gpu::GpuChildRange& range = out_.children[u];
      if (range.count == 0) {
        visit(out_.triangles[u]);
        continue;
      }
      for (std::uint32_t k = 0; k < range.count; ++k) stack_.push_back(range.first + k);
    }
  }

  // A shaded triangle and the corners of every finest triangle below it (each point once, in
  // index order) with their weights in it.
  void add_shaded_refinement(std::uint32_t t, float geometric_distance, float shading_distance) {
    std::vector<std::uint32_t> below;
    for_each_finest_below(t, [&](const gpu::GpuTriangle& f) { below.insert(below.end(), {f.a, f.b, f.c}); });
    std::sort(below.begin(), below.end());
    below.erase(std::unique(below.begin(), below.end()), below.end());
    const gpu::GpuTriangle& tri = out_.triangles[t];
    const glm::vec3 a = out_.points[tri.a].position, b = out_.points[tri.b].position, c = out_.points[tri.c].position;
    const auto first = static_cast<std::uint32_t>(out_.shading_samples.size());
    for (const std::uint32_t p : below)
      out_.shading_samples.push_back({p, closest_point_weights(out_.points[p].position, a, b, c)});
    out_.shaded_refinements.push_back({t, first, static_cast<std::uint32_t>(below.size()), geometric_distance,
                                       shading_distance});
  }

  // Far from the origin float32 cannot hold a mesh's shape: at x metres positions are rounded by
  // up to x * 2^-24, and once that is a sizeable part of the mesh's edges its triangles fold and
  // views see holes (a 2 m disk at 10,000 km was 11 % off, STABILITY.md). The rounding must stay
  // within kMaxRoundingPerEdge of the instance's typical edge: the median over its finest
  // triangles of each one's shortest edge (computed in double from the mesh's own coordinates,
  // which are not far out; the shortest, since a long thin triangle folds by its short side).
  // Otherwise the scene is refused with what to do about it.
  void check_float_resolution(const Mesh& mesh, const glm::mat4& world, const FlatInstance& inst,
                              const std::string& name) const {
    double farthest = 0.0;
    for (std::uint32_t i = 0; i < inst.point_count; ++i) {
      const glm::vec3& p = out_.points[inst.first_point + i].position;
      farthest = std::max({farthest, std::abs(double(p.x)), std::abs(double(p.y)), std::abs(double(p.z))});
    }
    const double rounding = farthest * std::ldexp(1.0, -24);
    const glm::dmat3 linear(world);
    std::vector<double> edges;
    edges.reserve(mesh.finest().triangles.size());
    for (const MeshTriangle& t : mesh.finest().triangles) {
      double shortest = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k)
        shortest = std::min(shortest, glm::length(linear * (glm::dvec3(mesh.points.positions[t.v[(k + 1) % 3]]) -
                                                            glm::dvec3(mesh.points.positions[t.v[k]]))));
      edges.push_back(shortest);
    }
    if (edges.empty()) return;
    std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
    const double median = edges[edges.size() / 2];
    if (median > 0.0 && rounding > kMaxRoundingPerEdge * median)
      throw SceneError(fmt::format(
          "instance '{}': its points lie up to {:.4g} m from the origin, where float32 rounds a position by up to "
          "{:.2g} m, more than {} of its typical edge ({:.3g} m, the median shortest edge of its triangles): move "
          "the scene nearer the origin (translate its root nodes so that what is viewed lies within about {:.3g} m "
          "of it)",
          name, farthest, rounding, kMaxRoundingPerEdge, median, kMaxRoundingPerEdge * median * std::ldexp(1.0, 24)));
  }

  // Which points of `mesh` are two-sided: those of a card material, and every corner of a card
  // triangle on any level (a card's back face shows its corners' backs, so each must have one).
  std::vector<bool> two_sided_points(const Mesh& mesh, const std::vector<std::uint32_t>& material_map) const {
    const auto is_card = [&](std::uint32_t m) { return out_.materials[material_map[m]].kind == NU_MATERIAL_CARD; };
    std::vector<bool> two_sided(mesh.points.size());
    for (std::size_t i = 0; i < mesh.points.size(); ++i) two_sided[i] = is_card(mesh.points.materials[i]);
    for (const LodLevel& level : mesh.levels)
      for (const MeshTriangle& t : level.triangles)
        if (is_card(t.material))
          for (const std::uint32_t v : t.v) two_sided[v] = true;
    return two_sided;
  }

  // Per point: the sum of the unit directions to the centroids of its triangles, made tangent
  // (a slightly non-planar fan must not push the origin through the surface), 1/1000 of its
  // shortest incident edge long (world space, after the transform). Around an interior point
  // the directions cancel and it stays put; on an edge or a corner they all point into the
  // face, and the sum is at least about one unit long. A back point moves as its front does (the
  // nudge is tangent to both).
  void add_view_nudges(const LodLevel& finest, const std::vector<std::uint32_t>& flat_of,
                       const std::vector<bool>& two_sided) {
    const std::size_t count = flat_of.size();
    std::vector<glm::vec3> towards(count, glm::vec3(0.0f));
    std::vector<float> shortest(count, std::numeric_limits<float>::infinity());
    for (const MeshTriangle& t : finest.triangles) {
      glm::vec3 p[3];
      for (int k = 0; k < 3; ++k) p[k] = out_.points[flat_of[t.v[k]]].position;
      const glm::vec3 centroid = (p[0] + p[1] + p[2]) / 3.0f;
      for (int k = 0; k < 3; ++k) {
        const float edge = std::min(glm::length(p[(k + 1) % 3] - p[k]), glm::length(p[(k + 2) % 3] - p[k]));
        if (!(edge > 0)) continue;  // a degenerate triangle says nothing about the direction
        const glm::vec3 to = centroid - p[k];
        const float length = glm::length(to);
        if (length > 0) towards[t.v[k]] += to / length;
        shortest[t.v[k]] = std::min(shortest[t.v[k]], edge);
      }
    }
    for (std::size_t i = 0; i < count; ++i) {
      const glm::vec3 n = out_.points[flat_of[i]].normal;
      const glm::vec3 tangent = towards[i] - glm::dot(towards[i], n) * n;
      const float length = glm::length(tangent);
      const bool usable = length > 0.5f && std::isfinite(shortest[i]);
      const glm::vec4 nudge(usable ? tangent * (1e-3f * shortest[i] / length) : glm::vec3(0.0f), 0.0f);
      out_.view_nudges.push_back(nudge);
      if (two_sided[i]) out_.view_nudges.push_back(nudge);
    }
  }

  static float max_scale(const glm::mat4& m) {
    return std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
  }

  std::uint32_t add_material(const Material& m) {
    const auto index = static_cast<std::uint32_t>(out_.materials.size());
    out_.materials.push_back(to_gpu(m));
    out_.material_ids.push_back(m.id);
    out_.material_extras.push_back(MaterialExtra{m.reflectance, m.ior, m.texture});
    by_id_[m.id] = index;
    return index;
  }

  // The scene's definition if it has one, else the mesh's own (first one met wins).
  std::uint32_t resolve(const Material& m) {
    if (auto it = by_id_.find(m.id); it != by_id_.end()) return it->second;
    if (std::string why = validate(m); !why.empty()) throw SceneError(fmt::format("material '{}': {}", m.id, why));
    return add_material(m);
  }

  FlatScene out_;
  std::vector<std::uint32_t> stack_;  // for_each_finest_below's, kept between calls
  std::map<std::string, std::uint32_t> by_id_;
};

// The kernel sums a pixel's optical depth in fixed point (NU_OPTICAL_DEPTH_STEPS in
// gpu_layout.h): a volume's extinction times the longest ray segment in the scene must stay
// within NU_MAX_VOLUME_OPTICAL_DEPTH, which is opaque many times over.
void check_optical_depths(const FlatScene& flat) {
  if (flat.bounds.empty) return;
  const double extent = glm::length(glm::dvec3(flat.bounds.max) - glm::dvec3(flat.bounds.min));
  for (std::size_t i = 0; i < flat.materials.size(); ++i) {
    const gpu::GpuMaterial& m = flat.materials[i];
    if (m.kind != NU_MATERIAL_CLOUD && m.kind != NU_MATERIAL_ATMOSPHERE) continue;
    const double tau = double(m.param) * extent;
    if (tau > NU_MAX_VOLUME_OPTICAL_DEPTH)
      throw SceneError(fmt::format("material '{}': extinction {} per metre across the scene's {:.6g} m is an optical "
                                   "depth of {:.6g}, beyond the kernel's {} (lower the extinction: an optical depth of 30 "
                                   "already lets through only 1e-13)",
                                   flat.material_ids[i], m.param, extent, tau, NU_MAX_VOLUME_OPTICAL_DEPTH));
  }
}

}  // namespace

std::vector<gpu::GpuTriangle> FlatScene::finest_triangles() const {
  std::vector<gpu::GpuTriangle> out;
  for (const FlatInstance& inst : instances) {
    const gpu::GpuLodLevel& finest = levels[inst.first_level + inst.level_count - 1];
    out.insert(out.end(), triangles.begin() + finest.first_triangle,
               triangles.begin() + finest.first_triangle + finest.triangle_count);
  }
  return out;
}

FlatScene flatten(const Scene& scene, double time) {
  if (std::string why = validate(scene); !why.empty()) throw SceneError(fmt::format("scene '{}': {}", scene.name, why));
  Flattener flat(scene);
  std::function<void(const Node&, const glm::mat4&)> visit = [&](const Node& node, const glm::mat4& parent) {
    const glm::mat4 world = parent * node.transform.matrix();
    if (node.mesh) {
      const SceneMesh& m = scene.meshes[*node.mesh];
      flat.instance(*m.mesh, world, node.name.empty() ? m.name : node.name);
    }
    for (const Node& child : node.children) visit(child, world);
  };
  for (const Node& root : scene.nodes) visit(root, glm::mat4(1.0f));
  for (const Sun& sun : scene.suns) flat.instance(sun.mesh(time), glm::mat4(1.0f), sun.name);
  FlatScene out = flat.take();
  out.suns = scene.suns;
  out.time = time;
  check_optical_depths(out);
  out.cluster_tree = build_cluster_tree(out);
  return out;
}

Camera framing_camera(const FlatScene& flat) {
  Camera c;
  c.name = "framing";
  const glm::vec3 centre = 0.5f * (flat.bounds.min + flat.bounds.max);
  const float radius = std::max(1e-3f, 0.5f * glm::length(flat.bounds.max - flat.bounds.min));
  c.target = centre;
  c.position = centre + glm::vec3(0.0f, 0.3f * radius, 2.2f * radius);
  c.vertical_fov_deg = 45.0f;
  return c;
}

const FlatInstance* find_instance(const FlatScene& flat, const std::string& name) {
  for (const FlatInstance& inst : flat.instances)
    if (inst.name == name) return &inst;
  return nullptr;
}

std::vector<gpu::GpuPoint> sun_points(const FlatScene& flat, const Sun& sun, double time) {
  const FlatInstance* inst = find_instance(flat, sun.name);
  const Mesh mesh = sun.mesh(time);
  if (!inst || inst->point_count != mesh.points.size())
    throw SceneError(fmt::format("the flat scene has no sun '{}' of {} points", sun.name, mesh.points.size()));
  // As flatten places a sun: the identity transform, the materials the flat scene resolved.
  const glm::mat4 world(1.0f);
  std::vector<gpu::GpuPoint> out;
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    out.push_back(place_point(mesh, i, world, normal_matrix(world), flat.points[inst->first_point + i].material, sun.name));
  return out;
}

}  // namespace nusselt::scene
