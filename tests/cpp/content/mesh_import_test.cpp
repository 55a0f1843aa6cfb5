// The importer on small real files of each format written by the test: geometry, winding,
// normals, colours and materials come through; bad files give clear errors; a scene file can
// refer to a mesh file; load_scene takes every kind of SCENE argument.
#include <unistd.h>

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "content/import/imported_mesh.h"
#include "content/import/mesh_import.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/flatten.h"
#include "engine/scene/mesh_format.h"
#include "engine/scene/scene_error.h"
#include "engine/scene/scene_json.h"
#include "tests/cpp/scene/scene_test_util.h"
#include "content/scene_loader.h"

namespace nusselt::content {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using scene::SceneError;

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Every triangle's geometric normal agrees with its points' normals.
void expect_consistent_winding(const scene::Mesh& m) {
  for (const scene::MeshTriangle& t : m.finest().triangles) {
    const glm::vec3 a = m.points.positions[t.v[0]], b = m.points.positions[t.v[1]], c = m.points.positions[t.v[2]];
    EXPECT_GT(glm::dot(glm::normalize(glm::cross(b - a, c - a)), m.points.normals[t.v[0]]), 0.99f);
  }
}

TEST(MeshImport, ObjWithTwoMaterialsSplitsPointsWhereTheyMeet) {
  test::TempDir dir;
  write(dir.path() / "two.mtl", "newmtl red\nKd 0.8 0.1 0.1\nnewmtl white\nKd 1.0 1.0 1.0\n");
  // Two quads side by side in the x-z plane facing +y, sharing the edge x = 1.
  write(dir.path() / "two.obj",
        "mtllib two.mtl\n"
        "v 0 0 0\nv 1 0 0\nv 1 0 -1\nv 0 0 -1\nv 2 0 0\nv 2 0 -1\n"
        "usemtl red\nf 1 2 3 4\nusemtl white\nf 2 5 6 3\n");
  const ImportResult r = import_mesh_file(dir.path() / "two.obj");
  const scene::Mesh& m = r.mesh;
  EXPECT_EQ(scene::validate(m), "");
  ASSERT_EQ(m.finest().triangles.size(), 4u);
  EXPECT_EQ(m.points.size(), 8u);  // 6 vertices, the 2 on the shared edge split by material
  ASSERT_EQ(m.materials.size(), 2u);
  for (const glm::vec3& n : m.points.normals) EXPECT_NEAR(n.y, 1.0f, 1e-6f);
  expect_consistent_winding(m);
  // Kd 1.0 is clamped below 1, with a warning.
  bool clamped = false;
  for (const scene::Material& mat : m.materials) clamped |= mat.albedo.x == 0.99f;
  EXPECT_TRUE(clamped);
  EXPECT_THAT(r.warnings, ::testing::Contains(HasSubstr("clamped to [0, 0.99]")));
}

TEST(MeshImport, PlyVertexColoursAreLinearized) {
  test::TempDir dir;
  write(dir.path() / "tri.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n"
        "0 0 0 255 128 0\n1 0 0 255 128 0\n0 1 0 255 128 0\n3 0 1 2\n");
  const scene::Mesh m = import_mesh_file(dir.path() / "tri.ply").mesh;
  ASSERT_EQ(m.points.size(), 3u);
  EXPECT_NEAR(m.points.colours[0].x, 1.0f, 1e-6f);
  EXPECT_NEAR(m.points.colours[0].y, srgb_to_linear(128 / 255.0f), 1e-6f);  // about 0.216
  EXPECT_NEAR(m.points.normals[0].z, 1.0f, 1e-6f);
}

// Headers that rply, Blender and MeshLab read and OpenMesh alone does not: blank lines, tabs and
// runs of spaces around the words, CRLF line ends, in text and binary files.
TEST(MeshImport, PlyHeadersAreReadAsOtherReadersReadThem) {
  test::TempDir dir;
  write(dir.path() / "loose.ply",
        "ply  \r\nformat   ascii 1.0\r\n\r\ncomment exported by hand\r\nelement vertex 3\r\nproperty\tfloat x\r\n"
        "property float  y\r\nproperty float z \r\n\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
        "end_header   \r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n");
  EXPECT_EQ(import_mesh_file(dir.path() / "loose.ply").mesh.finest().triangles.size(), 1u);
  std::string binary = "ply\r\nformat binary_little_endian 1.0\r\n\r\nelement vertex 3\r\nproperty float x\r\n"
                       "property float y\r\nproperty float z\r\nelement face 1\r\n"
                       "property list uchar int vertex_indices\r\nend_header\n";
  const float corners[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  binary.append(reinterpret_cast<const char*>(corners), sizeof corners);
  const std::uint8_t n = 3;
  const std::int32_t face[3] = {0, 1, 2};
  binary.append(reinterpret_cast<const char*>(&n), 1).append(reinterpret_cast<const char*>(face), sizeof face);
  write(dir.path() / "loose_binary.ply", binary);
  const scene::Mesh m = import_mesh_file(dir.path() / "loose_binary.ply").mesh;
  ASSERT_EQ(m.finest().triangles.size(), 1u);
  EXPECT_EQ(m.bounds().max, glm::vec3(1, 1, 0));
  // The normalized copy OpenMesh read is gone.
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    EXPECT_EQ(e.path().filename().string().rfind(fmt::format("nusselt-ply-{}-", ::getpid()), 0), std::string::npos);
}

TEST(MeshImport, StlAndOffAreRead) {
  test::TempDir dir;
  write(dir.path() / "t.stl",
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  write(dir.path() / "t.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  EXPECT_EQ(import_mesh_file(dir.path() / "t.stl").mesh.finest().triangles.size(), 1u);
  const scene::Mesh off = import_mesh_file(dir.path() / "t.off").mesh;
  EXPECT_EQ(off.finest().triangles.size(), 2u);  // the quad, triangulated
  expect_consistent_winding(off);
}

TEST(MeshImport, ScaleAndDegenerateTriangles) {
  test::TempDir dir;
  write(dir.path() / "d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n");  // the second is flat
  ImportOptions options;
  options.metres_per_unit = 0.01f;  // centimetres
  const ImportResult r = import_mesh_file(dir.path() / "d.obj", options);
  EXPECT_EQ(r.mesh.finest().triangles.size(), 1u);
  EXPECT_EQ(r.mesh.points.size(), 3u);  // the unused vertex is gone
  EXPECT_FLOAT_EQ(r.mesh.bounds().max.x, 0.01f);
  EXPECT_THAT(r.warnings, ::testing::Contains(HasSubstr("1 degenerate triangles")));
}

// A glTF file with an embedded buffer: one triangle (3 float positions + 3 u16 indices, padded),
// under a node that mirrors and moves it, with an emissive material.
std::string gltf_text(std::size_t accessor_count = 3) {
  // Positions (0,0,0) (1,0,0) (0,1,0), indices 0 1 2: 36 + 6 bytes, padded to 44.
  const std::string base64 =
      "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA=";
  return R"({"asset": {"version": "2.0"},
  "buffers": [{"byteLength": 44, "uri": "data:application/octet-stream;base64,)" + base64 + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": )" + std::to_string(accessor_count) + R"(, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
  "materials": [{"name": "lamp", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1]},
                 "emissiveFactor": [1, 0.5, 0.25], "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
  "nodes": [{"children": [1], "translation": [0, 0, 5]}, {"mesh": 0, "scale": [-2, 2, 2]}],
  "scenes": [{"nodes": [0]}], "scene": 0})";
}

TEST(MeshImport, GltfNodesMaterialsAndMirroring) {
  test::TempDir dir;
  write(dir.path() / "lamp.gltf", gltf_text());
  const scene::Mesh m = import_mesh_file(dir.path() / "lamp.gltf").mesh;
  ASSERT_EQ(m.finest().triangles.size(), 1u);
  const scene::Bounds b = m.bounds();
  EXPECT_FLOAT_EQ(b.min.x, -2.0f);  // mirrored and scaled by 2
  EXPECT_FLOAT_EQ(b.max.y, 2.0f);
  EXPECT_FLOAT_EQ(b.min.z, 5.0f);  // the parent's translation
  // Mirroring flips the winding back so that the face and its computed normals agree.
  expect_consistent_winding(m);
  const scene::Material& lamp = m.materials[m.finest().triangles[0].material];
  EXPECT_EQ(lamp.id, "lamp");
  EXPECT_EQ(lamp.emission, glm::vec3(4.0f, 2.0f, 1.0f));
  EXPECT_EQ(lamp.albedo, glm::vec3(0.5f));
}

// A quad of four positions drawn twice, as a triangle strip (indices 0 1 2 3) and as a fan
// (0 1 3 2), each under its own node; `nodes` replaces the node list when given.
std::string gltf_strip_and_fan(const std::string& nodes = {}) {
  const std::string base64 = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAACAPwAAgD8AAAAAAAABAAIAAwAAAAEAAwACAA==";
  return R"({"asset": {"version": "2.0"},
  "buffers": [{"byteLength": 64, "uri": "data:application/octet-stream;base64,)" + base64 + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 8},
                  {"buffer": 0, "byteOffset": 56, "byteLength": 8}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
    {"bufferView": 1, "componentType": 5123, "count": 4, "type": "SCALAR"},
    {"bufferView": 2, "componentType": 5123, "count": 4, "type": "SCALAR"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 5},
                             {"attributes": {"POSITION": 0}, "mode": 0}]},
             {"primitives": [{"attributes": {"POSITION": 0}, "indices": 2, "mode": 6}]}],
  "nodes": )" + (nodes.empty() ? std::string(R"([{"mesh": 0}, {"mesh": 1, "translation": [0, 0, 1]}])") : nodes) +
         R"(})";
}

TEST(MeshImport, GltfTriangleStripsAndFansAreTriangulatedWithTheirWinding) {
  test::TempDir dir;
  write(dir.path() / "quads.gltf", gltf_strip_and_fan());
  const ImportResult r = import_mesh_file(dir.path() / "quads.gltf");
  const scene::Mesh& m = r.mesh;
  ASSERT_EQ(m.finest().triangles.size(), 4u);  // two per quad
  double area = 0.0;
  for (const scene::MeshTriangle& t : m.finest().triangles) {
    const glm::vec3 a = m.points.positions[t.v[0]], b = m.points.positions[t.v[1]], c = m.points.positions[t.v[2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    EXPECT_GT(n.z, 0.0f);  // every triangle faces +z, as the strip's and the fan's first one does
    area += 0.5 * glm::length(n);
  }
  EXPECT_DOUBLE_EQ(area, 2.0);  // both unit quads covered once
  // The points primitive is left out with a warning that names what it is.
  EXPECT_THAT(r.warnings, ::testing::Contains(HasSubstr("a primitive of points (mode 0, no triangles) was skipped")));
}

TEST(MeshImport, GltfNodeCyclesAndDeepNestingAreClearErrors) {
  test::TempDir dir;
  write(dir.path() / "cycle.gltf", gltf_strip_and_fan(R"([{"mesh": 0, "children": [1]}, {"children": [0]}])"));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "cycle.gltf"); },
              ThrowsMessage<SceneError>(HasSubstr("node 0: it is its own descendant (the node graph has a cycle)")));
  std::string chain = "[";
  for (int i = 0; i < 5000; ++i) chain += (i ? ", " : "") + std::string(R"({"children": [)") + std::to_string(i + 1) + "]}";
  chain += R"(, {"mesh": 0}])";
  write(dir.path() / "deep.gltf", gltf_strip_and_fan(chain));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "deep.gltf"); },
              ThrowsMessage<SceneError>(HasSubstr("nodes nested more than 256 deep")));
}

