// Encoding and validated decoding of the binary mesh set (layout: engine/scene/mesh-format.md).
#include "engine/scene/mesh_format.h"
#include "engine/scene/scene_json.h"

#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "engine/io/atomic_file.h"
#include "engine/io/byte_cursor.h"
#include "engine/io/crc32.h"
#include "engine/scene/scene_error.h"

namespace nusselt::scene {
namespace {

using io::ByteCursor;
using io::ByteWriter;

constexpr char kPointsMagic[8] = {'N', 'U', 'S', 'P', 'N', 'T', '\r', '\n'};
constexpr char kLodMagic[8] = {'N', 'U', 'S', 'L', 'O', 'D', '\r', '\n'};
constexpr char kMetaMagic[8] = {'N', 'U', 'S', 'M', 'E', 'T', '\r', '\n'};
constexpr std::uint32_t kPointRecordBytes = 40;  // position, normal, colour (3 x vec3), material
constexpr std::uint32_t kLevelRecordBytes = 24;
constexpr std::uint32_t kTriangleRecordBytes = 16;
constexpr std::uint32_t kChildRecordBytes = 8;
constexpr std::size_t kMaxString = 4096;
constexpr std::uint32_t kMaxMaterials = 65536;
constexpr std::size_t kMaxMetaBytes = std::size_t(16) << 20;
constexpr std::size_t kMaxDataBytes = std::size_t(8) << 30;

using io::crc32_of;

void write_header(ByteWriter& w, const char (&magic)[8]) {
  w.raw(magic, 8);
  w.u32(kMeshFormatVersion);
}

void read_header(ByteCursor& in, const char (&magic)[8], std::string_view kind) {
  std::string_view m = in.bytes(8, "magic number");
  if (m != std::string_view(magic, 8))
    throw SceneError(fmt::format("{}: not a Nusselt {} file (wrong magic number)", in.label(), kind));
  const std::uint32_t version = in.u32("format version");
  if (version != kMeshFormatVersion)
    throw SceneError(fmt::format("{}: format version {}, this build reads version {}", in.label(), version,
                                 kMeshFormatVersion));
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A file name the metadata may refer to: no folders, so a set cannot point outside its folder.
void check_plain_name(ByteCursor& in, const std::string& name, std::string_view what) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
      name.find('\\') != std::string::npos)
    in.fail(what, fmt::format("'{}' is not a plain file name", name));
}

}  // namespace

