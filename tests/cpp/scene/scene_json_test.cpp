// Scene files: strict reading with errors that name the file, the JSON pointer of the bad field
// and what was expected; exact writing; mesh-file references.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/scene/builtin_scenes.h"
#include "engine/scene/flatten.h"
#include "engine/scene/mesh_format.h"
#include "engine/scene/scene_json.h"
#include "tests/cpp/scene/scene_test_util.h"

namespace nusselt::scene {
namespace {

using ::testing::HasSubstr;

// A small valid scene; each error case edits one part of it.
const char* kValid = R"({
  "format": "nusselt-scene", "version": 1, "name": "small",
  "materials": [
    {"id": "white", "kind": "diffuse", "albedo": [0.5, 0.5, 0.5]},
    {"id": "lamp", "emission": [4, 4, 4], "albedo": [0, 0, 0]},
    {"id": "leaf", "kind": "card", "albedo": [0.2, 0.4, 0.1], "transmission": 0.3},
    {"id": "glass", "kind": "transparent", "albedo": [0.1, 0.1, 0.1], "emission": [0, 0, 0], "opacity": 0.2,
     "reflectance": [0.05, 0.05, 0.05], "ior": 1.5,
     "texture": {"type": "checker", "size": 0.5, "even": {"type": "constant", "colour": [1, 0.5, 1]},
                 "odd": {"type": "image", "file": "/textures/wood.png", "projection": "x", "scale": [2, 1]}}}
  ],
  "meshes": [
    {"name": "floor", "generator": "quad", "params": {"subdivisions": 2, "material": "white"}},
    {"name": "bulb", "generator": "sphere", "params": {"radius": 0.1, "material": "lamp"}}
  ],
  "nodes": [
    {"name": "floor", "mesh": "floor", "scale": [2, 1, 2]},
    {"name": "lamp_arm", "translation": [0, 2, 0], "children": [{"mesh": "bulb", "rotation": [0, 0.7071068, 0, 0.7071068]}]}
  ],
  "cameras": [{"name": "eye", "position": [0, 1, 3], "target": [0, 1, 0]}],
  "suns": [{"name": "sun", "direction": [0, 1, 0], "axis": [0, 0, 1], "period_s": 60}]
})";

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(SceneJson, ReadsTheValidScene) {
  const Scene s = parse_scene_json(kValid, "small.json");
  EXPECT_EQ(s.name, "small");
  ASSERT_EQ(s.materials.size(), 4u);
  EXPECT_EQ(s.materials[2].kind, MaterialKind::Card);
  EXPECT_FLOAT_EQ(s.materials[2].param, 0.3f);
  const Material& glass = s.materials[3];
  EXPECT_FLOAT_EQ(glass.ior, 1.5f);
  EXPECT_EQ(glass.reflectance, glm::vec3(0.05f));
  ASSERT_TRUE(glass.texture && glass.texture->kind == Texture::Kind::Checker);
  EXPECT_EQ(glass.texture->odd->file, "/textures/wood.png");
  EXPECT_EQ(glass.texture->odd->axis, 0);
  ASSERT_EQ(s.nodes.size(), 2u);
  ASSERT_EQ(s.nodes[1].children.size(), 1u);
  EXPECT_EQ(s.nodes[1].children[0].mesh, std::optional<std::size_t>(1));
  const FlatScene flat = flatten(s);
  ASSERT_EQ(flat.instances.size(), 3u);  // floor, bulb, sun
  // The floor's corners are scaled by 2 in x and z: the default quad spans [-0.5, 0.5].
  float widest = 0;
  for (std::uint32_t i = 0; i < flat.instances[0].point_count; ++i) widest = std::max(widest, std::abs(flat.points[i].position.x));
  EXPECT_FLOAT_EQ(widest, 1.0f);
  // The bulb hangs 2 m up; the sun is 10 km away along +y.
  EXPECT_NEAR(flat.points[flat.instances[1].first_point].position.y, 2.1f, 1e-6f);
  EXPECT_GT(flat.bounds.max.y, 9000.0f);
}

struct ErrorCase {
  const char* what;
  std::string text;
  std::string expected;  // substring of the message: the pointer and what was expected
};