// What the importer does not read is refused with its name: glTF 1.0 (text and binary), Draco
// compression and other required extensions, and files whose primitives hold no triangles.
TEST(MeshImport, UnsupportedGltfFeaturesAreRefusedByName) {
  test::TempDir dir;
  std::string quads = gltf_strip_and_fan();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = quads;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  write(dir.path() / "v1.gltf", with(R"("version": "2.0")", R"("version": "1.0")"));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "v1.gltf"); },
              ThrowsMessage<SceneError>(HasSubstr("v1.gltf: glTF 1.0 (asset.version), which the importer does not read")));
  std::string glb = "glTF";
  const std::uint32_t header[4] = {1u, 40u, 20u, 0u};  // version 1, length, content length, format
  glb.append(reinterpret_cast<const char*>(header), sizeof header);
  glb += R"({"asset": {"version": "1.0"}})";
  write(dir.path() / "v1.glb", glb);
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "v1.glb"); },
              ThrowsMessage<SceneError>(HasSubstr("v1.glb: a glTF 1.0 binary (GLB version 1)")));
  write(dir.path() / "draco.gltf",
        with(R"("asset")", R"("extensionsUsed": ["KHR_draco_mesh_compression"], "extensionsRequired": ["KHR_draco_mesh_compression"], "asset")"));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "draco.gltf"); },
              ThrowsMessage<SceneError>(HasSubstr("draco.gltf: Draco-compressed meshes (KHR_draco_mesh_compression)")));
  write(dir.path() / "ext.gltf", with(R"("asset")", R"("extensionsRequired": ["EXT_meshopt_compression"], "asset")"));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "ext.gltf"); },
              ThrowsMessage<SceneError>(HasSubstr("requires the glTF extension(s) EXT_meshopt_compression")));
  write(dir.path() / "points.gltf", gltf_strip_and_fan(R"([{"children": [1]}, {"mesh": 0}])").replace(
                                        quads.find(R"("mode": 5)"), 9, R"("mode": 1)"));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "points.gltf"); },
              ThrowsMessage<SceneError>(HasSubstr("no triangles: its primitives are lines and points only")));
}