// ---- Encoding -------------------------------------------------------------------------------
MeshSetBytes encode_mesh_set(const Mesh& mesh, const std::string& base_name) {
  if (std::string why = validate(mesh); !why.empty())
    throw SceneError(fmt::format("mesh '{}' cannot be written: {}", mesh.name, why));
  MeshSetBytes out;

  ByteWriter points;
  write_header(points, kPointsMagic);
  points.u32(static_cast<std::uint32_t>(mesh.points.size()));
  points.u32(kPointRecordBytes);
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    points.vec3(mesh.points.positions[i]);
    points.vec3(mesh.points.normals[i]);
    points.vec3(mesh.points.colours[i]);
    points.u32(mesh.points.materials[i]);
  }
  out.points = std::move(points.bytes());

  ByteWriter lod;
  write_header(lod, kLodMagic);
  lod.u32(static_cast<std::uint32_t>(mesh.levels.size()));
  lod.u32(static_cast<std::uint32_t>(mesh.points.size()));
  lod.u32(static_cast<std::uint32_t>(mesh.materials.size()));
  for (const LodLevel& level : mesh.levels) {
    lod.u32(static_cast<std::uint32_t>(level.triangles.size()));
    lod.u32(0);  // flags, reserved
    lod.f32(level.distance_threshold);
    lod.f32(level.geometric_error);
    lod.f32(level.shading_error);
    lod.f32(level.lighting_distance);
  }
  for (const LodLevel& level : mesh.levels)
    for (const MeshTriangle& t : level.triangles) lod.u32(t.v[0]), lod.u32(t.v[1]), lod.u32(t.v[2]), lod.u32(t.material);
  for (const LodLevel& level : mesh.levels)
    for (const ChildRange& c : level.children) lod.u32(c.first), lod.u32(c.count);
  out.lod = std::move(lod.bytes());

  ByteWriter meta;
  write_header(meta, kMetaMagic);
  meta.string(mesh.name);
  meta.string(mesh.source);
  const std::uint32_t points_crc = crc32_of(out.points), lod_crc = crc32_of(out.lod);
  out.points_file = mesh_data_file_name(base_name, points_crc, kPointsExtension);
  out.lod_file = mesh_data_file_name(base_name, lod_crc, kLodExtension);
  meta.string(out.points_file);
  meta.string(out.lod_file);
  meta.u64(out.points.size());
  meta.u32(points_crc);
  meta.u64(out.lod.size());
  meta.u32(lod_crc);
  meta.u32(static_cast<std::uint32_t>(mesh.points.size()));
  meta.u32(static_cast<std::uint32_t>(mesh.levels.size()));
  meta.u64(mesh.triangle_count());
  meta.f32(1.0f);  // metres per unit: the writer always stores metres
  const Bounds b = mesh.bounds();
  meta.vec3(b.min);
  meta.vec3(b.max);
  meta.u32(static_cast<std::uint32_t>(mesh.materials.size()));
  for (const Material& m : mesh.materials) {
    meta.string(m.id);
    meta.u32(static_cast<std::uint32_t>(m.kind));
    meta.vec3(m.albedo);
    meta.vec3(m.emission);
    meta.f32(m.param);
    meta.vec3(m.reflectance);
    meta.f32(m.ior);
    meta.string(m.texture ? texture_to_json_text(*m.texture) : std::string());
  }
  out.meta = std::move(meta.bytes());
  return out;
}

// ---- Decoding -------------------------------------------------------------------------------
MeshMeta decode_mesh_meta(std::string_view bytes, const std::string& label) try {
  ByteCursor in(bytes, label);
  read_header(in, kMetaMagic, "mesh metadata");
  MeshMeta meta;
  meta.name = in.string("mesh name", kMaxString);
  meta.source = in.string("source", kMaxString);
  meta.points_file = in.string("points file name", kMaxString);
  check_plain_name(in, meta.points_file, "points file name");
  meta.lod_file = in.string("LOD file name", kMaxString);
  check_plain_name(in, meta.lod_file, "LOD file name");
  meta.points_bytes = in.u64("points file size");
  meta.points_crc32 = in.u32("points file CRC-32");
  meta.lod_bytes = in.u64("LOD file size");
  meta.lod_crc32 = in.u32("LOD file CRC-32");
  meta.point_count = in.u32("point count");
  meta.level_count = in.u32("level count");
  if (meta.level_count == 0 || meta.level_count > NU_MAX_LOD_LEVELS)
    in.fail("level count", fmt::format("{} levels, expected 1 to {}", meta.level_count, NU_MAX_LOD_LEVELS));
  meta.triangle_count = in.u64("triangle count");
  meta.metres_per_unit = in.f32("metres per unit");
  if (!(std::isfinite(meta.metres_per_unit) && meta.metres_per_unit > 0))
    in.fail("metres per unit", fmt::format("{} is not a positive finite scale", meta.metres_per_unit));
  meta.bounds.min = in.vec3("bounds minimum");
  meta.bounds.max = in.vec3("bounds maximum");
  meta.bounds.empty = meta.point_count == 0;
  if (!finite(meta.bounds.min) || !finite(meta.bounds.max)) in.fail("bounds", "not finite");
  const std::uint32_t material_count = in.u32("material count");
  if (material_count > kMaxMaterials)
    in.fail("material count", fmt::format("{} materials, at most {}", material_count, kMaxMaterials));
  // Each material takes at least 56 bytes: refuse counts the file cannot hold before allocating.
  if (std::uint64_t(material_count) * 56 > in.remaining())
    in.fail("material count", fmt::format("the data ends early: {} materials cannot fit in the {} bytes left",
                                          material_count, in.remaining()));
  for (std::uint32_t i = 0; i < material_count; ++i) {
    const std::string what = fmt::format("material {}", i);
    Material m;
    m.id = in.string(what + " id", kMaxString);
    const std::uint32_t kind = in.u32(what + " kind");
    if (kind > NU_MATERIAL_ATMOSPHERE) in.fail(what + " kind", fmt::format("unknown kind {}", kind));
    m.kind = static_cast<MaterialKind>(kind);
    m.albedo = in.vec3(what + " albedo");
    m.emission = in.vec3(what + " emission");
    m.param = in.f32(what + " parameter");
    m.reflectance = in.vec3(what + " reflectance");
    m.ior = in.f32(what + " ior");
    const std::string texture = in.string(what + " texture", kMaxString);
    if (!texture.empty()) m.texture = parse_texture_json_text(texture, fmt::format("{}: {} texture", in.label(), what));
    if (std::string why = validate(m); !why.empty()) in.fail(what, why);
    for (const Material& other : meta.materials)
      if (other.id == m.id) in.fail(what + " id", fmt::format("'{}' is defined twice", m.id));
    meta.materials.push_back(std::move(m));
  }
  in.expect_end();
  return meta;
} catch (const io::ByteCursorError& e) {
  throw SceneError(e.what());  // a mesh file's bytes are scene input
}

