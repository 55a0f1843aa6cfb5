// OpenMesh-based reading. The only file that includes OpenMesh's headers.
#include "content/import/openmesh_reader.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <fmt/format.h>

#include "engine/scene/scene_error.h"

namespace nusselt::content {
namespace {
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

[[noreturn]] void bad_ply(const std::filesystem::path& file, std::size_t line, const std::string& what,
                          const std::vector<std::string>& notes = {}) {
  std::string also;
  for (const std::string& n : notes) also += "; " + n;
  throw scene::SceneError(fmt::format("{}:{}: not a well-formed PLY header: {}{}", file.string(), line, what, also));
}

// A PLY header's elements and their properties, as the body check walks them.
struct PlyProperty {
  bool list = false;
  std::uint32_t count_size = 0, item_size = 0;  // bytes (a list's count; a scalar's or list item's)
  std::string name;
  bool item_float = false;  // a scalar's or list item's type is float or double
};
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};
// A PLY header as OpenMesh is given it: each line's words joined by one space, blank and
// keyword-less lines dropped; `differs` when the file's own header is not already that (its body
// starts at `end`).
struct PlyHeader {
  std::string normalized;
  std::uint64_t end = 0;
  bool differs = false;
  bool ascii = true, big_endian = false;
  std::vector<PlyElement> elements;
  std::vector<std::string> warnings;
};

// OpenMesh's PLY reader trusts its header (a malformed element line crashes it: found by
// tests/fuzz/fuzz_mesh_import.cpp), so the header is checked against the PLY grammar first:
// "ply", one format line, then comments, obj_info, element and property lines up to end_header,
// every property inside an element, known types only, counts that are whole numbers, and for
// binary files a body at least as long as the fixed-size elements need. What other readers
// (Assimp, Blender, MeshLab) let pass and OpenMesh does not, blank lines, runs of spaces or tabs
// around the words and lines without a keyword (old Blender exporters wrote "Created by ..."
// without "comment"), is accepted and normalized (PlyHeader): such lines are read as comments,
// with a warning, and named if the header then fails.
PlyHeader check_ply_header(const std::filesystem::path& file) {
  static const std::set<std::string> kKeywords = {"comment", "obj_info", "element", "property", "end_header"};
  std::ifstream in(file, std::ios::binary);
  std::string line, original;
  std::size_t number = 0;
  PlyHeader header;
  auto next = [&]() -> bool {
    for (;;) {
      if (!std::getline(in, line)) return false;
      ++number;
      original += line + "\n";
      std::istringstream words(line);
      std::string word, joined;
      while (words >> word) joined += (joined.empty() ? "" : " ") + word;
      line = joined;
      if (line.empty()) continue;  // a blank line
      if (number > 2 && !kKeywords.count(line.substr(0, line.find(' ')))) {
        header.warnings.push_back(fmt::format("PLY header line {}: '{}' has no keyword: read as a comment", number,
                                              line.substr(0, 60)));
        continue;
      }
      header.normalized += line + "\n";
      return true;
    }
  };
  if (!next() || line != "ply") bad_ply(file, 1, "the first line must be 'ply'");
  if (!next()) bad_ply(file, number, "no format line");
  std::istringstream format(line);
  std::string word, kind, version, extra;
  // Exactly three words: OpenMesh reads words after the version as header lines of their own (a
  // vertical tab before "element vers" made it loop on that element forever: found by the fuzzer).
  if (!(format >> word >> kind >> version) || word != "format" ||
      (kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian") || version != "1.0" ||
      (format >> extra))
    bad_ply(file, number, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
  static const std::set<std::string> kTypes = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                               "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  header.ascii = kind == "ascii";
  header.big_endian = kind == "binary_big_endian";
  auto size_of = [](const std::string& t) -> std::uint32_t {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "double" || t == "float64") return 8;
    return 4;
  };
  auto is_float = [](const std::string& t) { return t == "float" || t == "float32" || t == "double" || t == "float64"; };
  bool in_element = false, fixed = true, ended = false;
  std::uint64_t count = 0, record = 0, body_needed = 0, total_elements = 0;
  while (next()) {
    std::istringstream fields(line);
    fields >> word;  // never empty: next() skips blank lines
    if (word == "comment" || word == "obj_info") continue;
    if (word == "end_header") {
      ended = true;
      break;
    }
    if (word == "element") {
      if (in_element && fixed) body_needed += count * record;
      std::string name, rest;
      long long n = -1;
      if (!(fields >> name >> n) || n < 0 || (fields >> rest))
        bad_ply(file, number, "expected 'element NAME COUNT'", header.warnings);
      in_element = true, fixed = true, count = std::uint64_t(n), record = 0;
      total_elements += count;
      header.elements.push_back(PlyElement{name, count, {}});
      continue;
    }
    if (word == "property") {
      if (!in_element) bad_ply(file, number, "a property before any element", header.warnings);
      std::string type, name, rest;
      if (!(fields >> type)) bad_ply(file, number, "expected a property type", header.warnings);
      if (type == "list") {
        std::string count_type, item_type;
        if (!(fields >> count_type >> item_type >> name) || !kTypes.count(count_type) || !kTypes.count(item_type) ||
            (fields >> rest))
          bad_ply(file, number, "expected 'property list COUNT_TYPE ITEM_TYPE NAME'", header.warnings);
        fixed = false;
        header.elements.back().properties.push_back(
            PlyProperty{true, size_of(count_type), size_of(item_type), name, is_float(item_type)});
      } else {
        if (!kTypes.count(type) || !(fields >> name) || (fields >> rest))
          bad_ply(file, number, "expected 'property TYPE NAME' with a known type", header.warnings);
        record += size_of(type);
        header.elements.back().properties.push_back(PlyProperty{false, 0, size_of(type), name, is_float(type)});
      }
      continue;
    }
  }
  if (!ended) bad_ply(file, number, "no end_header line", header.warnings);
  // What OpenMesh's reader takes for granted (a face element's colours without its vertex list
  // overflow its face table: found by tests/fuzz/fuzz_mesh_import.cpp): vertices with x, y and z,
  // faces with a vertex list.
  for (const PlyElement& e : header.elements) {
    auto has = [&](const char* name, bool list) {
      return std::any_of(e.properties.begin(), e.properties.end(),
                         [&](const PlyProperty& p) { return p.name == name && p.list == list; });
    };
    if (e.name == "vertex" && e.count > 0 && !(has("x", false) && has("y", false) && has("z", false)))
      bad_ply(file, number, "the vertex element needs the properties x, y and z", header.warnings);
    if (e.name == "face" && e.count > 0 && !has("vertex_indices", true) && !has("vertex_index", true))
      bad_ply(file, number, "the face element needs a list property vertex_indices (or vertex_index)", header.warnings);
    if (e.name == "face" && e.count > 0 && !e.properties.front().list)
      bad_ply(file, number,
              fmt::format("the face element's property '{}' comes before its vertex list, which OpenMesh reads no "
                          "face from: put vertex_indices first",
                          e.properties.front().name),
              header.warnings);
  }
  header.end = std::uint64_t(in.tellg());
  header.differs = header.normalized != original;
  if (in_element && fixed) body_needed += count * record;
  if (kind == "ascii") {
    // Every element is a line of at least two bytes ("0\n").
    const auto header_end = std::uint64_t(in.tellg());
    const auto size = std::uint64_t(std::filesystem::file_size(file));
    if (size < header_end || (size - header_end) / 2 < total_elements)
      throw scene::SceneError(fmt::format("{}: the PLY header declares {} elements, more lines than the file can hold",
                                          file.string(), total_elements));
  } else {
    const auto header_end = std::uint64_t(in.tellg());
    const auto size = std::uint64_t(std::filesystem::file_size(file));
    if (size < header_end || size - header_end < body_needed)
      throw scene::SceneError(fmt::format("{}: the PLY body is shorter than its header's elements need ({} bytes, {} given)",
                                          file.string(), body_needed, size < header_end ? 0 : size - header_end));
  }
  return header;
}

// The body of a PLY file against its header, before OpenMesh reads it (OpenMesh trusts the list
// counts it finds there: a face of 10^9 vertices is an out-of-memory). Every record must be
// complete (an ASCII one as whitespace-separated tokens, a binary one by its types' sizes) and
// every list count a whole number in [0, kMaxPlyList]; a failure names the element, the record
// and the byte offset.
constexpr std::uint64_t kMaxPlyList = 1024;

// Whether an ASCII PLY token is one number of its type, whole: OpenMesh reads numbers with >>,
// which stops inside a token such as "1-2" and reads the rest as the next number, so the records
// after it shift and a coordinate becomes a list count (found by tests/fuzz/fuzz_mesh_import.cpp:
// an out-of-memory). Integers: an optional sign and digits; floats: also a fraction and an exponent.
bool is_ply_number(std::string_view t, bool floating) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t start = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i - start;
  };
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (!floating) return mantissa > 0 && i == t.size();
  if (i < t.size() && t[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == t.size();
}

void check_ply_body(const std::filesystem::path& file, const PlyHeader& header) {
  const std::string body = [&] {
    std::ifstream in(file, std::ios::binary);
    in.seekg(std::streamoff(header.end));
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  auto fail = [&](std::uint64_t at, const PlyElement& e, std::uint64_t record, const std::string& what) {
    throw scene::SceneError(fmt::format("{}: byte {}: element '{}' record {}: {}", file.string(), header.end + at,
                                        e.name, record, what));
  };
  std::uint64_t at = 0;
  if (header.ascii) {
    // Whitespace-separated tokens, as OpenMesh reads them.
    auto token = [&](std::uint64_t& start) -> std::string_view {
      while (at < body.size() && std::isspace(static_cast<unsigned char>(body[at]))) ++at;
      start = at;
      while (at < body.size() && !std::isspace(static_cast<unsigned char>(body[at]))) ++at;
      return std::string_view(body).substr(start, at - start);
    };
    for (const PlyElement& e : header.elements)
      for (std::uint64_t r = 0; r < e.count; ++r)
        for (const PlyProperty& p : e.properties) {
          std::uint64_t start = 0;
          std::string_view t = token(start);
          if (t.empty()) fail(start, e, r, "the file ends inside it");
          auto check_number = [&](std::string_view v) {
            if (!is_ply_number(v, p.item_float))
              fail(start, e, r, fmt::format("'{}' is not {} ({})", v.substr(0, 20), p.item_float ? "a number" : "a whole number",
                                            p.name));
          };
          if (!p.list) {
            check_number(t);
            continue;
          }
          std::uint64_t items = 0;
          if (t.size() > 6 || !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
              (items = std::stoull(std::string(t))) > kMaxPlyList)
            fail(start, e, r, fmt::format("list count '{}' is not a whole number in [0, {}]", t.substr(0, 20), kMaxPlyList));
          for (std::uint64_t k = 0; k < items; ++k) {
            const std::string_view item = token(start);
            if (item.empty()) fail(start, e, r, "the file ends inside its list");
            check_number(item);
          }
        }
    return;
  }
  const bool big_endian = header.big_endian;
  auto read_count = [&](std::uint32_t size) -> std::uint64_t {
    std::uint64_t v = 0;
    for (std::uint32_t k = 0; k < size; ++k) {
      const std::uint8_t byte = static_cast<std::uint8_t>(body[at + k]);
      v |= std::uint64_t(byte) << (8 * (big_endian ? size - 1 - k : k));
    }
    return v;
  };
  for (const PlyElement& e : header.elements)
    for (std::uint64_t r = 0; r < e.count; ++r)
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          if (body.size() - at < p.item_size) fail(at, e, r, "the file ends inside it");
          at += p.item_size;
          continue;
        }
        if (body.size() - at < p.count_size) fail(at, e, r, "the file ends inside it");
        std::uint64_t items = read_count(p.count_size);
        // A signed count type holds a negative count as a huge unsigned one: refused alike.
        if (items > kMaxPlyList) fail(at, e, r, fmt::format("list count {} is beyond {}", items, kMaxPlyList));
        at += p.count_size;
        if (body.size() - at < items * p.item_size) fail(at, e, r, "the file ends inside its list");
        at += items * p.item_size;
      }
}

// A copy of a PLY file with its header normalized, removed when this goes out of scope.
class NormalizedPly {
 public:
  NormalizedPly(const std::filesystem::path& file, const PlyHeader& header) {
    static int serial = 0;
    path_ = std::filesystem::temp_directory_path() /
            fmt::format("nusselt-ply-{}-{}.ply", static_cast<long>(::getpid()), ++serial);
    std::ifstream in(file, std::ios::binary);
    in.seekg(std::streamoff(header.end));
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out << header.normalized << in.rdbuf();
    if (!out) throw scene::SceneError(fmt::format("{}: could not write a normalized copy to {}", file.string(), path_.string()));
  }
  ~NormalizedPly() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// OpenMesh's OFF reader reserves what the counts line says (a garbage count is a 4 GB
// allocation: found by the fuzzer): the counts must fit the file, each vertex a line of at least
// 6 bytes ("0 0 0\n") and each face of at least 8 ("3 0 1 2\n").
void check_off_counts(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  static const std::regex kKeyword("(ST)?C?N?4?n?OFF[ \t]*");
  if (!std::regex_match(line, kKeyword))
    throw scene::SceneError(fmt::format("{}: not an ASCII OFF file: the first line must be the OFF keyword "
                                        "(binary OFF is not read)", file.string()));
  std::string token;
  long long counts[2] = {-1, -1};
  for (long long& c : counts) {
    while ((in >> token) && token[0] == '#') std::getline(in, token);  // comments
    const bool digits = !token.empty() && token.size() < 19 &&
                        token.find_first_not_of("0123456789") == std::string::npos;
    if (!in || !digits) throw scene::SceneError(fmt::format("{}: the OFF counts are not whole numbers", file.string()));
    c = std::stoll(token);
  }
  const auto size = std::uint64_t(std::filesystem::file_size(file));
  if (std::uint64_t(counts[0]) > size / 6 || std::uint64_t(counts[1]) > size / 8)
    throw scene::SceneError(fmt::format("{}: the OFF header declares {} vertices and {} faces, more than the file can hold",
                                        file.string(), counts[0], counts[1]));
  // OpenMesh also trusts each face's vertex count (10^20 is an out-of-memory): every face line
  // must start with a count of at most 1024 followed by that many indices below the vertex count.
  std::getline(in, line);  // the rest of the counts line
  for (long long v = 0; v < counts[0]; ++v)
    if (!std::getline(in, line)) throw scene::SceneError(fmt::format("{}: the OFF file ends in its vertices", file.string()));
  for (long long f = 0; f < counts[1]; ++f) {
    do {
      if (!std::getline(in, line)) throw scene::SceneError(fmt::format("{}: the OFF file ends in its faces", file.string()));
    } while (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t\r")] == '#');
    std::istringstream fields(line);
    long long n = -1, index = -1;
    if (!(fields >> n) || n < 3 || n > 1024)
      throw scene::SceneError(fmt::format("{}: face {} has {} vertices (3 to 1024 are read)", file.string(), f, n));
    for (long long k = 0; k < n; ++k)
      if (!(fields >> index) || index < 0 || index >= counts[0])
        throw scene::SceneError(fmt::format("{}: face {} refers to a vertex beyond the {} given", file.string(), f, counts[0]));
  }
}

// A binary STL is 80 bytes of header, a triangle count and 50 bytes per triangle; OpenMesh reads
// what the count says, so it must match the file. (ASCII STL starts with "solid".)
void check_stl_size(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[84] = {};
  in.read(head, 84);
  const auto size = std::uint64_t(std::filesystem::file_size(file));
  if (size >= 5 && std::string(head, 5) == "solid") return;
  if (size < 84) throw scene::SceneError(fmt::format("{}: too short for a binary STL ({} bytes)", file.string(), size));
  std::uint32_t count = 0;
  std::memcpy(&count, head + 80, 4);
  if (size != 84 + 50 * std::uint64_t(count))
    throw scene::SceneError(fmt::format("{}: a binary STL of {} triangles must be {} bytes, the file has {}", file.string(),
                                        count, 84 + 50 * std::uint64_t(count), size));
}

}  // namespace

ImportedMesh read_with_openmesh(const std::filesystem::path& file) {
  const MeshFileFormat format = mesh_file_format(file);
  std::unique_ptr<NormalizedPly> normalized;
  std::vector<std::string> header_warnings;
  if (format == MeshFileFormat::Ply) {
    const PlyHeader header = check_ply_header(file);
    check_ply_body(file, header);
    if (header.differs) normalized = std::make_unique<NormalizedPly>(file, header);
    header_warnings = header.warnings;
  }
  if (format == MeshFileFormat::Off) check_off_counts(file);
  if (format == MeshFileFormat::Stl) check_stl_size(file);
  TriMesh mesh;
  mesh.request_vertex_normals();
  mesh.request_vertex_colors();
  OpenMesh::IO::Options options;
  options += OpenMesh::IO::Options::VertexNormal;
  options += OpenMesh::IO::Options::VertexColor;
  // OpenMesh's PLY reader sets a face's colour through the handle of a face it may not have added
  // (colour properties before the vertex list, or a face it refuses): a heap overflow the fuzzer
  // found twice. PLY face colours are therefore not read; OFF's are.
  if (format != MeshFileFormat::Ply) {
    mesh.request_face_colors();
    options += OpenMesh::IO::Options::FaceColor;
  }
  if (!OpenMesh::IO::read_mesh(mesh, normalized ? normalized->path().string() : file.string(), options))
    throw scene::SceneError(fmt::format("{}: OpenMesh could not read it as a {} mesh", file.string(),
                                        file.extension().string()));

  ImportedMesh out;
  out.warnings = header_warnings;
  out.positions.reserve(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    out.positions.emplace_back(p[0], p[1], p[2]);
  }
  // OpenMesh's STL reader reports vertex normals but leaves them unset (STL stores facet normals
  // only, and OpenMesh's property storage is not zero-initialized): never take them from STL.
  const bool stl = format == MeshFileFormat::Stl;
  if (options.check(OpenMesh::IO::Options::VertexNormal) && !stl)
    for (const auto v : mesh.vertices()) {
      const auto n = mesh.normal(v);
      out.normals.emplace_back(n[0], n[1], n[2]);
    }
  if (options.check(OpenMesh::IO::Options::VertexColor))
    for (const auto v : mesh.vertices()) {
      const auto c = mesh.color(v);
      out.colours.emplace_back(srgb_to_linear(c[0] / 255.0f), srgb_to_linear(c[1] / 255.0f), srgb_to_linear(c[2] / 255.0f));
    }
  const bool face_colours = options.check(OpenMesh::IO::Options::FaceColor);
  std::map<std::tuple<int, int, int>, std::uint32_t> by_colour;
  for (const auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> tri{};
    int k = 0;
    for (const auto v : mesh.fv_range(f)) {
      if (k < 3) tri[k] = static_cast<std::uint32_t>(v.idx());
      ++k;
    }
    if (k != 3) continue;  // a TriMesh has triangles only; be safe anyway
    std::uint32_t material = 0;
    if (face_colours) {
      const auto c = mesh.color(f);
      const auto key = std::make_tuple(int(c[0]), int(c[1]), int(c[2]));
      auto [it, added] = by_colour.emplace(key, static_cast<std::uint32_t>(by_colour.size()));
      if (added) {
        scene::Material m;
        m.id = fmt::format("colour_{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
        // OBJ's Kd is a linear reflectance, quantized to 8 bits by OpenMesh.
        m.albedo = glm::vec3(c[0], c[1], c[2]) / 255.0f;
        out.materials.push_back(m);
      }
      material = it->second;
    }
    out.triangles.push_back(tri);
    out.triangle_materials.push_back(material);
  }
  if (out.materials.empty()) {
    scene::Material m;
    m.id = "default";
    out.materials.push_back(m);
  }
  return out;
}

}  // namespace nusselt::content
