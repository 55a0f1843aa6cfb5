// Strict reading (strict_json.h) and exact writing of scene files.
#include "engine/scene/scene_json.h"

#include <cctype>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "engine/io/atomic_file.h"
#include "engine/scene/mesh_format.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_error.h"
#include "engine/scene/strict_json.h"

namespace nusselt::scene {
namespace {

// Ordered objects: generator parameters keep the order they were written in, so that a scene
// read and written back is the same text.
using strict_json::json;
using strict_json::Located;
using strict_json::ObjectReader;
using strict_json::escape_pointer_token;
using strict_json::type_of;

constexpr std::size_t kMaxSceneFileBytes = std::size_t(64) << 20;
constexpr int kMaxNodeDepth = 64;

// ---- Reading --------------------------------------------------------------------------------
std::shared_ptr<const Texture> read_texture(const Located& where, const std::filesystem::path& base_dir, int depth) {
  if (depth > 16) where.fail("textures nest more than 16 deep");
  ObjectReader r(where);
  auto t = std::make_shared<Texture>();
  const std::string type = r.string("type");
  if (type == "constant") {
    t->kind = Texture::Kind::Constant;
    t->colour = r.vec3("colour", t->colour);
  } else if (type == "checker") {
    t->kind = Texture::Kind::Checker;
    t->size = float(r.number("size", 1.0, 1e-9, 3.4e38));
    t->even = read_texture(r.field("even"), base_dir, depth + 1);
    t->odd = read_texture(r.field("odd"), base_dir, depth + 1);
  } else if (type == "image") {
    t->kind = Texture::Kind::Image;
    std::filesystem::path file(r.string("file"));
    if (file.empty()) r.field("file").fail("expected a file name");
    // Relative to the scene file's folder, kept absolute so the scene reads the same from anywhere.
    if (file.is_relative() && !base_dir.empty()) file = std::filesystem::absolute(base_dir / file).lexically_normal();
    t->file = file.string();
    const std::string axis = r.string("projection", "y");
    if (axis != "x" && axis != "y" && axis != "z") r.field("projection").fail("expected \"x\", \"y\" or \"z\"");
    t->axis = axis[0] - 'x';
    if (r.has("scale")) {
      Located f = r.field("scale");
      if (!f.value.is_array() || f.value.size() != 2) f.fail("expected an array of 2 numbers");
      t->scale = glm::vec2(float(ObjectReader::as_number(f.at(0), 1e-9, 3.4e38)),
                           float(ObjectReader::as_number(f.at(1), 1e-9, 3.4e38)));
    }
  } else {
    r.field("type").fail(fmt::format("unknown texture type '{}' (constant, checker, image)", type));
  }
  r.finish();
  if (std::string why = validate(*t); !why.empty()) where.fail(why);
  return t;
}

Material read_material(const Located& where, const std::filesystem::path& base_dir) {
  ObjectReader r(where);
  Material m;
  m.id = r.string("id");
  if (m.id.empty()) r.field("id").fail("expected a non-empty id");
  const std::string kind = r.string("kind", "diffuse");
  const auto parsed = kind_from_name(kind);
  if (!parsed) r.field("kind").fail(fmt::format("unknown material kind '{}' (diffuse, card, transparent, cloud, atmosphere)", kind));
  m.kind = *parsed;
  const std::string albedo_key(albedo_name(m.kind)), param_key(param_name(m.kind));
  m.albedo = r.vec3(albedo_key, m.albedo);
  m.emission = r.vec3("emission", m.emission);
  if (!param_key.empty()) m.param = float(r.number(param_key, m.kind == MaterialKind::Transparent ? 1.0 : 0.0, 0.0, 3.4e38));
  m.reflectance = r.vec3("reflectance", m.reflectance);
  if (m.kind == MaterialKind::Transparent) m.ior = float(r.number("ior", 1.0, 1.0, 10.0));
  if (r.has("texture")) m.texture = read_texture(r.field("texture"), base_dir, 0);
  r.finish();
  if (std::string why = validate(m); !why.empty()) where.fail(why);
  return m;
}

ParamSet read_params(const Located& where) {
  ObjectReader r(where);
  ParamSet params;
  for (auto it = where.value.begin(); it != where.value.end(); ++it) {
    Located f = r.field(it.key());
    if (f.value.is_boolean()) params.set(it.key(), f.value.get<bool>());
    else if (f.value.is_number()) params.set(it.key(), ObjectReader::as_number(f, -1.7e308, 1.7e308));
    else if (f.value.is_string()) params.set(it.key(), f.value.get<std::string>());
    else if (f.value.is_array()) params.set(it.key(), ObjectReader::as_vec3(f));
    else f.fail(fmt::format("expected a boolean, number, string or array of 3 numbers, got {}", type_of(f.value)));
  }
  return params;
}

SceneMesh read_mesh(const Located& where, const SceneReadOptions& options) {
  ObjectReader r(where);
  SceneMesh m;
  m.name = r.string("name");
  if (m.name.empty()) r.field("name").fail("expected a non-empty name");
  const bool generated = r.has("generator"), from_file = r.has("file");
  if (generated == from_file) where.fail("expected exactly one of 'generator' or 'file'");
  if (generated) {
    GeneratorCall call{r.string("generator"), r.has("params") ? read_params(r.field("params")) : ParamSet{}};
    try {
      auto mesh = std::make_shared<Mesh>(generate(call.generator, call.params, options.max_generated_triangles));
      mesh->name = m.name;
      m.mesh = std::move(mesh);
    } catch (const ParamError& e) {
      // Point at the parameter itself where it was given, else at the params object.
      if (r.has("params")) {
        Located params = r.field("params");
        if (!e.key().empty() && params.value.contains(e.key()))
          Located{params.value.at(e.key()), params.pointer + "/" + escape_pointer_token(e.key()), where.file}.fail(e.what());
        params.fail(e.what());
      }
      r.field("generator").fail(e.what());
    } catch (const SceneError& e) {
      r.field("generator").fail(e.what());
    }
    m.origin = std::move(call);
  } else {
    MeshFile file{r.string("file"), {}};
    Located f = r.field("file");
    if (!options.allow_mesh_files) f.fail("mesh files are not allowed here");
    std::filesystem::path path(file.path);
    if (path.is_relative() && !options.base_dir.empty()) path = options.base_dir / path;
    const bool mesh_set = path.extension() == kMetaExtension;
    if (!mesh_set && !options.import_mesh)
      f.fail(fmt::format("'{}' is not a {} mesh set, and no importer is available here", file.path, kMetaExtension));
    try {
      auto mesh = std::make_shared<Mesh>(mesh_set ? read_mesh_set(path) : options.import_mesh(path));
      mesh->name = m.name;
      m.mesh = std::move(mesh);
    } catch (const SceneError& e) {
      f.fail(e.what());
    }
    if (!options.base_dir.empty() || path.is_absolute()) file.resolved = std::filesystem::absolute(path).lexically_normal().string();
    m.origin = std::move(file);
  }
  r.finish();
  return m;
}

Node read_node(const Located& where, const Scene& scene, int depth) {
  if (depth > kMaxNodeDepth) where.fail(fmt::format("nodes nest deeper than {} levels", kMaxNodeDepth));
  ObjectReader r(where);
  Node node;
  node.name = r.string("name", "");
  node.transform.translation = r.vec3("translation", node.transform.translation);
  if (r.has("rotation")) {
    Located f = r.field("rotation");
    if (!f.value.is_array() || f.value.size() != 4) f.fail("expected a quaternion [x, y, z, w]");
    float q[4];
    for (int i = 0; i < 4; ++i) q[i] = float(ObjectReader::as_number(f.at(i), -2.0, 2.0));
    node.transform.rotation = glm::quat(q[3], q[0], q[1], q[2]);
    if (std::abs(glm::length(node.transform.rotation) - 1.0f) > 1e-3f) f.fail("expected a unit quaternion");
  }
  if (r.has("scale")) {
    Located f = r.field("scale");
    node.transform.scale = ObjectReader::as_vec3(f);
    const glm::vec3& s = node.transform.scale;
    if (s.x == 0 || s.y == 0 || s.z == 0) f.fail("expected a non-zero scale on every axis");
  }
  if (r.has("mesh")) {
    Located f = r.field("mesh");
    const std::string name = ObjectReader::as_string(f);
    const auto index = scene.find_mesh(name);
    if (!index) f.fail(fmt::format("no mesh named '{}' in /meshes", name));
    node.mesh = index;
  }
  for (const Located& child : r.array("children")) node.children.push_back(read_node(child, scene, depth + 1));
  r.finish();
  return node;
}

Camera read_camera(const Located& where) {
  ObjectReader r(where);
  Camera c;
  c.name = r.string("name", c.name);
  c.position = r.vec3("position", c.position);
  c.target = r.vec3("target", c.target);
  c.up = r.direction("up", c.up);
  c.vertical_fov_deg = float(r.number("vertical_fov_deg", c.vertical_fov_deg, 1e-3, 179.0));
  if (glm::length(c.target - c.position) == 0) r.field("target").fail("expected a target away from the position");
  r.finish();
  return c;
}

Sun read_sun(const Located& where) {
  ObjectReader r(where);
  Sun s;
  s.name = r.string("name", s.name);
  s.centre = r.vec3("centre", s.centre);
  s.direction = r.direction("direction", s.direction);
  s.axis = r.direction("axis", s.axis);
  s.period_s = r.number("period_s", s.period_s, 0.0, 1e12);
  s.phase_deg = r.number("phase_deg", s.phase_deg, -1e6, 1e6);
  s.angular_diameter_deg = r.number("angular_diameter_deg", s.angular_diameter_deg, 1e-6, 89.0);
  s.distance = r.number("distance", s.distance, 1e-3, 1e9);
  s.radiance = r.vec3("radiance", s.radiance);
  s.segments = r.integer("segments", s.segments, 4, 1024);
  r.finish();
  if (std::string why = validate(s); !why.empty()) where.fail(why);
  return s;
}

// ---- Writing --------------------------------------------------------------------------------
// Writing keeps the fields in a readable order and writes each float as its shortest decimal
// form, which reads back to the same float.
using ordered = json;

double shortest(float f) { return std::stod(fmt::format("{}", f)); }
ordered to_json(const glm::vec3& v) { return ordered::array({shortest(v.x), shortest(v.y), shortest(v.z)}); }

ordered to_json(const Texture& t) {
  switch (t.kind) {
    case Texture::Kind::Constant: return {{"type", "constant"}, {"colour", to_json(t.colour)}};
    case Texture::Kind::Checker:
      return {{"type", "checker"}, {"size", shortest(t.size)}, {"even", to_json(*t.even)}, {"odd", to_json(*t.odd)}};
    case Texture::Kind::Image:
      return {{"type", "image"}, {"file", t.file}, {"projection", std::string(1, char('x' + t.axis))},
              {"scale", ordered::array({shortest(t.scale.x), shortest(t.scale.y)})}};
  }
  return {};
}

ordered to_json(const ParamSet& params) {
  ordered out = ordered::object();
  for (const auto& [key, value] : params.values())
    std::visit([&, &k = key](const auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, glm::vec3>) out[k] = to_json(v);
      else out[k] = v;
    }, value);
  return out;
}

ordered to_json(const Node& node, const Scene& scene) {
  ordered out = ordered::object();
  if (!node.name.empty()) out["name"] = node.name;
  const Transform identity;
  if (node.transform.translation != identity.translation) out["translation"] = to_json(node.transform.translation);
  if (node.transform.rotation != identity.rotation) {
    const glm::quat& q = node.transform.rotation;
    out["rotation"] = ordered::array({shortest(q.x), shortest(q.y), shortest(q.z), shortest(q.w)});
  }
  if (node.transform.scale != identity.scale) out["scale"] = to_json(node.transform.scale);
  if (node.mesh) out["mesh"] = scene.meshes.at(*node.mesh).name;
  if (!node.children.empty()) {
    ordered children = ordered::array();
    for (const Node& c : node.children) children.push_back(to_json(c, scene));
    out["children"] = std::move(children);
  }
  return out;
}

}  // namespace

