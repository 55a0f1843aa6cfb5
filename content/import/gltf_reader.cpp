// glTF 2.0 reading with tinygltf. The only file that includes tiny_gltf.h.
#include "content/import/gltf_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <set>

#include <fmt/format.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "engine/scene/scene_error.h"

namespace nusselt::content {
namespace {

// Nusselt lights geometry, it does not texture it: image payloads are kept undecoded.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

class Reader {
 public:
  Reader(const tinygltf::Model& model, std::string label) : model_(model), label_(std::move(label)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw scene::SceneError(fmt::format("{}: {}: {}", label_, where, what));
  }

  // The bytes of accessor `index`, checked: element k starts at base + k * stride and
  // element_bytes of it lie inside the buffer view and the buffer.
  struct View {
    const unsigned char* base;
    std::size_t stride, count;
    int component_type, components;
  };
  View view(int index, const std::string& what) const {
    const std::string where = fmt::format("accessor {} ({})", index, what);
    if (index < 0 || std::size_t(index) >= model_.accessors.size()) fail(where, "no such accessor");
    const tinygltf::Accessor& a = model_.accessors[index];
    if (a.sparse.isSparse) fail(where, "sparse accessors are not supported");
    if (a.bufferView < 0 || std::size_t(a.bufferView) >= model_.bufferViews.size()) fail(where, "no buffer view");
    const tinygltf::BufferView& bv = model_.bufferViews[a.bufferView];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= model_.buffers.size()) fail(where, "its buffer view has no buffer");
    const tinygltf::Buffer& buffer = model_.buffers[bv.buffer];
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    const int component_bytes = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    if (components <= 0 || component_bytes <= 0) fail(where, "unknown type or component type");
    const std::uint64_t element = std::uint64_t(components) * component_bytes;
    const std::uint64_t stride = bv.byteStride ? bv.byteStride : element;
    if (stride < element) fail(where, "byte stride smaller than an element");
    if (std::uint64_t(bv.byteOffset) + bv.byteLength > buffer.data.size()) fail(where, "buffer view beyond its buffer");
    if (a.count > 0 && std::uint64_t(a.byteOffset) + stride * (a.count - 1) + element > bv.byteLength)
      fail(where, "elements beyond the buffer view");
    return {buffer.data.data() + bv.byteOffset + a.byteOffset, std::size_t(stride), a.count, a.componentType, components};
  }

  std::vector<glm::vec3> vec3s(int index, const std::string& what) const {
    const View v = view(index, what);
    if (v.components != 3 || v.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT)
      fail(fmt::format("accessor {} ({})", index, what), "expected VEC3 of FLOAT");
    std::vector<glm::vec3> out(v.count);
    for (std::size_t k = 0; k < v.count; ++k) std::memcpy(&out[k], v.base + k * v.stride, 12);
    return out;
  }

  std::vector<std::uint32_t> indices(int index) const {
    const View v = view(index, "indices");
    if (v.components != 1) fail(fmt::format("accessor {} (indices)", index), "expected SCALAR");
    std::vector<std::uint32_t> out(v.count);
    for (std::size_t k = 0; k < v.count; ++k) {
      const unsigned char* p = v.base + k * v.stride;
      switch (v.component_type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[k] = *p; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t s; std::memcpy(&s, p, 2); out[k] = s; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: std::memcpy(&out[k], p, 4); break;
        default: fail(fmt::format("accessor {} (indices)", index), "expected unsigned byte, short or int components");
      }
    }
    return out;
  }

  const tinygltf::Model& model() const { return model_; }

 private:
  const tinygltf::Model& model_;
  std::string label_;
};

glm::mat4 local_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[i]);  // column-major, as glTF
    return m;
  }
  glm::mat4 m(1.0f);
  if (node.translation.size() == 3)
    m = glm::translate(m, glm::vec3(float(node.translation[0]), float(node.translation[1]), float(node.translation[2])));
  if (node.rotation.size() == 4)
    m *= glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                                  float(node.rotation[2])));
  if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2])));
  return m;
}