TEST(MeshImport, ExtensionsAreReadInAnyCase) {
  test::TempDir dir;
  write(dir.path() / "T.STL",
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  write(dir.path() / "Q.Off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  write(dir.path() / "QUADS.GLTF", gltf_strip_and_fan());
  EXPECT_TRUE(is_importable(dir.path() / "T.STL"));
  EXPECT_EQ(import_mesh_file(dir.path() / "T.STL").mesh.finest().triangles.size(), 1u);
  EXPECT_EQ(import_mesh_file(dir.path() / "Q.Off").mesh.finest().triangles.size(), 2u);
  EXPECT_EQ(import_mesh_file(dir.path() / "QUADS.GLTF").mesh.finest().triangles.size(), 4u);
  EXPECT_EQ(mesh_file_format(dir.path() / "x.GlB"), MeshFileFormat::Glb);
  EXPECT_EQ(mesh_file_format(dir.path() / "x.stl.bak"), MeshFileFormat::None);
}

TEST(MeshImport, GltfAccessorBeyondItsBufferIsAClearError) {
  test::TempDir dir;
  write(dir.path() / "bad.gltf", gltf_text(100));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "bad.gltf"); },
              ThrowsMessage<SceneError>(HasSubstr("accessor 0 (POSITION): elements beyond the buffer view")));
}

