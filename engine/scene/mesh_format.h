// The binary mesh set: three files that together hold one Mesh (engine/scene/mesh-format.md).
//
//   NAME.numeta           materials, bounds, counts, units, source, and the names, sizes and
//                         CRC-32s of the other two files (what a scene file or a user names)
//   NAME.CRC.nupoints     the shared point table: position, normal, colour, material per point
//   NAME.CRC.nulod        per level: triangles into the point table, child ranges, threshold, error
//                         (CRC: the file's own CRC-32 in eight lowercase hex digits)
//
// Every file starts with an 8-byte magic and a u32 version; all numbers are little-endian; the
// exact layout is in engine/scene/mesh-format.md. Readers check every count, offset and index against
// the file size and against the other files, and every invariant of validate(Mesh), and throw a
// SceneError naming the file, the byte offset and what was wrong: they never read out of bounds
// and never allocate more than the file's size justifies. Writers write each file atomically
// (io/atomic_file.h), the data files under names of their own and the metadata last: its rename
// is the commit point, so an interrupted write leaves the previous set loadable as it was.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

#include "engine/scene/mesh.h"

namespace nusselt::scene {

inline constexpr std::uint32_t kMeshFormatVersion = 4;
inline constexpr std::string_view kPointsExtension = ".nupoints";
inline constexpr std::string_view kLodExtension = ".nulod";
inline constexpr std::string_view kMetaExtension = ".numeta";

// The three files' bytes, and the names the metadata gives the other two.
struct MeshSetBytes {
  std::string meta, points, lod;
  std::string points_file, lod_file;
};

// What the metadata file says about the set (decoded before the other two are read).
struct MeshMeta {
  std::string name, source;
  std::string points_file, lod_file;  // plain file names in the metadata file's folder
  std::uint64_t points_bytes = 0, lod_bytes = 0;
  std::uint32_t points_crc32 = 0, lod_crc32 = 0;
  std::uint32_t point_count = 0, level_count = 0;
  std::uint64_t triangle_count = 0;  // over all levels
  float metres_per_unit = 1.0f;      // positions and distances are multiplied by this on reading
  Bounds bounds;                     // of the positions as stored (before scaling)
  std::vector<Material> materials;
};

// Encoding: `base_name` is the file name stem the metadata refers to ("terrain" gives
// terrain.1a2b3c4d.nupoints and terrain.5e6f7a8b.nulod). Throws SceneError if the mesh fails
// validate(Mesh).
MeshSetBytes encode_mesh_set(const Mesh& mesh, const std::string& base_name);

// Decoding of each file on its own; `label` names it in messages.
MeshMeta decode_mesh_meta(std::string_view bytes, const std::string& label);
MeshPoints decode_mesh_points(std::string_view bytes, std::uint32_t material_count, const std::string& label);
std::vector<LodLevel> decode_mesh_lod(std::string_view bytes, std::uint32_t point_count,
                                      std::uint32_t material_count, const std::string& label);
// All three together, with the cross-checks (sizes, checksums, counts, bounds, invariants).
Mesh decode_mesh_set(const MeshSetBytes& bytes, const std::string& label);

// A data file's name: BASE.CRC.EXTENSION.
std::string mesh_data_file_name(const std::string& base_name, std::uint32_t crc32, std::string_view extension);

// Files: `meta_path` is NAME.numeta; the other two go beside it. After the metadata is renamed
// into place, the set's data files it no longer names and temporaries left by writers that are
// gone (a killed import) are removed.
void write_mesh_set(const Mesh& mesh, const std::filesystem::path& meta_path);
Mesh read_mesh_set(const std::filesystem::path& meta_path);

}  // namespace nusselt::scene