namespace {

// A parser callback that refuses an object holding the same key twice (JSON leaves it open, and
// nlohmann keeps the last: `"radius": 0.5, "radius": 5` would be a silent 5), naming the key's
// RFC 6901 pointer. It follows the parse with a stack of the open objects' keys and arrays' indices.
class DuplicateKeys {
 public:
  explicit DuplicateKeys(const std::string& label) : label_(label) {}
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: open_.push_back(Open{true, {}, {}, 0}); break;
      case json::parse_event_t::array_start: open_.push_back(Open{false, {}, {}, 0}); break;
      case json::parse_event_t::key: {
        Open& top = open_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          throw SceneError(fmt::format("{}: {}: the key '{}' is given twice in one object", label_, pointer(), top.key));
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        open_.pop_back();
        element_done();
        break;
      case json::parse_event_t::value: element_done(); break;
    }
    return true;
  }

 private:
  struct Open {
    bool object;
    std::set<std::string> keys;
    std::string key;    // an object's current key
    std::size_t index;  // an array's current element
  };
  void element_done() {
    if (!open_.empty() && !open_.back().object) ++open_.back().index;
  }
  std::string pointer() const {
    std::string out;
    for (const Open& o : open_) out += "/" + (o.object ? strict_json::escape_pointer_token(o.key) : std::to_string(o.index));
    return out;
  }
  const std::string& label_;
  std::vector<Open> open_;
};

}  // namespace

