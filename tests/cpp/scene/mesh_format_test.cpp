// The binary mesh set: exact round trips, and a clear error (never a crash or an out-of-bounds
// read) for every kind of damage: truncation at any byte, flipped bits, wrong magic or version,
// counts that disagree, indices out of range, broken LOD links; atomic writing.
#include <zlib.h>

#include <fstream>

#include <fmt/format.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/atomic_file.h"
#include "scene/builtin_scenes.h"
#include "scene/mesh_format.h"
#include "scene/procedural.h"
#include "scene_test_util.h"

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
  EXPECT_EQ(bytes.lod.size(), 24 + 16 * 3 + 16 * m.triangle_count() + 8 * (m.levels[0].triangles.size() + m.levels[1].triangles.size()));
}

TEST(MeshFormat, FilesRoundTripAndWritingLeavesNoTemporaries) {
  test::TempDir dir;
  const Mesh m = small_terrain();
  write_mesh_set(m, dir.path() / "terrain.numeta");
  test::expect_same_mesh(m, read_mesh_set(dir.path() / "terrain.numeta"));
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  EXPECT_THAT(names, ::testing::UnorderedElementsAre("terrain.numeta", "terrain.nupoints", "terrain.nulod"));
  EXPECT_THAT([&] { write_mesh_set(m, dir.path() / "terrain.json"); },
              ThrowsMessage<SceneError>(HasSubstr("must end in .numeta")));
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
                ThrowsMessage<SceneError>(HasSubstr("t.numeta -> terrain.nupoints: CRC-32")));
  }
  MeshSetBytes bad = good;
  bad.lod[bad.lod.size() - 3] ^= 1;
  EXPECT_THAT([&] { decode_mesh_set(bad, "t.numeta"); }, ThrowsMessage<SceneError>(HasSubstr("terrain.nulod: CRC-32")));
}

TEST(MeshFormat, HeadersAreChecked) {
  const MeshSetBytes good = encode_mesh_set(small_terrain(), "terrain");
  std::string meta = good.meta;
  meta[0] = 'X';
  EXPECT_THAT([&] { decode_mesh_meta(meta, "m"); }, ThrowsMessage<SceneError>(HasSubstr("m: not a Nusselt mesh metadata file")));
  meta = good.meta;
  put_u32(meta, 8, 7);
  EXPECT_THAT([&] { decode_mesh_meta(meta, "m"); },
              ThrowsMessage<SceneError>(HasSubstr("m: format version 7, this build reads version 2")));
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
  // The first triangle's first index sits right after the header (24) and level table (48).
  std::string lod = good.lod;
  put_u32(lod, 72, points);
  EXPECT_THAT([&] { decode_mesh_lod(lod, points, 1, "l"); },
              ThrowsMessage<SceneError>(HasSubstr(fmt::format("l: byte 76: triangle point index: level 0 triangle 0: point {} but the set has {} points", points, points))));
  lod = good.lod;
  put_u32(lod, 72 + 12, 1);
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
  const std::size_t children = 24 + 48 + 16 * m.triangle_count();
  std::memcpy(&lod[children + 8], &lod[children], 8);
  MeshSetBytes bad = good;
  bad.lod = lod;
  // Re-sign the damaged file so that the checksum does not catch it first.
  bad.meta = encode_mesh_set(m, "terrain").meta;
  const std::uint32_t crc = static_cast<std::uint32_t>(::crc32(::crc32(0, nullptr, 0), reinterpret_cast<const unsigned char*>(lod.data()), lod.size()));
  const std::size_t crc_at = bad.meta.find("terrain.nulod") + std::string("terrain.nulod").size() + 20;  // after both sizes and the points CRC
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
