// Concatenating LOD meshes level by level (see mesh_merge.h).
#include "content/lod/mesh_merge.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "engine/scene/scene_error.h"

namespace nusselt::content {
namespace {

// `mesh` with `levels` levels: its coarsest level repeated above itself, each copy the one-to-one
// parent of the level below (refining it changes nothing but keeps the hierarchy uniform).
scene::Mesh padded(const scene::Mesh& mesh, std::size_t levels) {
  scene::Mesh out = mesh;
  while (out.levels.size() < levels) {
    scene::LodLevel copy = out.levels.front();
    copy.children.clear();
    for (std::uint32_t t = 0; t < copy.triangles.size(); ++t) copy.children.push_back({t, 1});
    // The same surface: no error, but a positive refinement distance so that the walk descends.
    copy.geometric_error = out.levels.front().geometric_error;
    copy.distance_threshold = std::max(out.levels.front().distance_threshold, 1e-6f);
    out.levels.insert(out.levels.begin(), copy);
  }
  return out;
}

}  // namespace

scene::Mesh merge_meshes(const std::vector<scene::Mesh>& parts) {
  if (parts.size() == 1) return parts.front();
  std::size_t levels = 0;
  for (const scene::Mesh& m : parts) levels = std::max(levels, m.levels.size());
  scene::Mesh out;
  out.levels.resize(levels);
  std::map<std::string, std::uint32_t> material_index;
  for (const scene::Mesh& original : parts) {
    const scene::Mesh part = padded(original, levels);
    // Materials by id.
    std::vector<std::uint32_t> remap;
    for (const scene::Material& m : part.materials) {
      const auto it = material_index.find(m.id);
      if (it == material_index.end()) {
        material_index[m.id] = std::uint32_t(out.materials.size());
        remap.push_back(std::uint32_t(out.materials.size()));
        out.materials.push_back(m);
      } else {
        if (out.materials[it->second] != m)
          throw scene::SceneError(fmt::format("material '{}' is defined differently by two of the files", m.id));
        remap.push_back(it->second);
      }
    }
    const auto point_base = std::uint32_t(out.points.size());
    for (std::size_t i = 0; i < part.points.size(); ++i)
      out.points.add(part.points.positions[i], part.points.normals[i], remap[part.points.materials[i]],
                     part.points.colours[i]);
    for (std::size_t l = 0; l < levels; ++l) {
      scene::LodLevel& dst = out.levels[l];
      const scene::LodLevel& src = part.levels[l];
      const auto child_base = l + 1 < levels ? std::uint32_t(out.levels[l + 1].triangles.size()) : 0u;
      for (const scene::MeshTriangle& t : src.triangles)
        dst.triangles.push_back({{t.v[0] + point_base, t.v[1] + point_base, t.v[2] + point_base}, remap[t.material]});
      for (const scene::ChildRange& r : src.children) dst.children.push_back({r.first + child_base, r.count});
      // One refinement distance per level: the largest keeps every part's error under a pixel.
      dst.geometric_error = std::max(dst.geometric_error, src.geometric_error);
      // The lighting's too: the farthest of the parts', and 0 again where that is the merged
      // level's own refinement distance.
      const float light = std::max(scene::lighting_distance_of(dst), scene::lighting_distance_of(src));
      dst.distance_threshold = std::max(dst.distance_threshold, src.distance_threshold);
      dst.lighting_distance = light < dst.distance_threshold ? light : 0.0f;
    }
  }
  if (std::string why = scene::validate(out); !why.empty())
    throw scene::SceneError(fmt::format("merging the files made an invalid mesh: {}", why));
  return out;
}

}  // namespace nusselt::content
