// tinyobjloader behind read_obj. The only file that includes it.
#include "content/import/obj_reader.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "engine/scene/scene_error.h"

namespace nusselt::content {

namespace {

// tinyobjloader reads "nan", "inf" or 1e999 without complaint (as 0 or infinity): check the
// numbers of every line that starts with one of `keywords` first (up to `fields` of them), so
// that a bad number is an error naming its file, line and keyword. Numbers must fit a float.
// Returns the material libraries the file names (mtllib lines), beside it.
std::vector<std::filesystem::path> require_finite_numbers(const std::filesystem::path& file,
                                                          std::initializer_list<const char*> keywords, int fields) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::filesystem::path> libraries;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string keyword, token;
    if (!(words >> keyword)) continue;
    if (keyword == "mtllib")
      while (words >> token) libraries.push_back(file.parent_path() / token);
    bool checked = false;
    for (const char* k : keywords) checked = checked || keyword == k;
    if (!checked) continue;
    for (int k = 0; k < fields && words >> token; ++k) {
      char* end = nullptr;
      const double value = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || !std::isfinite(value) || !std::isfinite(float(value)))
        throw scene::SceneError(fmt::format("{}:{}: {} '{}' is not a finite number", file.string(), number,
                                            keyword == "v"    ? std::string("vertex coordinate")
                                            : keyword == "vn" ? std::string("normal component")
                                            : keyword == "vt" ? std::string("texture coordinate")
                                                              : keyword + " value",
                                            token));
    }
  }
  return libraries;
}

}  // namespace

ImportedMesh read_obj(const std::filesystem::path& file) {
  {
    // tinyobjloader reads bytes as ASCII: UTF-16 text would parse as nothing at all.
    std::ifstream in(file, std::ios::binary);
    unsigned char bom[2] = {};
    if (in.read(reinterpret_cast<char*>(bom), 2) && ((bom[0] == 0xFE && bom[1] == 0xFF) || (bom[0] == 0xFF && bom[1] == 0xFE)))
      throw scene::SceneError(fmt::format("{}: UTF-16 text (byte-order mark {:02X} {:02X}), which the OBJ reader does "
                                          "not read: save it as ASCII or UTF-8", file.string(), bom[0], bom[1]));
  }
  std::error_code ec;
  for (const std::filesystem::path& library : require_finite_numbers(file, {"v", "vn", "vt"}, 6))  // v may carry a colour
    if (std::filesystem::is_regular_file(library, ec)) require_finite_numbers(library, {"Kd", "Ka", "Ks", "Ke", "Ns", "d", "Tr", "Ni"}, 3);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = true;
  config.mtl_search_path = file.parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file.string(), config))
    throw scene::SceneError(fmt::format("{}: not a readable OBJ file: {}", file.string(),
                                        reader.Error().empty() ? "tinyobjloader gave no reason" : reader.Error()));
  const tinyobj::attrib_t& a = reader.GetAttrib();
  std::size_t faces = 0, lines = 0, points = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    faces += shape.mesh.num_face_vertices.size(), lines += shape.lines.num_line_vertices.size(),
        points += shape.points.indices.size();
  if (faces == 0 && !a.vertices.empty())
    throw scene::SceneError(fmt::format("{}: no faces: {} vertices{}, no surface to light", file.string(),
                                        a.vertices.size() / 3,
                                        lines || points ? fmt::format(" in {} lines and {} points", lines, points)
                                                        : std::string(" and nothing else")));
  ImportedMesh out;
  if (!reader.Warning().empty()) out.warnings.push_back(fmt::format("OBJ reader: {}", reader.Warning()));
  // OBJ indexes positions and normals separately: a vertex here is a (position, normal) pair.
  std::map<std::pair<int, int>, std::uint32_t> vertex_of;
  const bool has_colours = a.colors.size() == a.vertices.size() && !a.colors.empty();
  bool all_normals = true;
  auto vertex = [&](const tinyobj::index_t& i) {
    // Indices are ints from the file: widen before scaling (3 * 10^9 overflows an int).
    if (i.vertex_index < 0 || 3 * std::size_t(i.vertex_index) + 2 >= a.vertices.size())
      throw scene::SceneError(fmt::format("{}: a face refers to vertex {} of {}", file.string(), i.vertex_index + 1,
                                          a.vertices.size() / 3));
    const bool normal = i.normal_index >= 0 && 3 * std::size_t(i.normal_index) + 2 < a.normals.size();
    all_normals = all_normals && normal;
    const auto key = std::make_pair(i.vertex_index, normal ? i.normal_index : -1);
    const auto [it, fresh] = vertex_of.emplace(key, std::uint32_t(out.positions.size()));
    if (fresh) {
      const std::size_t v = 3 * std::size_t(i.vertex_index);
      out.positions.emplace_back(a.vertices[v], a.vertices[v + 1], a.vertices[v + 2]);
      const std::size_t n = normal ? 3 * std::size_t(i.normal_index) : 0;
      out.normals.push_back(normal ? glm::vec3(a.normals[n], a.normals[n + 1], a.normals[n + 2]) : glm::vec3(0.0f));
      if (has_colours)
        out.colours.emplace_back(srgb_to_linear(a.colors[v]), srgb_to_linear(a.colors[v + 1]), srgb_to_linear(a.colors[v + 2]));
    }
    return it->second;
  };
  // Materials: one per material of the library that faces use, plus a default for faces without.
  const auto& materials = reader.GetMaterials();
  std::map<int, std::uint32_t> material_of;
  auto material = [&](int id) {
    const auto [it, fresh] = material_of.emplace(id, std::uint32_t(out.materials.size()));
    if (fresh) {
      scene::Material m;
      if (id >= 0 && std::size_t(id) < materials.size()) {
        const tinyobj::material_t& src = materials[std::size_t(id)];
        m.id = src.name.empty() ? fmt::format("material{}", id) : src.name;
        m.albedo = glm::vec3(src.diffuse[0], src.diffuse[1], src.diffuse[2]);
        m.emission = glm::vec3(src.emission[0], src.emission[1], src.emission[2]);
      } else {
        m.id = "default";
        m.albedo = glm::vec3(0.5f);
      }
      out.materials.push_back(m);
    }
    return it->second;
  };
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& mesh = shape.mesh;
    std::size_t offset = 0;
    for (std::size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
      const std::size_t n = mesh.num_face_vertices[f];
      if (n == 3) {
        out.triangles.push_back({vertex(mesh.indices[offset]), vertex(mesh.indices[offset + 1]), vertex(mesh.indices[offset + 2])});
        out.triangle_materials.push_back(material(f < mesh.material_ids.size() ? mesh.material_ids[f] : -1));
      }
      offset += n;
    }
  }
  if (!all_normals) out.normals.clear();  // some faces lack normals: the importer computes them all
  return out;
}

}  // namespace nusselt::content
