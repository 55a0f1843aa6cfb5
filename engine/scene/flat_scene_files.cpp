// Writing the flattened tables as .npy files.
#include "engine/scene/flat_scene_files.h"

#include <set>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/io/atomic_file.h"
#include "engine/io/crc32.h"
#include "engine/io/npy_writer.h"
#include "engine/scene/scene_error.h"
#include "engine/scene/sun_table.h"
#include "engine/scene/walk_roots.h"

namespace nusselt::scene {
namespace {

// numpy descr of each table, member by member as in gpu_layout.h (offsets are checked there).
constexpr const char* kPointDescr = "[('position', '<f4', (3,)), ('material', '<u4'), ('normal', '<f4', (3,)), ('flags', '<u4')]";
constexpr const char* kTriangleDescr = "[('a', '<u4'), ('b', '<u4'), ('c', '<u4'), ('material', '<u4')]";
constexpr const char* kChildDescr = "[('first', '<u4'), ('count', '<u4'), ('distance_threshold', '<f4')]";
constexpr const char* kLevelDescr =
    "[('first_triangle', '<u4'), ('triangle_count', '<u4'), ('distance_threshold', '<f4'), ('geometric_error', '<f4'), "
    "('lighting_distance', '<f4')]";
constexpr const char* kMaterialDescr = "[('albedo', '<f4', (3,)), ('kind', '<u4'), ('emission', '<f4', (3,)), ('param', '<f4')]";
constexpr const char* kVec4Descr = "[('xyzw', '<f4', (4,))]";
constexpr const char* kNodeDescr =
    "[('centre', '<f4', (3,)), ('radius', '<f4'), ('cone_axis', '<f4', (3,)), ('cone_cos', '<f4'), ('first', '<u4'), "
    "('count_level', '<u4'), ('triangles', '<u4'), ('region', '<u4')]";

constexpr const char* kShadedDescr =
    "[('triangle', '<u4'), ('first_sample', '<u4'), ('sample_count', '<u4'), ('geometric_distance', '<f4'), "
    "('shading_distance', '<f4')]";
constexpr const char* kSampleDescr = "[('point', '<u4'), ('weights', '<f4', (3,))]";
constexpr const char* kSunDescr = "[('position', '<f4', (3,)), ('radius', '<f4'), ('radiance', '<f4', (3,)), ('material', '<u4')]";
static_assert(sizeof(ShadedRefinement) == 20 && sizeof(ShadingSample) == 16);

// The tables' names, in the order written.
constexpr const char* kTables[] = {"points", "triangles", "children",        "levels",          "materials", "nudges",
                                   "nodes",  "shaded",    "shading_samples", "triangle_bounds", "suns"};

// Writes one table as NAME.CRC.npy (CRC: the CRC-32 of its bytes, eight hex digits) and returns
// that file name, so that a new set of tables never overwrites the one flat.json names now.
template <class T>
std::string write_table(const std::filesystem::path& folder, const char* name, const std::vector<T>& items,
                        const char* descr) {
  const std::string bytes = io::npy_records(items.data(), items.size() * sizeof(T), items.size(), descr);
  const std::string file = fmt::format("{}.{:08x}.npy", name, io::crc32_of(bytes));
  io::write_file_atomically(folder / file, bytes);
  return file;
}

// After flat.json is in place: the tables it no longer names (NAME.npy of older writers, or
// NAME.CRC.npy) go. A leftover is harmless, so failures are ignored.
void remove_stale_tables(const std::filesystem::path& folder, const std::set<std::string>& keep) {
  std::error_code ec;
  std::vector<std::filesystem::path> doomed;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string file = it->path().filename().string();
    for (const char* name : kTables) {
      const std::string stem = std::string(name) + ".";
      const bool legacy = file == stem + "npy";
      const bool hashed = file.size() == stem.size() + 12 && file.compare(0, stem.size(), stem) == 0 &&
                          file.compare(file.size() - 4, 4, ".npy") == 0 &&
                          file.find_first_not_of("0123456789abcdef", stem.size()) == stem.size() + 8;
      if ((legacy || hashed) && !keep.count(file)) doomed.push_back(it->path());
    }
  }
  for (const std::filesystem::path& p : doomed) std::filesystem::remove(p, ec);
}

// Walk entries as [[first, count_level], ...].
nlohmann::ordered_json entries(const std::vector<glm::uvec2>& ranges) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const glm::uvec2& r : ranges) out.push_back({r.x, r.y});
  return out;
}

}  // namespace