MeshPoints decode_mesh_points(std::string_view bytes, std::uint32_t material_count, const std::string& label) try {
  ByteCursor in(bytes, label);
  read_header(in, kPointsMagic, "mesh points");
  const std::uint32_t count = in.u32("point count");
  const std::uint32_t record = in.u32("point record size");
  if (record != kPointRecordBytes)
    in.fail("point record size", fmt::format("{} bytes, version {} has {}", record, kMeshFormatVersion, kPointRecordBytes));
  if (std::uint64_t(count) * kPointRecordBytes != in.remaining())
    in.fail("point count", fmt::format("{} points need {} bytes of records, the file has {}", count,
                                       std::uint64_t(count) * kPointRecordBytes, in.remaining()));
  MeshPoints points;
  points.positions.reserve(count);
  points.normals.reserve(count);
  points.colours.reserve(count);
  points.materials.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const glm::vec3 p = in.vec3("point position"), n = in.vec3("point normal"), c = in.vec3("point colour");
    const std::uint32_t m = in.u32("point material");
    // Report the record's own offset, not the cursor's (which is past it).
    auto bad = [&](const std::string& message) {
      throw SceneError(fmt::format("{}: byte {}: point {}: {}", label, in.offset() - kPointRecordBytes, i, message));
    };
    if (!finite(p)) bad("position is not finite");
    if (!finite(n) || std::abs(std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z) - 1.0f) > 1e-3f)
      bad("normal is not of unit length");
    if (!finite(c) || c.x < 0 || c.y < 0 || c.z < 0) bad("colour is not finite and >= 0");
    if (m >= material_count) bad(fmt::format("material {} but the set has {} materials", m, material_count));
    points.add(p, n, m, c);
  }
  return points;
} catch (const io::ByteCursorError& e) {
  throw SceneError(e.what());  // a mesh file's bytes are scene input
}