Scene parse_scene_json(std::string_view text, const std::string& label, const SceneReadOptions& options) {
  json root;
  try {
    root = json::parse(text.begin(), text.end(), DuplicateKeys(label));
  } catch (const json::parse_error& e) {
    // Turn the byte position into line:column for the user.
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) text[i] == '\n' ? (++line, column = 1) : ++column;
    throw SceneError(fmt::format("{}:{}:{}: not valid JSON: {}", label, line, column, e.what()));
  } catch (const json::exception& e) {
    // Found by the fuzzer: a number too large for a double is an out_of_range, not a parse_error.
    throw SceneError(fmt::format("{}: not valid JSON: {}", label, e.what()));
  }
  ObjectReader r(Located{root, "", label});
  if (r.string("format") != kSceneFormat) r.field("format").fail(fmt::format("expected \"{}\"", kSceneFormat));
  const double version = r.number("version", 0, 1e9);
  if (version != kSceneFormatVersion)
    r.field("version").fail(fmt::format("version {} is not supported (this build reads {})", version, kSceneFormatVersion));
  Scene scene;
  scene.name = r.string("name", "");
  scene.background = r.vec3("background", scene.background);
  if (!admissible_radiance(scene.background))
    r.field("background").fail(fmt::format("expected a radiance in [0, {:g}] per channel", kMaxEmission));
  for (const Located& m : r.array("materials")) {
    Material material = read_material(m, options.base_dir);
    if (scene.find_material(material.id)) m.fail(fmt::format("material id '{}' is defined twice", material.id));
    scene.materials.push_back(std::move(material));
  }
  for (const Located& m : r.array("meshes")) {
    SceneMesh mesh = read_mesh(m, options);
    if (scene.find_mesh(mesh.name)) m.fail(fmt::format("mesh name '{}' is used twice", mesh.name));
    if (std::holds_alternative<GeneratorCall>(mesh.origin))
      for (const Material& mm : mesh.mesh->materials)
        if (!scene.find_material(mm.id))
          m.fail(fmt::format("the mesh uses material '{}', which /materials does not define", mm.id));
    scene.meshes.push_back(std::move(mesh));
  }
  for (const Located& n : r.array("nodes")) scene.nodes.push_back(read_node(n, scene, 0));
  for (const Located& c : r.array("cameras")) scene.cameras.push_back(read_camera(c));
  for (const Located& s : r.array("suns")) {
    Sun sun = read_sun(s);
    for (const Sun& other : scene.suns)
      if (other.name == sun.name) s.fail(fmt::format("sun name '{}' is used twice", sun.name));
    if (scene.find_material(sun.material_id()))
      s.fail(fmt::format("material id '{}' is reserved for this sun", sun.material_id()));
    scene.suns.push_back(std::move(sun));
  }
  r.finish();
  if (std::string why = validate(scene); !why.empty()) throw SceneError(fmt::format("{}: {}", label, why));
  return scene;
}

