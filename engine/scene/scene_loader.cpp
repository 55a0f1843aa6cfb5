// Loading a SCENE argument; exporting scenes to files.
#include "scene/scene_loader.h"

#include <fmt/format.h>

#include "scene/builtin_scenes.h"
#include "scene/mesh_format.h"
#include "scene/scene_error.h"
#include "scene/scene_json.h"

namespace nusselt::scene {

Scene load_scene(const std::string& spec) {
  const std::filesystem::path path(spec);
  const std::string ext = path.extension().string();
  if (ext == ".json") return read_scene_json(path);
  if (ext == kMetaExtension) {
    Scene s;
    s.name = path.stem().string();
    auto mesh = std::make_shared<Mesh>(read_mesh_set(path));
    s.meshes.push_back(SceneMesh{mesh->name.empty() ? s.name : mesh->name, MeshFile{spec}, mesh});
    s.add_instance(0);
    return s;
  }
  if (ext == ".obj" || ext == ".ply" || ext == ".gltf" || ext == ".glb" || ext == ".stl" || ext == ".off")
    throw SceneError(fmt::format("{}: meshes in {} format are read by the content import tool; import it into a "
                                 "mesh set first", spec, ext));
  if (!ext.empty() || std::filesystem::exists(path))
    throw SceneError(fmt::format("{}: not a scene (expected a built-in scene name, a .json scene file or a {} mesh set)",
                                 spec, kMetaExtension));
  return make_builtin_scene(spec);
}

void export_scene(const Scene& scene, const std::filesystem::path& json_path, bool mesh_sets) {
  Scene out = scene;
  if (mesh_sets) {
    const std::string folder_name = json_path.stem().string() + "_meshes";
    const std::filesystem::path folder = json_path.parent_path() / folder_name;
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw SceneError(fmt::format("{}: cannot create the folder: {}", folder.string(), ec.message()));
    for (SceneMesh& m : out.meshes) {
      std::string stem;
      for (char c : m.name) stem += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
      const std::string file = stem + std::string(kMetaExtension);
      try {
        write_mesh_set(*m.mesh, folder / file);
      } catch (const std::exception& e) {
        throw SceneError(fmt::format("writing mesh '{}': {}", m.name, e.what()));
      }
      m.origin = MeshFile{folder_name + "/" + file};
    }
  }
  write_scene_json(out, json_path);
}

}  // namespace nusselt::scene