std::vector<LodLevel> decode_mesh_lod(std::string_view bytes, std::uint32_t point_count, std::uint32_t material_count,
                                      const std::string& label) try {
  ByteCursor in(bytes, label);
  read_header(in, kLodMagic, "mesh LOD");
  const std::uint32_t level_count = in.u32("level count");
  if (level_count == 0 || level_count > NU_MAX_LOD_LEVELS)
    in.fail("level count", fmt::format("{} levels, expected 1 to {}", level_count, NU_MAX_LOD_LEVELS));
  const std::uint32_t points = in.u32("point count");
  if (points != point_count)
    in.fail("point count", fmt::format("{} points, but the points file has {}", points, point_count));
  const std::uint32_t materials = in.u32("material count");
  if (materials != material_count)
    in.fail("material count", fmt::format("{} materials, but the metadata has {}", materials, material_count));

  if (std::uint64_t(level_count) * kLevelRecordBytes > in.remaining())
    in.fail("level table", fmt::format("the data ends early: {} levels need {} bytes, {} left", level_count,
                                       std::uint64_t(level_count) * kLevelRecordBytes, in.remaining()));
  std::vector<LodLevel> levels(level_count);
  std::vector<std::uint32_t> counts(level_count);
  std::uint64_t payload = 0;
  for (std::uint32_t l = 0; l < level_count; ++l) {
    const std::string what = fmt::format("level {}", l);
    counts[l] = in.u32(what + " triangle count");
    if (in.u32(what + " flags") != 0) in.fail(what + " flags", "reserved, must be 0");
    levels[l].distance_threshold = in.f32(what + " distance threshold");
    levels[l].geometric_error = in.f32(what + " geometric error");
    levels[l].shading_error = in.f32(what + " shading error");
    levels[l].lighting_distance = in.f32(what + " lighting distance");
    if (!std::isfinite(levels[l].distance_threshold) || levels[l].distance_threshold < 0 ||
        !std::isfinite(levels[l].geometric_error) || levels[l].geometric_error < 0 ||
        !std::isfinite(levels[l].shading_error) || levels[l].shading_error < 0 ||
        !std::isfinite(levels[l].lighting_distance) || levels[l].lighting_distance < 0)
      in.fail(what, "distance threshold, geometric and shading error and lighting distance must be finite and >= 0");
    payload += std::uint64_t(counts[l]) * kTriangleRecordBytes;
    if (l + 1 < level_count) payload += std::uint64_t(counts[l]) * kChildRecordBytes;
  }
  // The counts must account for the file exactly before anything is allocated from them.
  if (payload != in.remaining())
    in.fail("level table", fmt::format("the triangle counts need {} bytes of records, the file has {}", payload,
                                       in.remaining()));
  for (std::uint32_t l = 0; l < level_count; ++l) {
    levels[l].triangles.resize(counts[l]);
    for (std::uint32_t t = 0; t < counts[l]; ++t) {
      MeshTriangle& tri = levels[l].triangles[t];
      for (std::uint32_t& v : tri.v) {
        v = in.u32("triangle point index");
        if (v >= point_count)
          in.fail("triangle point index",
                  fmt::format("level {} triangle {}: point {} but the set has {} points", l, t, v, point_count));
      }
      tri.material = in.u32("triangle material");
      if (tri.material >= material_count)
        in.fail("triangle material", fmt::format("level {} triangle {}: material {} but the set has {} materials", l, t,
                                                 tri.material, material_count));
    }
  }
  for (std::uint32_t l = 0; l + 1 < level_count; ++l) {
    levels[l].children.resize(counts[l]);
    for (std::uint32_t t = 0; t < counts[l]; ++t) {
      ChildRange& c = levels[l].children[t];
      c.first = in.u32("child range start");
      c.count = in.u32("child range length");
      if (c.count == 0 || std::uint64_t(c.first) + c.count > counts[l + 1])
        in.fail("child range", fmt::format("level {} triangle {}: children [{}, {}) are empty or beyond the {} "
                                           "triangles of level {}",
                                           l, t, c.first, std::uint64_t(c.first) + c.count, counts[l + 1], l + 1));
    }
  }
  in.expect_end();
  return levels;
} catch (const io::ByteCursorError& e) {
  throw SceneError(e.what());  // a mesh file's bytes are scene input
}