void write_flat_scene(const FlatScene& scene, const std::filesystem::path& folder) {
  try {
    std::filesystem::create_directories(folder);
    nlohmann::ordered_json tables;
    tables["points"] = write_table(folder, "points", scene.points, kPointDescr);
    tables["triangles"] = write_table(folder, "triangles", scene.triangles, kTriangleDescr);
    tables["children"] = write_table(folder, "children", scene.children, kChildDescr);
    tables["levels"] = write_table(folder, "levels", scene.levels, kLevelDescr);
    tables["materials"] = write_table(folder, "materials", scene.materials, kMaterialDescr);
    tables["nudges"] = write_table(folder, "nudges", scene.view_nudges, kVec4Descr);
    tables["nodes"] = write_table(folder, "nodes", scene.cluster_tree.nodes, kNodeDescr);
    tables["shaded"] = write_table(folder, "shaded", scene.shaded_refinements, kShadedDescr);
    tables["shading_samples"] = write_table(folder, "shading_samples", scene.shading_samples, kSampleDescr);
    // What the sun pass reads (engine/scene/sun_table.h): the bounds its walk tests, the suns where
    // the scene's time placed them.
    tables["triangle_bounds"] = write_table(folder, "triangle_bounds", triangle_bounds(scene), kVec4Descr);
    tables["suns"] = write_table(folder, "suns", sun_table(scene, scene.time), kSunDescr);
    nlohmann::ordered_json meta;
    meta["tables"] = tables;
    meta["background"] = {scene.background.x, scene.background.y, scene.background.z};
    meta["time"] = scene.time;
    meta["radiance_tolerance"] = kRadianceTolerance;
    meta["material_ids"] = scene.material_ids;
    meta["instances"] = nlohmann::ordered_json::array();
    for (const FlatInstance& i : scene.instances)
      meta["instances"].push_back({{"name", i.name},
                                   {"first_point", i.first_point},
                                   {"point_count", i.point_count},
                                   {"first_level", i.first_level},
                                   {"level_count", i.level_count}});
    meta["cluster_tree"] = {{"roots", entries(scene.cluster_tree.roots)},
                            {"see_through_roots", scene.cluster_tree.see_through_roots}};
    // The walk's roots without the view hierarchy (walk_roots.h), as the GI path computes them.
    meta["instance_roots"] = nlohmann::ordered_json::object();
    using Named = std::pair<const char*, RootLevel>;
    for (const auto& [name, level] : {Named{"coarsest", RootLevel::Coarsest}, Named{"finest", RootLevel::Finest}}) {
      const WalkRoots roots = instance_roots(scene, level);
      meta["instance_roots"][name] = {{"ranges", entries(roots.ranges)}, {"see_through", roots.see_through}};
    }
    // The commit point: until this rename the folder holds the previous scene whole.
    io::write_file_atomically(folder / "flat.json", meta.dump(2) + "\n");
    std::set<std::string> keep;
    for (const auto& [name, file] : tables.items()) keep.insert(file.get<std::string>());
    remove_stale_tables(folder, keep);
  } catch (const std::exception& e) {
    throw SceneError(fmt::format("{}: writing the flattened scene failed: {}", folder.string(), e.what()));
  }
}

}  // namespace nusselt::scene