Scene read_scene_json(const std::filesystem::path& file, SceneReadOptions options) {
  std::string text;
  try {
    text = io::read_file(file, kMaxSceneFileBytes);
  } catch (const io::IoError& e) {
    throw SceneError(e.what());
  }
  options.base_dir = file.parent_path();
  return parse_scene_json(text, file.string(), options);
}

std::string texture_to_json_text(const Texture& texture) { return to_json(texture).dump(); }

std::shared_ptr<const Texture> parse_texture_json_text(std::string_view text, const std::string& label) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) throw SceneError(fmt::format("{}: the texture is not valid JSON", label));
  return read_texture(Located{j, "", label}, {}, 0);
}

namespace {
// How a scene file in `folder` refers to mesh file `f`: relative to that folder when f's absolute
// path is known, else as read.
std::string mesh_file_reference(const MeshFile& f, const std::filesystem::path& folder) {
  if (f.resolved.empty() || folder.empty()) return f.path;
  const std::filesystem::path relative =
      std::filesystem::path(f.resolved).lexically_relative(std::filesystem::absolute(folder).lexically_normal());
  return relative.empty() ? f.resolved : relative.generic_string();
}
}  // namespace

std::string scene_to_json(const Scene& scene, const std::filesystem::path& folder) {
  ordered out = ordered::object();
  out["format"] = kSceneFormat;
  out["version"] = kSceneFormatVersion;
  out["name"] = scene.name;
  out["background"] = to_json(scene.background);
  ordered materials = ordered::array();
  for (const Material& m : scene.materials) {
    ordered j = {{"id", m.id}, {"kind", kind_name(m.kind)}};
    j[std::string(albedo_name(m.kind))] = to_json(m.albedo);
    j["emission"] = to_json(m.emission);
    if (!param_name(m.kind).empty()) j[std::string(param_name(m.kind))] = shortest(m.param);
    if (m.reflectance != glm::vec3(0.0f)) j["reflectance"] = to_json(m.reflectance);
    if (m.kind == MaterialKind::Transparent && m.ior != 1.0f) j["ior"] = shortest(m.ior);
    if (m.texture) j["texture"] = to_json(*m.texture);
    materials.push_back(std::move(j));
  }
  out["materials"] = std::move(materials);
  ordered meshes = ordered::array();
  for (const SceneMesh& m : scene.meshes) {
    ordered j = {{"name", m.name}};
    if (const auto* call = std::get_if<GeneratorCall>(&m.origin)) {
      j["generator"] = call->generator;
      j["params"] = to_json(call->params);
    } else {
      j["file"] = mesh_file_reference(std::get<MeshFile>(m.origin), folder);
    }
    meshes.push_back(std::move(j));
  }
  out["meshes"] = std::move(meshes);
  ordered nodes = ordered::array();
  for (const Node& n : scene.nodes) nodes.push_back(to_json(n, scene));
  out["nodes"] = std::move(nodes);
  ordered cameras = ordered::array();
  for (const Camera& c : scene.cameras)
    cameras.push_back({{"name", c.name},
                       {"position", to_json(c.position)},
                       {"target", to_json(c.target)},
                       {"up", to_json(c.up)},
                       {"vertical_fov_deg", shortest(c.vertical_fov_deg)}});
  out["cameras"] = std::move(cameras);
  ordered suns = ordered::array();
  for (const Sun& s : scene.suns)
    suns.push_back({{"name", s.name},
                    {"centre", to_json(s.centre)},
                    {"direction", to_json(s.direction)},
                    {"axis", to_json(s.axis)},
                    {"period_s", s.period_s},
                    {"phase_deg", s.phase_deg},
                    {"angular_diameter_deg", s.angular_diameter_deg},
                    {"distance", s.distance},
                    {"radiance", to_json(s.radiance)},
                    {"segments", s.segments}});
  out["suns"] = std::move(suns);
  return out.dump(2) + "\n";
}

