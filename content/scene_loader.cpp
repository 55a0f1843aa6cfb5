// Loading a SCENE argument, with the importer wired into scene files.
#include "content/scene_loader.h"

#include <filesystem>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "content/import/mesh_import.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/mesh_format.h"
#include "engine/scene/scene_error.h"
#include "engine/scene/scene_json.h"

namespace nusselt::content {
namespace {

scene::Mesh import_logging_warnings(const std::filesystem::path& file) {
  ImportResult result = import_mesh_file(file);
  for (const std::string& w : result.warnings) spdlog::warn("{}: {}", file.string(), w);
  return std::move(result.mesh);
}

scene::Scene single_mesh_scene(const std::filesystem::path& file, scene::Mesh mesh) {
  scene::Scene s;
  s.name = file.stem().string();
  const std::string name = mesh.name.empty() ? s.name : mesh.name;
  s.meshes.push_back(scene::SceneMesh{name, scene::MeshFile{file.string(), std::filesystem::absolute(file).lexically_normal().string()}, std::make_shared<scene::Mesh>(std::move(mesh))});
  s.add_instance(0);
  return s;
}

}  // namespace

scene::Scene load_scene(const std::string& spec) {
  const std::filesystem::path path(spec);
  const std::string ext = path.extension().string();
  if (ext == ".json") {
    scene::SceneReadOptions options;
    options.import_mesh = import_logging_warnings;
    return scene::read_scene_json(path, options);
  }
  if (ext == scene::kMetaExtension) return single_mesh_scene(path, scene::read_mesh_set(path));
  if (is_importable(path)) return single_mesh_scene(path, import_logging_warnings(path));
  if (!ext.empty() || std::filesystem::exists(path))
    throw scene::SceneError(fmt::format("{}: not a scene (expected a built-in scene name, a .json scene file, a {} "
                                        "mesh set or an OBJ, PLY, STL, OFF or glTF mesh)",
                                        spec, scene::kMetaExtension));
  return scene::make_builtin_scene(spec);
}

}  // namespace nusselt::content
