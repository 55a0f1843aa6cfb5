// libFuzzer target: the content import tool's readers for OBJ (tinyobjloader, plus our finite
// check), glTF and GLB (tinygltf, plus our version and extension checks), OFF, STL and PLY
// (OpenMesh, behind our checks of the OFF body, the STL size and the PLY header and body), and
// the importer's checks on what they return. The first byte picks the format; the rest is written
// to a file of that extension (the readers take paths). Any outcome but a valid mesh or a
// SceneError is a bug; sanitizers catch the rest.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "content/import/mesh_import.h"
#include "engine/scene/scene_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* kExtensions[] = {".obj", ".gltf", ".glb", ".off", ".stl", ".ply"};
  const std::string ext = kExtensions[data[0] % 6];
  static const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                           ("nusselt-fuzz-import-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / ("input" + ext);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  try {
    const nusselt::content::ImportResult r = nusselt::content::import_mesh_file(file);
    if (!nusselt::scene::validate(r.mesh).empty()) __builtin_trap();  // the importer promised a valid mesh
  } catch (const nusselt::scene::SceneError&) {
  }
  return 0;
}