namespace {

// The points and LOD files of a set whose metadata is decoded already, cross-checked with it.
Mesh decode_data(const MeshMeta& meta, const MeshSetBytes& bytes, const std::string& label) {
  const std::string points_label = label + " -> " + meta.points_file;
  const std::string lod_label = label + " -> " + meta.lod_file;
  if (bytes.points.size() != meta.points_bytes)
    throw SceneError(fmt::format("{}: {} bytes, the metadata says {} (truncated or from another set)", points_label,
                                 bytes.points.size(), meta.points_bytes));
  if (crc32_of(bytes.points) != meta.points_crc32)
    throw SceneError(fmt::format("{}: CRC-32 {:08x}, the metadata says {:08x} (corrupt or from another set)",
                                 points_label, crc32_of(bytes.points), meta.points_crc32));
  if (bytes.lod.size() != meta.lod_bytes)
    throw SceneError(fmt::format("{}: {} bytes, the metadata says {} (truncated or from another set)", lod_label,
                                 bytes.lod.size(), meta.lod_bytes));
  if (crc32_of(bytes.lod) != meta.lod_crc32)
    throw SceneError(fmt::format("{}: CRC-32 {:08x}, the metadata says {:08x} (corrupt or from another set)", lod_label,
                                 crc32_of(bytes.lod), meta.lod_crc32));

  const auto material_count = static_cast<std::uint32_t>(meta.materials.size());
  Mesh mesh;
  mesh.name = meta.name;
  mesh.source = meta.source;
  mesh.materials = meta.materials;
  mesh.points = decode_mesh_points(bytes.points, material_count, points_label);
  if (mesh.points.size() != meta.point_count)
    throw SceneError(fmt::format("{}: {} points, the metadata says {}", points_label, mesh.points.size(), meta.point_count));
  mesh.levels = decode_mesh_lod(bytes.lod, meta.point_count, material_count, lod_label);
  if (mesh.levels.size() != meta.level_count || mesh.triangle_count() != meta.triangle_count)
    throw SceneError(fmt::format("{}: {} levels and {} triangles, the metadata says {} and {}", lod_label,
                                 mesh.levels.size(), mesh.triangle_count(), meta.level_count, meta.triangle_count));
  if (!(mesh.bounds() == meta.bounds))
    throw SceneError(fmt::format("{}: the points' bounds differ from the metadata's", label));
  if (std::string why = validate(mesh); !why.empty()) throw SceneError(fmt::format("{}: {}", label, why));
  if (meta.metres_per_unit != 1.0f) {
    for (glm::vec3& p : mesh.points.positions) p *= meta.metres_per_unit;
    for (LodLevel& level : mesh.levels) {
      level.distance_threshold *= meta.metres_per_unit;
      level.geometric_error *= meta.metres_per_unit;
      level.shading_error *= meta.metres_per_unit;
    }
    for (const glm::vec3& p : mesh.points.positions)
      if (!finite(p)) throw SceneError(fmt::format("{}: positions overflow when scaled to metres", label));
  }
  return mesh;
}

}  // namespace

Mesh decode_mesh_set(const MeshSetBytes& bytes, const std::string& label) {
  return decode_data(decode_mesh_meta(bytes.meta, label), bytes, label);
}

// ---- Files ----------------------------------------------------------------------------------
std::string mesh_data_file_name(const std::string& base_name, std::uint32_t crc32, std::string_view extension) {
  return fmt::format("{}.{:08x}{}", base_name, crc32, extension);
}

namespace {

// What a file name in a mesh set's folder is to the set with stem `base`.
enum class SetFile { kOther, kData, kTemporary };

bool is_data_suffix(std::string_view rest) {
  // What follows "BASE.": "nupoints" (sets written before data files were named by their
  // checksums) or "XXXXXXXX.nupoints" with eight lowercase hex digits; likewise for .nulod.
  for (std::string_view ext : {kPointsExtension, kLodExtension}) {
    if (rest == ext.substr(1)) return true;
    const auto lower_hex = [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); };
    if (rest.size() == 8 + ext.size() && rest.substr(8) == ext && std::all_of(rest.begin(), rest.begin() + 8, lower_hex))
      return true;
  }
  return false;
}