scene::Material to_material(const tinygltf::Material& g, int index) {
  scene::Material m;
  m.id = g.name.empty() ? fmt::format("material_{}", index) : g.name;
  const auto& base = g.pbrMetallicRoughness.baseColorFactor;
  if (base.size() == 4) m.albedo = glm::vec3(float(base[0]), float(base[1]), float(base[2]));
  if (g.emissiveFactor.size() == 3) {
    float strength = 1.0f;
    auto ext = g.extensions.find("KHR_materials_emissive_strength");
    if (ext != g.extensions.end() && ext->second.Has("emissiveStrength") && ext->second.Get("emissiveStrength").IsNumber())
      strength = float(ext->second.Get("emissiveStrength").GetNumberAsDouble());
    m.emission = strength * glm::vec3(float(g.emissiveFactor[0]), float(g.emissiveFactor[1]), float(g.emissiveFactor[2]));
  }
  if (g.alphaMode == "BLEND" && base.size() == 4) {
    m.kind = scene::MaterialKind::Transparent;
    m.param = float(base[3]);
  }
  return m;
}

// Deepest node nesting read (glTF sets no limit; exporters stay far below it).
constexpr int kMaxNodeDepth = 256;

const char* primitive_mode_name(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "points";
    case TINYGLTF_MODE_LINE: return "lines";
    case TINYGLTF_MODE_LINE_LOOP: return "a line loop";
    case TINYGLTF_MODE_LINE_STRIP: return "a line strip";
    default: return "an unknown kind";
  }
}

// The triangle list of a triangle strip or fan's indices (glTF 2.0 section 3.7.2.1): strip
// triangle k is (k, k + 1, k + 2), its first two swapped when k is odd so that every triangle
// keeps the strip's winding; fan triangle k is (0, k + 1, k + 2).
std::vector<std::uint32_t> strip_or_fan_triangles(const std::vector<std::uint32_t>& idx, int mode) {
  std::vector<std::uint32_t> out;
  for (std::size_t k = 0; k + 2 < idx.size(); ++k) {
    if (mode == TINYGLTF_MODE_TRIANGLE_FAN) out.insert(out.end(), {idx[0], idx[k + 1], idx[k + 2]});
    else if (k % 2 == 0) out.insert(out.end(), {idx[k], idx[k + 1], idx[k + 2]});
    else out.insert(out.end(), {idx[k + 1], idx[k], idx[k + 2]});
  }
  return out;
}

// The file's JSON (for a .glb, its JSON chunk), or a null value when it cannot be had: then
// tinygltf's own error is the clearer message. A glTF 1.0 binary (header version 1) is refused
// here, since its layout is not 2.0's.
nlohmann::json peek_json(const std::filesystem::path& file, bool binary) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return nullptr;
  std::string text;
  if (binary) {
    char header[20] = {};
    if (!in.read(header, sizeof header)) return nullptr;
    std::uint32_t version = 0, chunk_length = 0, chunk_type = 0;
    std::memcpy(&version, header + 4, 4);
    std::memcpy(&chunk_length, header + 12, 4);
    std::memcpy(&chunk_type, header + 16, 4);
    if (std::memcmp(header, "glTF", 4) != 0) return nullptr;
    if (version == 1)
      throw scene::SceneError(fmt::format("{}: a glTF 1.0 binary (GLB version 1), which the importer does not read: it "
                                          "reads glTF 2.0 (convert it, e.g. with Blender or gltf-pipeline)",
                                          file.string()));
    if (chunk_type != 0x4E4F534Au || chunk_length > (64u << 20)) return nullptr;  // "JSON"
    text.resize(chunk_length);
    if (!in.read(text.data(), chunk_length)) return nullptr;
  } else {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return nlohmann::json::parse(text, nullptr, false);  // discarded (not an exception) if malformed
}

