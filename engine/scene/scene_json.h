// Scene files: the scene graph as JSON (nlohmann/json). The format is documented field by field
// in engine/scene/scene-format.md. Reading is strict: every error names the file, the JSON pointer of
// the bad field (RFC 6901, e.g. /nodes/2/scale) and what was expected; unknown fields are errors.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "engine/scene/scene.h"

namespace nusselt::scene {

inline constexpr std::string_view kSceneFormat = "nusselt-scene";
inline constexpr int kSceneFormatVersion = 1;

struct SceneReadOptions {
  // Folder that relative mesh-file paths start from (the scene file's folder when reading a
  // file); empty: the working directory.
  std::filesystem::path base_dir;
  // Mesh-file references are read only if allowed (the fuzzer reads text alone).
  bool allow_mesh_files = true;
  // Reads a referenced mesh file that is not a binary mesh set (OBJ, PLY, glTF, ...); supplied
  // by the content import tool (content/scene_loader.h). Without it such a reference is an error.
  std::function<Mesh(const std::filesystem::path&)> import_mesh;
  // Most triangles any one generator call may make.
  std::size_t max_generated_triangles = std::size_t(1) << 24;
};

// Parses scene JSON text; `label` names it in messages. Throws SceneError.
Scene parse_scene_json(std::string_view text, const std::string& label, const SceneReadOptions& options = {});
// Reads a scene file (relative mesh files are found beside it, options.base_dir is ignored).
// Throws SceneError.
Scene read_scene_json(const std::filesystem::path& file, SceneReadOptions options = {});

// A texture as compact JSON text and back, as scene files write it (the binary mesh format stores
// textures this way). Throws SceneError.
std::string texture_to_json_text(const Texture& texture);
std::shared_ptr<const Texture> parse_texture_json_text(std::string_view text, const std::string& label);

// The scene as JSON text (2-space indent). Meshes are written as their origin (generator call
// or mesh file), never as triangles; numbers round-trip exactly. Given the folder the text is for,
// mesh files whose absolute path is known are referred to relative to it (so that the file loads
// from there); without, as they were read.
std::string scene_to_json(const Scene& scene, const std::filesystem::path& folder = {});
// Writes scene_to_json atomically (io/atomic_file.h). Throws SceneError.
void write_scene_json(const Scene& scene, const std::filesystem::path& file);

// Writes `scene` as the scene file `json_path`. With `mesh_sets`, every mesh is also written as
// a binary mesh set into the folder "<stem>_meshes" beside it and the file refers to those;
// otherwise meshes are written as their origin. Throws SceneError.
void export_scene(const Scene& scene, const std::filesystem::path& json_path, bool mesh_sets);

}  // namespace nusselt::scene