class SceneJsonError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(SceneJsonError, NamesFileFieldAndExpectation) {
  const ErrorCase& c = GetParam();
  try {
    parse_scene_json(c.text, "small.json");
    FAIL() << "no error for: " << c.what;
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(), HasSubstr("small.json"));
    EXPECT_THAT(e.what(), HasSubstr(c.expected)) << c.what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneJsonError,
    ::testing::Values(
        ErrorCase{"invalid JSON", replaced(R"("name": "small",)", R"("name": "small",,)"), "small.json:2:"},
        ErrorCase{"number beyond double (found by the fuzzer)", replaced(R"("version": 1)", R"("version": 1E99999)"),
                  "not valid JSON: [json.exception.out_of_range.406] number overflow"},
        ErrorCase{"unknown top-level field", replaced(R"("name": "small")", R"("name": "small", "colour": 1)"),
                  "/colour: unknown field 'colour'"},
        ErrorCase{"wrong format", replaced("nusselt-scene", "other"), "/format: expected \"nusselt-scene\""},
        ErrorCase{"future version", replaced(R"("version": 1)", R"("version": 2)"), "/version: version 2 is not supported"},
        ErrorCase{"a key given twice", replaced(R"("radius": 0.1,)", R"("radius": 0.1, "radius": 5,)"),
                  "/meshes/1/params/radius: the key 'radius' is given twice in one object"},
        ErrorCase{"unknown material field", replaced(R"("kind": "diffuse", )", R"("kind": "diffuse", "shiny": true, )"),
                  "/materials/0/shiny: unknown field 'shiny'"},
        ErrorCase{"param of another kind", replaced(R"("kind": "diffuse", )", R"("kind": "diffuse", "opacity": 1, )"),
                  "/materials/0/opacity: unknown field 'opacity'"},
        ErrorCase{"albedo of 1", replaced("[0.5, 0.5, 0.5]", "[0.5, 1.0, 0.5]"),
                  "/materials/0: albedo must lie in [0, 1) per channel"},
        ErrorCase{"albedo not a vector", replaced("[0.5, 0.5, 0.5]", "0.5"),
                  "/materials/0/albedo: expected an array of 3 numbers, got a number"},
        ErrorCase{"unknown kind", replaced(R"("kind": "card")", R"("kind": "velvet")"),
                  "/materials/2/kind: unknown material kind 'velvet'"},
        ErrorCase{"transmission above 1", replaced(R"("transmission": 0.3)", R"("transmission": 1.5)"),
                  "/materials/2: transmission must lie in [0, 1]"},
        ErrorCase{"unknown texture type", replaced(R"("type": "constant")", R"("type": "marble")"),
                  "/materials/3/texture/even/type: unknown texture type 'marble'"},
        ErrorCase{"texture colour above 1", replaced("[1, 0.5, 1]", "[1, 1.5, 1]"),
                  "/materials/3/texture/even: texture colour must lie in [0, 1]"},
        ErrorCase{"image without scale pair", replaced("[2, 1]", "[2, 1, 3]"),
                  "/materials/3/texture/odd/scale: expected an array of 2 numbers"},
        ErrorCase{"ior of a diffuse material", replaced(R"("kind": "diffuse", )", R"("kind": "diffuse", "ior": 1.3, )"),
                  "/materials/0/ior: unknown field 'ior'"},
        ErrorCase{"albedo plus reflectance of 1", replaced("[0.05, 0.05, 0.05]", "[0.95, 0.05, 0.05]"),
                  "/materials/3: reflectance must be >= 0 and albedo + reflectance below 1"},
        ErrorCase{"duplicate material", replaced(R"("id": "lamp")", R"("id": "white")"),
                  "/materials/1: material id 'white' is defined twice"},
        ErrorCase{"missing mesh name", replaced(R"("name": "floor", "generator")", R"("generator")"),
                  "/meshes/0: missing field 'name'"},
        ErrorCase{"unknown generator", replaced(R"("generator": "quad")", R"("generator": "teapot")"),
                  "/meshes/0/generator: unknown generator 'teapot' (known: quad"},
        ErrorCase{"bad generator parameter", replaced(R"("subdivisions": 2)", R"("subdivisions": 2.5)"),
                  "/meshes/0/params/subdivisions: expected a whole number in [1, 1024], got 2.5"},
        ErrorCase{"unknown generator parameter", replaced(R"("subdivisions": 2)", R"("subdivisons": 2)"),
                  "/meshes/0/params/subdivisons: generator 'quad' has no parameter 'subdivisons'"},
        ErrorCase{"too many triangles", replaced(R"("radius": 0.1)", R"("radius": 0.1, "segments": 4096, "rings": 4096)"),
                  "/meshes/1/params: these parameters make"},
        ErrorCase{"undefined material", replaced(R"("material": "lamp")", R"("material": "steel")"),
                  "/meshes/1: the mesh uses material 'steel', which /materials does not define"},
        ErrorCase{"both generator and file", replaced(R"("generator": "sphere")", R"("generator": "sphere", "file": "x.numeta")"),
                  "/meshes/1: expected exactly one of 'generator' or 'file'"},
        ErrorCase{"missing mesh file", replaced(R"("generator": "sphere", "params": {"radius": 0.1, "material": "lamp"})",
                                                R"("file": "nowhere/bulb.numeta")"),
                  "/meshes/1/file: nowhere/bulb.numeta: cannot open for reading"},
        ErrorCase{"node names an unknown mesh", replaced(R"("mesh": "floor")", R"("mesh": "ceiling")"),
                  "/nodes/0/mesh: no mesh named 'ceiling' in /meshes"},
        ErrorCase{"zero scale", replaced("[2, 1, 2]", "[2, 0, 2]"), "/nodes/0/scale: expected a non-zero scale"},
        ErrorCase{"non-unit quaternion", replaced("[0, 0.7071068, 0, 0.7071068]", "[0, 1, 0, 1]"),
                  "/nodes/1/children/0/rotation: expected a unit quaternion"},
        ErrorCase{"child field typo", replaced(R"({"mesh": "bulb",)", R"({"mesh": "bulb", "childs": [],)"),
                  "/nodes/1/children/0/childs: unknown field 'childs'"},
        ErrorCase{"camera without distance", replaced(R"("target": [0, 1, 0])", R"("target": [0, 1, 3])"),
                  "/cameras/0/target: expected a target away from the position"},
        ErrorCase{"zero sun axis", replaced(R"("axis": [0, 0, 1])", R"("axis": [0, 0, 0])"),
                  "/suns/0/axis: expected a non-zero direction"},
        ErrorCase{"negative period", replaced(R"("period_s": 60)", R"("period_s": -60)"),
                  "/suns/0/period_s: expected a number in [0, "},
        ErrorCase{"string for a number", replaced(R"("period_s": 60)", R"("period_s": "60")"),
                  "/suns/0/period_s: expected a number, got a string"}),
    [](const ::testing::TestParamInfo<ErrorCase>& info) {
      std::string name;
      for (const char* p = info.param.what; *p; ++p) name += std::isalnum(static_cast<unsigned char>(*p)) ? *p : '_';
      return name;
    });