// What tinygltf would read wrongly or not at all is refused with its name: another major
// version than 2 and extensions the file requires (Draco compression above all).
void refuse_unsupported(const std::filesystem::path& file, const nlohmann::json& json) {
  if (!json.is_object()) return;
  // glTF 1.0 keyed its top-level collections by name; 2.0 made them arrays (1.0 files may lack
  // an asset.version to say so).
  for (const char* collection : {"accessors", "bufferViews", "buffers", "meshes", "nodes", "materials"})
    if (auto c = json.find(collection); c != json.end() && c->is_object())
      throw scene::SceneError(fmt::format("{}: glTF 1.0 (its '{}' is an object keyed by name, not 2.0's array), which "
                                          "the importer does not read: it reads glTF 2.0 (convert it, e.g. with "
                                          "Blender or gltf-pipeline)",
                                          file.string(), collection));
  if (auto asset = json.find("asset"); asset != json.end() && asset->is_object()) {
    if (auto v = asset->find("version"); v != asset->end() && v->is_string() && v->get<std::string>().rfind("2.", 0) != 0)
      throw scene::SceneError(fmt::format("{}: glTF {} (asset.version), which the importer does not read: it reads glTF "
                                          "2.0 (convert it, e.g. with Blender or gltf-pipeline)",
                                          file.string(), v->get<std::string>()));
  }
  auto required = json.find("extensionsRequired");
  if (required == json.end() || !required->is_array() || required->empty()) return;
  std::string names;
  for (const auto& e : *required) names += (names.empty() ? "" : ", ") + (e.is_string() ? e.get<std::string>() : e.dump());
  const bool draco = std::any_of(required->begin(), required->end(),
                                 [](const nlohmann::json& e) { return e == "KHR_draco_mesh_compression"; });
  if (draco)
    throw scene::SceneError(fmt::format("{}: Draco-compressed meshes (KHR_draco_mesh_compression), which the importer "
                                        "does not decode: export without Draco compression, or decompress the file "
                                        "(e.g. gltf-transform copy)",
                                        file.string()));
  throw scene::SceneError(fmt::format("{}: the file requires the glTF extension(s) {}, which the importer does not "
                                      "support",
                                      file.string(), names));
}

}  // namespace