TEST(MeshImport, BadFilesAreClearErrors) {
  test::TempDir dir;
  write(dir.path() / "junk.ply", "this is not a ply file\n");
  write(dir.path() / "junk.gltf", "{ not json");
  write(dir.path() / "empty.obj", "# nothing\n");
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "junk.ply"); }, ThrowsMessage<SceneError>(HasSubstr("junk.ply:1: not a well-formed PLY header")));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "junk.gltf"); }, ThrowsMessage<SceneError>(HasSubstr("not a readable glTF 2.0 file")));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "empty.obj"); }, ThrowsMessage<SceneError>(HasSubstr("empty.obj: an empty mesh (no vertices, no faces)")));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "missing.obj"); }, ThrowsMessage<SceneError>(HasSubstr("missing.obj: no such file")));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "model.fbx"); }, ThrowsMessage<SceneError>(HasSubstr("not a mesh format")));
}

TEST(SceneLoader, TakesEveryKindOfSceneArgument) {
  test::TempDir dir;
  const scene::Scene cornell = load_scene("cornell");
  EXPECT_EQ(cornell.name, "cornell");
  scene::write_mesh_set(*cornell.meshes[0].mesh, dir.path() / "floor.numeta");
  EXPECT_EQ(scene::flatten(load_scene((dir.path() / "floor.numeta").string())).points.size(),
            cornell.meshes[0].mesh->points.size());
  write(dir.path() / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(scene::flatten(load_scene((dir.path() / "tri.obj").string())).triangles.size(), 1u);
  // A scene file that refers to the OBJ file beside it, and overrides its default material.
  write(dir.path() / "scene.json", R"({"format": "nusselt-scene", "version": 1,
    "materials": [{"id": "default", "albedo": [0.25, 0.25, 0.25]}],
    "meshes": [{"name": "tri", "file": "tri.obj"}], "nodes": [{"mesh": "tri", "translation": [0, 3, 0]}]})");
  const scene::FlatScene flat = scene::flatten(load_scene((dir.path() / "scene.json").string()));
  EXPECT_EQ(flat.materials.at(flat.points[0].material).albedo, glm::vec3(0.25f));
  EXPECT_FLOAT_EQ(flat.bounds.min.y, 3.0f);
  EXPECT_THAT([] { load_scene("missing.json"); }, ThrowsMessage<SceneError>(HasSubstr("cannot open")));
  EXPECT_THAT([] { load_scene("cornel"); }, ThrowsMessage<SceneError>(HasSubstr("no built-in scene named 'cornel'")));
  EXPECT_THAT([] { load_scene("notes.txt"); }, ThrowsMessage<SceneError>(HasSubstr("not a scene")));
}