void write_scene_json(const Scene& scene, const std::filesystem::path& file) {
  try {
    io::write_file_atomically(file, scene_to_json(scene, file.parent_path().empty() ? "." : file.parent_path()));
  } catch (const io::IoError& e) {
    throw SceneError(e.what());
  }
}

void export_scene(const Scene& scene, const std::filesystem::path& json_path, bool mesh_sets) {
  Scene out = scene;
  if (json_path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(json_path.parent_path(), ec);
    if (ec) throw SceneError(fmt::format("{}: cannot create the folder: {}", json_path.parent_path().string(), ec.message()));
  }
  if (mesh_sets) {
    const std::string folder_name = json_path.stem().string() + "_meshes";
    const std::filesystem::path folder = json_path.parent_path() / folder_name;
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw SceneError(fmt::format("{}: cannot create the folder: {}", folder.string(), ec.message()));
    std::set<std::string> used;
    for (SceneMesh& m : out.meshes) {
      std::string stem;
      for (char c : m.name) stem += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
      // Distinct names can sanitize to the same stem: number the later ones.
      for (std::string base = stem; !used.insert(stem).second;) stem = fmt::format("{}_{}", base, used.size());
      const std::string file = stem + std::string(kMetaExtension);
      try {
        write_mesh_set(*m.mesh, folder / file);
      } catch (const std::exception& e) {
        throw SceneError(fmt::format("writing mesh '{}': {}", m.name, e.what()));
      }
      m.origin = MeshFile{folder_name + "/" + file, {}};  // relative to the scene file written
    }
  }
  write_scene_json(out, json_path);
}

}  // namespace nusselt::scene
