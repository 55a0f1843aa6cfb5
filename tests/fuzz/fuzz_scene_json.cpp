// libFuzzer target: the scene-file reader on arbitrary text. Any input must either parse or
// throw SceneError; a crash, a sanitizer report, a hang or another exception is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/scene/scene_error.h"
#include "engine/scene/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nusselt::scene::SceneReadOptions options;
  options.allow_mesh_files = false;          // text alone: no file system access
  options.max_generated_triangles = 20000;  // keep each input fast
  try {
    nusselt::scene::parse_scene_json(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json", options);
  } catch (const nusselt::scene::SceneError&) {
  }
  return 0;
}