// Inputs the import fuzzer (tests/fuzz/fuzz_mesh_import.cpp) found to crash or exhaust memory
// inside OpenMesh, now refused before OpenMesh reads them.
const std::string kPlyTriangleHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
    "property list uchar int vertex_indices\nend_header\n";

TEST(MeshImport, FilesThatBrokeOpenMeshAreClearErrors) {
  test::TempDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {"header.ply", "ply\nformat ascii 1.0\nelementent face 0\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"},
      {"counts.off", std::string("OFF\x01\xcb\xe0\n4 2 0\n", 14)},
      {"huge_counts.off", "OFF\n400000000 2 0\n0 0 0\n"},
      {"huge_face.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n333333333333 0 2 3\n"},
      {"short.stl", std::string(90, '\x07')},
      {"short_body.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nend_header\n"},
      {"huge_list.ply", kPlyTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"},
      {"ends_in_list.ply", kPlyTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n"},
      // "1-2": OpenMesh read 1, then -2 as the next face's vertex count (an out-of-memory).
      {"split_number.ply", kPlyTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1-2\n"},
      {"no_face_list.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty uchar red\nend_header\n0 0 0\n1 0 0\n0 1 0\n9\n"},
      // Words after the format's version (here after a vertical tab): OpenMesh looped forever.
      {"format_words.ply", std::string("ply\nformat binary_little_endian 1.0\x0b" "element vers\nend_header\n") +
                               std::string(16, '\0')},
  };
  for (const auto& [name, text] : cases) {
    write(dir.path() / name, text);
    EXPECT_THROW(import_mesh_file(dir.path() / name), SceneError) << name;
  }
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "header.ply"); },
              ThrowsMessage<SceneError>(HasSubstr("header.ply:4: not a well-formed PLY header: a property before any "
                                                  "element; PLY header line 3: 'elementent face 0' has no keyword: read "
                                                  "as a comment")));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "format_words.ply"); },
              ThrowsMessage<SceneError>(HasSubstr("format_words.ply:2: not a well-formed PLY header: expected 'format")));
  // OpenMesh trusts a PLY body's list counts and a face element's layout: both are checked first.
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "huge_list.ply"); },
              ThrowsMessage<SceneError>(HasSubstr("element 'face' record 0: list count '4000000000' is not a whole "
                                                  "number in [0, 1024]")));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "split_number.ply"); },
              ThrowsMessage<SceneError>(HasSubstr("element 'face' record 0: '1-2' is not a whole number (vertex_indices)")));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "ends_in_list.ply"); },
              ThrowsMessage<SceneError>(HasSubstr("element 'face' record 0: the file ends inside its list")));
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "no_face_list.ply"); },
              ThrowsMessage<SceneError>(HasSubstr("the face element needs a list property vertex_indices")));
  // A face colour before the vertex list (OpenMesh set it through a face it had not added: a heap
  // overflow; it reads no face from such a layout) is refused by name.
  write(dir.path() / "colour_first.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
        "property uchar red\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n200 3 0 1 2\n");
  EXPECT_THAT([&] { import_mesh_file(dir.path() / "colour_first.ply"); },
              ThrowsMessage<SceneError>(HasSubstr("the face element's property 'red' comes before its vertex list")));
}

}  // namespace
}  // namespace nusselt::content
