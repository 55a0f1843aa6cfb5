// The binary mesh set: exact round trips, and a clear error (never a crash or an out-of-bounds
// read) for every kind of damage: truncation at any byte, flipped bits, wrong magic or version,
// counts that disagree, indices out of range, broken LOD links; atomic writing.
#include <zlib.h>

#include <unistd.h>

#include <fstream>
#include <set>

#include <fmt/format.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/io/atomic_file.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/mesh_format.h"
#include "engine/scene/procedural.h"
#include "tests/cpp/scene/scene_test_util.h"

namespace nusselt::scene {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A terrain with three levels (small, so that every byte can be cut).
Mesh small_terrain() {
  Mesh m = generate("heightfield", ParamSet{{"size", 100.0}, {"base_cells", 2.0}, {"levels", 3.0},
                                            {"material", std::string("ground")}});
  m.name = "terrain";
  m.points.colours[3] = glm::vec3(0.5f, 0.25f, 1.0f);
  // The tracer's fields (format version 2): reflectance and a nested texture.
  m.materials[0].reflectance = glm::vec3(0.125f, 0.25f, 0.0f);
  m.levels[0].lighting_distance = 12.5f;  // format version 4
  auto checker = std::make_shared<Texture>();
  checker->kind = Texture::Kind::Checker;
  checker->size = 0.75f;
  auto even = std::make_shared<Texture>(), odd = std::make_shared<Texture>();
  even->colour = glm::vec3(0.5f);
  odd->kind = Texture::Kind::Image;
  odd->file = "/textures/rock.png";
  odd->axis = 2;
  odd->scale = glm::vec2(3.0f, 0.5f);
  checker->even = even;
  checker->odd = odd;
  m.materials[0].texture = checker;
  return m;
}

void put_u32(std::string& bytes, std::size_t offset, std::uint32_t v) { std::memcpy(&bytes[offset], &v, 4); }

TEST(MeshFormat, RoundTripsEveryFieldExactly) {
  const Mesh m = small_terrain();
  ASSERT_EQ(m.levels.size(), 3u);
  const MeshSetBytes bytes = encode_mesh_set(m, "terrain");
  test::expect_same_mesh(m, decode_mesh_set(bytes, "terrain.numeta"));
  // Sizes follow the documented layout (engine/scene/mesh-format.md).
  EXPECT_EQ(bytes.points.size(), 20 + 40 * m.points.size());
  EXPECT_EQ(bytes.lod.size(), 24 + 24 * 3 + 16 * m.triangle_count() + 8 * (m.levels[0].triangles.size() + m.levels[1].triangles.size()));
}

std::set<std::string> file_names(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

void write_bytes(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(MeshFormat, FilesRoundTripAndWritingLeavesNoTemporaries) {
  test::TempDir dir;
  const Mesh m = small_terrain();
  write_mesh_set(m, dir.path() / "terrain.numeta");
  test::expect_same_mesh(m, read_mesh_set(dir.path() / "terrain.numeta"));
  const MeshSetBytes bytes = encode_mesh_set(m, "terrain");
  const MeshMeta meta = decode_mesh_meta(bytes.meta, "terrain.numeta");
  EXPECT_EQ(meta.points_file, fmt::format("terrain.{:08x}.nupoints", crc32(0, reinterpret_cast<const Bytef*>(bytes.points.data()), uInt(bytes.points.size()))));
  EXPECT_EQ(meta.lod_file, mesh_data_file_name("terrain", meta.lod_crc32, kLodExtension));
  EXPECT_EQ(file_names(dir.path()), (std::set<std::string>{"terrain.numeta", meta.points_file, meta.lod_file}));
  EXPECT_THAT([&] { write_mesh_set(m, dir.path() / "terrain.json"); },
              ThrowsMessage<SceneError>(HasSubstr("must end in .numeta")));
}

// The writer's only steps that change what is on disk are three renames and the clean-up after
// the last. Replaying each prefix of them (and what a killed writer leaves: partial temporaries)
// shows the previous set loading unchanged until the metadata's rename, and the new one after it.
TEST(MeshFormat, AnInterruptedRewriteLeavesThePreviousSetLoadable) {
  test::TempDir dir;
  const std::filesystem::path meta_path = dir.path() / "terrain.numeta";
  const Mesh old_mesh = small_terrain();
  Mesh new_mesh = old_mesh;
  new_mesh.points.colours[0] = glm::vec3(0.125f);
  new_mesh.levels.back().distance_threshold *= 0.5f;
  write_mesh_set(old_mesh, meta_path);

  const MeshSetBytes next = encode_mesh_set(new_mesh, "terrain");
  const MeshMeta next_meta = decode_mesh_meta(next.meta, "next");
  const std::string dead = ".tmp.999999999";  // above any pid_max: no such process
  write_bytes(dir.path() / (next_meta.points_file + dead), next.points.substr(0, next.points.size() / 2));
  test::expect_same_mesh(old_mesh, read_mesh_set(meta_path));
  io::write_file_atomically(dir.path() / next_meta.points_file, next.points);
  test::expect_same_mesh(old_mesh, read_mesh_set(meta_path));
  io::write_file_atomically(dir.path() / next_meta.lod_file, next.lod);
  write_bytes(dir.path() / ("terrain.numeta" + dead), next.meta.substr(0, 10));
  test::expect_same_mesh(old_mesh, read_mesh_set(meta_path));

  // Files of other sets, a live writer's temporary and the unhashed data of an older writer.
  const std::string live = fmt::format("terrain.numeta.tmp.{}", ::getppid());  // not ours: ours is the writer's
  for (const char* name : {"terrain2.numeta", "terrain2.nupoints", "terrain.12345678.nupoints.bak", "terrain.xyz"})
    write_bytes(dir.path() / name, "other");
  write_bytes(dir.path() / live, "being written");
  write_bytes(dir.path() / "terrain.nupoints", "older writer");

  write_mesh_set(new_mesh, meta_path);
  test::expect_same_mesh(new_mesh, read_mesh_set(meta_path));
  EXPECT_EQ(file_names(dir.path()),
            (std::set<std::string>{"terrain.numeta", next_meta.points_file, next_meta.lod_file, live, "terrain2.numeta",
                                   "terrain2.nupoints", "terrain.12345678.nupoints.bak", "terrain.xyz"}));
}

// Sets written before data files were named by their checksums (NAME.nupoints) still load.
TEST(MeshFormat, SetsWithUnhashedDataNamesLoad) {
  test::TempDir dir;
  const Mesh m = small_terrain();
  write_mesh_set(m, dir.path() / "terrain.numeta");
  const MeshMeta meta = decode_mesh_meta(io::read_file(dir.path() / "terrain.numeta", 1 << 20), "m");
  std::filesystem::rename(dir.path() / meta.points_file, dir.path() / "terrain.nupoints");
  std::filesystem::rename(dir.path() / meta.lod_file, dir.path() / "terrain.nulod");
  std::string old_meta = io::read_file(dir.path() / "terrain.numeta", 1 << 20);
  for (const std::string& name : {meta.points_file, meta.lod_file}) {
    const std::string unhashed = "terrain" + name.substr(name.rfind('.'));
    // Strings are a u32 length and the bytes: rewrite the name and its length in place.
    const std::size_t at = old_meta.find(name);
    ASSERT_NE(at, std::string::npos);
    const std::uint32_t length = static_cast<std::uint32_t>(unhashed.size());
    old_meta.replace(at - 4, 4 + name.size(), std::string(reinterpret_cast<const char*>(&length), 4) + unhashed);
  }
  write_bytes(dir.path() / "terrain.numeta", old_meta);
  test::expect_same_mesh(m, read_mesh_set(dir.path() / "terrain.numeta"));
}

TEST(MeshFormat, EveryTruncationOfEveryFileIsAClearError) {
  const MeshSetBytes good = encode_mesh_set(small_terrain(), "terrain");
  for (std::string MeshSetBytes::*file : {&MeshSetBytes::meta, &MeshSetBytes::points, &MeshSetBytes::lod}) {
    for (std::size_t cut = 0; cut < (good.*file).size(); ++cut) {
      MeshSetBytes bad = good;
      (bad.*file).resize(cut);
      try {
        decode_mesh_set(bad, "terrain.numeta");
        ADD_FAILURE() << "no error for a file cut at byte " << cut;
      } catch (const SceneError& e) {
        // Either the file's own reader finds it short, or the metadata's size check does.
        EXPECT_THAT(e.what(), ::testing::AnyOf(HasSubstr("ends early"), HasSubstr("the metadata says"),
                                               HasSubstr("wrong magic number")))
            << e.what();
      }
    }
  }
}

TEST(MeshFormat, FlippedBitsAreCaughtByTheChecksums) {
  const MeshSetBytes good = encode_mesh_set(small_terrain(), "terrain");
  for (std::size_t at : {std::size_t(0), std::size_t(17), good.points.size() / 2, good.points.size() - 1}) {
    MeshSetBytes bad = good;
    bad.points[at] ^= 0x10;
    EXPECT_THAT([&] { decode_mesh_set(bad, "t.numeta"); },
                ThrowsMessage<SceneError>(HasSubstr(fmt::format("t.numeta -> terrain.{:08x}.nupoints: CRC-32", crc32(0, reinterpret_cast<const Bytef*>(good.points.data()), uInt(good.points.size()))))));
  }
  MeshSetBytes bad = good;
  bad.lod[bad.lod.size() - 3] ^= 1;
  EXPECT_THAT([&] { decode_mesh_set(bad, "t.numeta"); }, ThrowsMessage<SceneError>(HasSubstr(".nulod: CRC-32")));
}

TEST(MeshFormat, HeadersAreChecked) {
  const MeshSetBytes good = encode_mesh_set(small_terrain(), "terrain");
  std::string meta = good.meta;
  meta[0] = 'X';
  EXPECT_THAT([&] { decode_mesh_meta(meta, "m"); }, ThrowsMessage<SceneError>(HasSubstr("m: not a Nusselt mesh metadata file")));
  meta = good.meta;
  put_u32(meta, 8, 7);
  EXPECT_THAT([&] { decode_mesh_meta(meta, "m"); },
              ThrowsMessage<SceneError>(HasSubstr("m: format version 7, this build reads version 4")));
  EXPECT_THAT([&] { decode_mesh_points(good.lod, 1, "p"); }, ThrowsMessage<SceneError>(HasSubstr("not a Nusselt mesh points file")));
  std::string points = good.points;
  put_u32(points, 12, 1000000);  // point count
  EXPECT_THAT([&] { decode_mesh_points(points, 1, "p"); },
              ThrowsMessage<SceneError>(HasSubstr("p: byte 20: point count: 1000000 points need 40000000 bytes")));
  // Trailing bytes are refused too.
  EXPECT_THAT([&] { decode_mesh_meta(good.meta + "x", "m"); }, ThrowsMessage<SceneError>(HasSubstr("1 bytes follow the last field")));
}

TEST(MeshFormat, IndicesAndMaterialsOutOfRangeAreRefused) {
  const Mesh m = small_terrain();
  const MeshSetBytes good = encode_mesh_set(m, "terrain");
  const std::uint32_t points = static_cast<std::uint32_t>(m.points.size());
  // The first triangle's first index sits right after the header (24) and level table (72).
  std::string lod = good.lod;
  put_u32(lod, 96, points);
  EXPECT_THAT([&] { decode_mesh_lod(lod, points, 1, "l"); },
              ThrowsMessage<SceneError>(HasSubstr(fmt::format("l: byte 100: triangle point index: level 0 triangle 0: point {} but the set has {} points", points, points))));
  lod = good.lod;
  put_u32(lod, 96 + 12, 1);
  EXPECT_THAT([&] { decode_mesh_lod(lod, points, 1, "l"); },
              ThrowsMessage<SceneError>(HasSubstr("level 0 triangle 0: material 1 but the set has 1 materials")));
  // Counts that disagree with the other files.
  EXPECT_THAT([&] { decode_mesh_lod(good.lod, points + 1, 1, "l"); },
              ThrowsMessage<SceneError>(HasSubstr("but the points file has")));
  // A point material out of range (record 0's material is its last word).
  std::string pts = good.points;
  put_u32(pts, 20 + 36, 5);
  EXPECT_THAT([&] { decode_mesh_points(pts, 1, "p"); },
              ThrowsMessage<SceneError>(HasSubstr("p: byte 20: point 0: material 5 but the set has 1 materials")));
  // A zero normal.
  pts = good.points;
  for (int k = 0; k < 3; ++k) put_u32(pts, 20 + 12 + 4 * k, 0);
  EXPECT_THAT([&] { decode_mesh_points(pts, 1, "p"); }, ThrowsMessage<SceneError>(HasSubstr("point 0: normal is not of unit length")));
}

TEST(MeshFormat, BrokenLodLinksAreRefused) {
  Mesh m = small_terrain();
  // Two parents claim the same children: the set's own writer refuses it ...
  Mesh twice = m;
  twice.levels[0].children[1] = twice.levels[0].children[0];
  EXPECT_THAT([&] { encode_mesh_set(twice, "t"); }, ThrowsMessage<SceneError>(HasSubstr("has two parents in level 0")));
  // ... and a file that says so anyway is refused on reading.
  const MeshSetBytes good = encode_mesh_set(m, "terrain");
  std::string lod = good.lod;
  const std::size_t children = 24 + 72 + 16 * m.triangle_count();
  std::memcpy(&lod[children + 8], &lod[children], 8);
  MeshSetBytes bad = good;
  bad.lod = lod;
  // Re-sign the damaged file so that the checksum does not catch it first.
  bad.meta = encode_mesh_set(m, "terrain").meta;
  const std::uint32_t crc = static_cast<std::uint32_t>(::crc32(::crc32(0, nullptr, 0), reinterpret_cast<const unsigned char*>(lod.data()), lod.size()));
  const std::string lod_name = decode_mesh_meta(bad.meta, "t").lod_file;
  const std::size_t crc_at = bad.meta.find(lod_name) + lod_name.size() + 20;  // after both sizes and the points CRC
  put_u32(bad.meta, crc_at, crc);
  EXPECT_THAT([&] { decode_mesh_set(bad, "t.numeta"); }, ThrowsMessage<SceneError>(HasSubstr("has two parents in level 0")));
  // A range beyond the next level.
  lod = good.lod;
  put_u32(lod, children, 1u << 30);
  EXPECT_THAT([&] { decode_mesh_lod(lod, static_cast<std::uint32_t>(m.points.size()), 1, "l"); },
              ThrowsMessage<SceneError>(HasSubstr("are empty or beyond the")));
}

TEST(MeshFormat, MetadataCannotPointOutsideItsFolder) {
  Mesh m = small_terrain();
  EXPECT_THAT([&] { decode_mesh_meta(encode_mesh_set(m, "../../etc/passwd").meta, "m"); },
              ThrowsMessage<SceneError>(HasSubstr("is not a plain file name")));
}

TEST(AtomicFile, AFailedWriteLeavesThePreviousFileAndNoTemporary) {
  test::TempDir dir;
  const auto target = dir.path() / "data.bin";
  io::write_file_atomically(target, "first");
  // A folder in the way of the rename makes the last step fail (even for root).
  const auto blocked = dir.path() / "blocked";
  std::filesystem::create_directories(blocked / "inside");
  EXPECT_THROW(io::write_file_atomically(blocked, "second"), io::IoError);
  EXPECT_TRUE(std::filesystem::is_directory(blocked / "inside"));
  EXPECT_THROW(io::write_file_atomically(dir.path() / "missing" / "x.bin", "third"), io::IoError);
  io::write_file_atomically(target, "second");
  EXPECT_EQ(io::read_file(target, 100), "second");
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

}  // namespace
}  // namespace nusselt::scene