ImportedMesh read_gltf(const std::filesystem::path& file) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  const bool binary = mesh_file_format(file) == MeshFileFormat::Glb;
  refuse_unsupported(file, peek_json(file, binary));
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, file.string())
                         : loader.LoadASCIIFromFile(&model, &error, &warning, file.string());
  if (!ok) throw scene::SceneError(fmt::format("{}: not a readable glTF 2.0 file: {}", file.string(), error));

  Reader reader(model, file.string());
  ImportedMesh out;
  if (!warning.empty()) out.warnings.push_back("tinygltf: " + warning);
  for (std::size_t i = 0; i < model.materials.size(); ++i) out.materials.push_back(to_material(model.materials[i], int(i)));
  const auto default_material = static_cast<std::uint32_t>(out.materials.size());
  scene::Material fallback;
  fallback.id = "default";
  out.materials.push_back(fallback);

  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const int s = model.defaultScene >= 0 && std::size_t(model.defaultScene) < model.scenes.size() ? model.defaultScene : 0;
    roots = model.scenes[s].nodes;
  } else {
    for (std::size_t i = 0; i < model.nodes.size(); ++i) roots.push_back(int(i));
  }
  // glTF's nodes form trees; a file may still give a node as its own descendant, or nest them
  // deeper than any exporter does: both are refused before the recursion can exhaust the stack.
  std::vector<bool> on_path(model.nodes.size(), false);
  int depth = 0;
  std::set<std::string> skipped_modes;
  std::function<void(int, const glm::mat4&)> visit = [&](int index, const glm::mat4& parent) {
    if (index < 0 || std::size_t(index) >= model.nodes.size()) reader.fail(fmt::format("node {}", index), "no such node");
    if (on_path[index]) reader.fail(fmt::format("node {}", index), "it is its own descendant (the node graph has a cycle)");
    if (depth >= kMaxNodeDepth) reader.fail(fmt::format("node {}", index), fmt::format("nodes nested more than {} deep", kMaxNodeDepth));
    const tinygltf::Node& node = model.nodes[index];
    const glm::mat4 world = parent * local_matrix(node);
    if (node.mesh >= 0) {
      if (std::size_t(node.mesh) >= model.meshes.size()) reader.fail(fmt::format("node {}", index), "no such mesh");
      const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(world));
      const bool mirrored = glm::determinant(glm::mat3(world)) < 0;
      for (const tinygltf::Primitive& prim : model.meshes[node.mesh].primitives) {
        const int mode = prim.mode == -1 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
          out.warnings.push_back(fmt::format("mesh {}: a primitive of {} (mode {}, no triangles) was skipped", node.mesh,
                                             primitive_mode_name(mode), mode));
          skipped_modes.insert(primitive_mode_name(mode));
          continue;
        }
        auto position = prim.attributes.find("POSITION");
        if (position == prim.attributes.end()) reader.fail(fmt::format("mesh {}", node.mesh), "a primitive without POSITION");
        const std::vector<glm::vec3> positions = reader.vec3s(position->second, "POSITION");
        std::vector<glm::vec3> normals;
        if (auto n = prim.attributes.find("NORMAL"); n != prim.attributes.end()) {
          normals = reader.vec3s(n->second, "NORMAL");
          if (normals.size() != positions.size()) reader.fail(fmt::format("mesh {}", node.mesh), "NORMAL and POSITION counts differ");
        }
        std::vector<std::uint32_t> idx;
        if (prim.indices >= 0) {
          idx = reader.indices(prim.indices);
        } else {
          for (std::uint32_t k = 0; k < positions.size(); ++k) idx.push_back(k);
        }
        if (mode != TINYGLTF_MODE_TRIANGLES) idx = strip_or_fan_triangles(idx, mode);
        if (idx.size() % 3 != 0) reader.fail(fmt::format("mesh {}", node.mesh), "index count is not a multiple of 3");
        const std::uint32_t material =
            prim.material >= 0 && std::size_t(prim.material) < model.materials.size() ? std::uint32_t(prim.material)
                                                                                         : default_material;
        const auto base = static_cast<std::uint32_t>(out.positions.size());
        // Normals stay parallel to positions; a primitive without them gets zeros, which the
        // importer replaces by face normals.
        for (std::size_t k = 0; k < positions.size(); ++k) {
          out.positions.push_back(glm::vec3(world * glm::vec4(positions[k], 1.0f)));
          out.normals.push_back(normals.empty() ? glm::vec3(0.0f) : normal_matrix * normals[k]);
        }
        for (std::size_t k = 0; k < idx.size(); k += 3) {
          for (int j = 0; j < 3; ++j)
            if (idx[k + j] >= positions.size())
              reader.fail(fmt::format("mesh {}", node.mesh), fmt::format("index {} beyond {} vertices", idx[k + j], positions.size()));
          std::array<std::uint32_t, 3> tri{base + idx[k], base + idx[k + 1], base + idx[k + 2]};
          if (mirrored) std::swap(tri[1], tri[2]);
          out.triangles.push_back(tri);
          out.triangle_materials.push_back(material);
        }
      }
    }
    on_path[index] = true;
    ++depth;
    for (int child : node.children) visit(child, world);
    --depth;
    on_path[index] = false;
  };
  for (int root : roots) visit(root, glm::mat4(1.0f));
  if (out.triangles.empty()) {
    std::string modes;
    for (const std::string& m : skipped_modes) modes += (modes.empty() ? "" : " and ") + m;
    throw scene::SceneError(
        model.meshes.empty() ? fmt::format("{}: no meshes (nothing to import)", file.string())
        : !modes.empty()     ? fmt::format("{}: no triangles: its primitives are {} only, which have no surface to light",
                                           file.string(), modes)
                             : fmt::format("{}: no triangles: no node of its scene refers to a mesh with any", file.string()));
  }
  return out;
}

}  // namespace nusselt::content
