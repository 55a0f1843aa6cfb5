// Writes the fuzzers' seed corpus into DIR/{scene_json,mesh_meta,mesh_points,mesh_lod}: every
// built-in scene's JSON and the three files of a few small mesh sets, so that the seeds always
// follow the current formats.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "scene/builtin_scenes.h"
#include "scene/mesh_format.h"
#include "scene/procedural.h"
#include "scene/scene_json.h"

namespace {
void write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace nusselt::scene;
  if (argc != 2) {
    std::cerr << "usage: make_fuzz_seeds DIR\n";
    return 2;
  }
  const std::filesystem::path dir(argv[1]);
  for (const char* kind : {"scene_json", "mesh_meta", "mesh_points", "mesh_lod"}) std::filesystem::create_directories(dir / kind);
  for (const BuiltinScene& b : builtin_scenes())
    write(dir / "scene_json" / (std::string(b.name) + ".json"), scene_to_json(b.make()));
  const std::pair<const char*, ParamSet> meshes[] = {
      {"quad", ParamSet{{"material", std::string("m")}}},
      {"sphere", ParamSet{{"segments", 6.0}, {"rings", 3.0}, {"material", std::string("m")}}},
      {"heightfield", ParamSet{{"base_cells", 1.0}, {"levels", 3.0}, {"material", std::string("m")}}},
  };
  for (const auto& [generator, params] : meshes) {
    Mesh mesh = generate(generator, params);
    mesh.name = generator;
    const MeshSetBytes bytes = encode_mesh_set(mesh, generator);
    write(dir / "mesh_meta" / (std::string(generator) + ".numeta"), bytes.meta);
    write(dir / "mesh_points" / (std::string(generator) + ".nupoints"), bytes.points);
    write(dir / "mesh_lod" / (std::string(generator) + ".nulod"), bytes.lod);
  }
  return 0;
}
