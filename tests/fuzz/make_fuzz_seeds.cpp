// Writes the fuzzers' seed corpus into DIR/{scene_json,mesh_meta,mesh_points,mesh_lod}: every
// built-in scene's JSON and the three files of a few small mesh sets, so that the seeds always
// follow the current formats.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "engine/scene/builtin_scenes.h"
#include "engine/scene/mesh_format.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_json.h"

namespace {
void write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A binary STL of one triangle: 80 header bytes, the count, and one 50-byte record.
std::string binary_stl() {
  std::string out(80, ' ');
  const std::uint32_t count = 1;
  out.append(reinterpret_cast<const char*>(&count), 4);
  const float record[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  out.append(reinterpret_cast<const char*>(record), sizeof record);
  out.append(2, '\0');  // attribute byte count
  return out;
}

// A binary little-endian PLY of one triangle, with a list count of type uchar.
std::string binary_ply() {
  std::string out = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float corners[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  out.append(reinterpret_cast<const char*>(corners), sizeof corners);
  const char n = 3;
  const std::int32_t face[3] = {0, 1, 2};
  out.append(&n, 1).append(reinterpret_cast<const char*>(face), sizeof face);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace nusselt::scene;
  if (argc != 2) {
    std::cerr << "usage: make_fuzz_seeds DIR\n";
    return 2;
  }
  const std::filesystem::path dir(argv[1]);
  for (const char* kind : {"scene_json", "mesh_meta", "mesh_points", "mesh_lod", "mesh_import"})
    std::filesystem::create_directories(dir / kind);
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
  // Mesh files, one per fuzzed format; the first byte picks it (fuzz_mesh_import.cpp: 0 OBJ, 1 glTF,
  // 3 OFF, 4 STL, 5 PLY).
  const std::pair<char, std::string> files[] = {
      {0, "mtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nusemtl a\nf 1//1 2//1 3//1\n"
          "usemtl b\nf 1 3 4\nf 1 2 3 4\n"},
      {1, R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "scale": [1, 1, -1]}],
             "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
             "materials": [{"emissiveFactor": [1, 1, 1]}],
             "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
             "bufferViews": [{"buffer": 0, "byteLength": 36}],
             "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}]})"},
      {3, "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n4 0 1 2 3\n"},
      {4, "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n"},
      {4, binary_stl()},
      {5, "ply\nformat ascii 1.0\ncomment seed\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
          "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 2\n"
          "property list uchar int vertex_indices\nend_header\n0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n"
          "0 1 0 9 9 9\n3 0 1 2\n4 0 1 2 3\n"},
      {5, binary_ply()},
  };
  int n = 0;
  for (const auto& [format, text] : files) write(dir / "mesh_import" / ("seed" + std::to_string(n++)), std::string(1, format) + text);
  return 0;
}