// A temporary of io::write_file_atomically is TARGET.tmp.PID; `pid` receives the PID.
SetFile classify(const std::string& name, const std::string& base, long& pid) {
  if (name.size() <= base.size() + 1 || name.compare(0, base.size() + 1, base + ".") != 0) return SetFile::kOther;
  std::string_view rest = std::string_view(name).substr(base.size() + 1);
  if (const std::size_t tmp = rest.rfind(".tmp."); tmp != std::string_view::npos) {
    const std::string_view digits = rest.substr(tmp + 5);
    const std::string_view target = rest.substr(0, tmp);
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (digits.empty() || digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), digit)) return SetFile::kOther;
    if (target != kMetaExtension.substr(1) && !is_data_suffix(target)) return SetFile::kOther;
    pid = std::stol(std::string(digits));
    return SetFile::kTemporary;
  }
  return is_data_suffix(rest) ? SetFile::kData : SetFile::kOther;
}

bool process_is_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// Removes, from the set `base` in `folder`, the temporaries whose writer is gone and, when `keep`
// is given, the data files the committed metadata no longer names. Failures are ignored: a
// leftover file is harmless, and the set itself is already committed.
void remove_stale_files(const std::filesystem::path& folder, const std::string& base, const std::set<std::string>* keep) {
  std::error_code ec;
  std::vector<std::filesystem::path> doomed;
  for (std::filesystem::directory_iterator it(folder.empty() ? "." : folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    long pid = 0;
    switch (classify(name, base, pid)) {
      case SetFile::kTemporary:
        if (!process_is_alive(pid)) doomed.push_back(it->path());
        break;
      case SetFile::kData:
        if (keep && !keep->count(name)) doomed.push_back(it->path());
        break;
      case SetFile::kOther:
        break;
    }
  }
  for (const std::filesystem::path& p : doomed) std::filesystem::remove(p, ec);
}

}  // namespace

void write_mesh_set(const Mesh& mesh, const std::filesystem::path& meta_path) {
  if (meta_path.extension() != kMetaExtension)
    throw SceneError(fmt::format("{}: a mesh set's metadata file must end in {}", meta_path.string(), kMetaExtension));
  const std::string base = meta_path.stem().string();
  const MeshSetBytes bytes = encode_mesh_set(mesh, base);
  const std::filesystem::path folder = meta_path.parent_path();
  remove_stale_files(folder, base, nullptr);  // what a killed writer left
  // The data files have names of their own (their checksums), so writing them leaves the
  // previous set whole; the metadata's rename is the one step that switches to the new set.
  io::write_file_atomically(folder / bytes.points_file, bytes.points);
  io::write_file_atomically(folder / bytes.lod_file, bytes.lod);
  io::write_file_atomically(meta_path, bytes.meta);
  const std::set<std::string> keep = {bytes.points_file, bytes.lod_file};
  remove_stale_files(folder, base, &keep);
}

Mesh read_mesh_set(const std::filesystem::path& meta_path) {
  const std::string label = meta_path.string();
  MeshSetBytes bytes;
  MeshMeta meta;
  try {
    bytes.meta = io::read_file(meta_path, kMaxMetaBytes);
    meta = decode_mesh_meta(bytes.meta, label);
    const std::filesystem::path folder = meta_path.parent_path();
    // The metadata's sizes bound what is read: a larger file is refused before it is loaded.
    bytes.points = io::read_file(folder / meta.points_file, std::min<std::uint64_t>(meta.points_bytes, kMaxDataBytes));
    bytes.lod = io::read_file(folder / meta.lod_file, std::min<std::uint64_t>(meta.lod_bytes, kMaxDataBytes));
  } catch (const io::IoError& e) {
    throw SceneError(e.what());
  }
  return decode_data(meta, bytes, label);
}

}  // namespace nusselt::scene