TEST(SceneJson, DeepNestingIsAnErrorNotACrash) {
  std::string nodes;
  for (int i = 0; i < 100; ++i) nodes += R"({"children": [)";
  nodes += "{}";
  for (int i = 0; i < 100; ++i) nodes += "]}";
  const std::string text = R"({"format": "nusselt-scene", "version": 1, "nodes": [)" + nodes + "]}";
  EXPECT_THAT([&] { parse_scene_json(text, "deep.json"); },
              ::testing::ThrowsMessage<SceneError>(HasSubstr("nodes nest deeper than 64 levels")));
}

TEST(SceneJson, WritesAndReadsBackExactly) {
  const Scene s = parse_scene_json(kValid, "small.json");
  const std::string text = scene_to_json(s);
  EXPECT_EQ(scene_to_json(parse_scene_json(text, "again.json")), text);
  // Floats are written in their shortest exact form, not as widened doubles.
  EXPECT_THAT(text, HasSubstr("0.7071068"));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("0.70710676908")));
}

TEST(SceneJson, MeshFilesAreFoundBesideTheSceneFile) {
  test::TempDir dir;
  Scene s = make_builtin_scene("coaxial_disk");
  write_mesh_set(*s.meshes[1].mesh, dir.path() / "emitter.numeta");
  s.meshes[1].origin = MeshFile{"emitter.numeta", {}};
  write_scene_json(s, dir.path() / "scene.json");
  const Scene loaded = read_scene_json(dir.path() / "scene.json");
  test::expect_same_flat_scene(flatten(s), flatten(loaded));
  // A scene file written over an existing one replaces it whole, with no temporary left over.
  write_scene_json(loaded, dir.path() / "scene.json");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 4);  // scene.json and the three files of the mesh set
}

TEST(SceneJson, AnExportedSceneLoadsFromWhereItWasWritten) {
  test::TempDir dir;
  Scene s = make_builtin_scene("coaxial_disk");
  std::filesystem::create_directories(dir.path() / "src" / "m");
  write_mesh_set(*s.meshes[1].mesh, dir.path() / "src" / "m" / "emitter.numeta");
  s.meshes[1].origin = MeshFile{"m/emitter.numeta", {}};
  write_scene_json(s, dir.path() / "src" / "scene.json");
  const Scene source = read_scene_json(dir.path() / "src" / "scene.json");
  // Written elsewhere, the mesh file is referred to from the new folder.
  export_scene(source, dir.path() / "dst" / "deeper" / "out.json", false);
  const Scene moved = read_scene_json(dir.path() / "dst" / "deeper" / "out.json");
  EXPECT_EQ(std::get<MeshFile>(moved.meshes[1].origin).path, "../../src/m/emitter.numeta");
  test::expect_same_flat_scene(flatten(s), flatten(moved));
  // Written beside the source, it reads as before; and so does text written for no folder.
  export_scene(source, dir.path() / "src" / "again.json", false);
  EXPECT_EQ(std::get<MeshFile>(read_scene_json(dir.path() / "src" / "again.json").meshes[1].origin).path,
            "m/emitter.numeta");
  EXPECT_NE(scene_to_json(source).find("\"file\": \"m/emitter.numeta\""), std::string::npos);
}

}  // namespace
}  // namespace nusselt::scene
