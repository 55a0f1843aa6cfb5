// Writing the flattened tables as .npy files.
#include "scene/flat_scene_files.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/npy_writer.h"
#include "scene/scene_error.h"

namespace nusselt::scene {
namespace {

// numpy descr of each table, member by member as in gpu_layout.h (offsets are checked there).
constexpr const char* kPointDescr = "[('position', '<f4', (3,)), ('material', '<u4'), ('normal', '<f4', (3,)), ('flags', '<u4')]";
constexpr const char* kTriangleDescr = "[('a', '<u4'), ('b', '<u4'), ('c', '<u4'), ('material', '<u4')]";
constexpr const char* kChildDescr = "[('first', '<u4'), ('count', '<u4'), ('distance_threshold', '<f4')]";
constexpr const char* kLevelDescr =
    "[('first_triangle', '<u4'), ('triangle_count', '<u4'), ('distance_threshold', '<f4'), ('geometric_error', '<f4')]";
constexpr const char* kMaterialDescr = "[('albedo', '<f4', (3,)), ('kind', '<u4'), ('emission', '<f4', (3,)), ('param', '<f4')]";
constexpr const char* kVec4Descr = "[('xyzw', '<f4', (4,))]";
constexpr const char* kNodeDescr =
    "[('centre', '<f4', (3,)), ('radius', '<f4'), ('cone_axis', '<f4', (3,)), ('cone_cos', '<f4'), ('first', '<u4'), "
    "('count_level', '<u4'), ('triangles', '<u4'), ('reserved', '<u4')]";

template <class T>
void write_table(const std::filesystem::path& path, const std::vector<T>& items, const char* descr) {
  io::write_file_atomically(path, io::npy_records(items.data(), items.size() * sizeof(T), items.size(), descr));
}

}  // namespace

void write_flat_scene(const FlatScene& scene, const std::filesystem::path& folder) {
  try {
    std::filesystem::create_directories(folder);
    write_table(folder / "points.npy", scene.points, kPointDescr);
    write_table(folder / "triangles.npy", scene.triangles, kTriangleDescr);
    write_table(folder / "children.npy", scene.children, kChildDescr);
    write_table(folder / "levels.npy", scene.levels, kLevelDescr);
    write_table(folder / "materials.npy", scene.materials, kMaterialDescr);
    write_table(folder / "nudges.npy", scene.view_nudges, kVec4Descr);
    write_table(folder / "nodes.npy", scene.cluster_tree.nodes, kNodeDescr);
    nlohmann::ordered_json meta;
    meta["background"] = {scene.background.x, scene.background.y, scene.background.z};
    meta["material_ids"] = scene.material_ids;
    meta["instances"] = nlohmann::ordered_json::array();
    for (const FlatInstance& i : scene.instances)
      meta["instances"].push_back({{"name", i.name},
                                   {"first_point", i.first_point},
                                   {"point_count", i.point_count},
                                   {"first_level", i.first_level},
                                   {"level_count", i.level_count}});
    nlohmann::ordered_json roots = nlohmann::ordered_json::array();
    for (const glm::uvec2& r : scene.cluster_tree.roots) roots.push_back({r.x, r.y});
    meta["cluster_tree"] = {{"roots", roots}, {"see_through_roots", scene.cluster_tree.see_through_roots}};
    io::write_file_atomically(folder / "flat.json", meta.dump(2) + "\n");
  } catch (const std::exception& e) {
    throw SceneError(fmt::format("{}: writing the flattened scene failed: {}", folder.string(), e.what()));
  }
}

}  // namespace nusselt::scene
