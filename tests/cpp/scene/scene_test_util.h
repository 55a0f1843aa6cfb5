// Helpers of the scene tests: a temporary folder, exact comparisons of meshes and flat scenes,
// and a closed-surface check.
#pragma once
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "engine/scene/flatten.h"
#include "engine/scene/mesh.h"

namespace nusselt::test {

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("nusselt-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

inline void expect_same_mesh(const scene::Mesh& a, const scene::Mesh& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.materials, b.materials);
  EXPECT_TRUE(same_bytes(a.points.positions, b.points.positions));
  EXPECT_TRUE(same_bytes(a.points.normals, b.points.normals));
  EXPECT_TRUE(same_bytes(a.points.colours, b.points.colours));
  EXPECT_EQ(a.points.materials, b.points.materials);
  ASSERT_EQ(a.levels.size(), b.levels.size());
  for (std::size_t l = 0; l < a.levels.size(); ++l) {
    EXPECT_EQ(a.levels[l].triangles, b.levels[l].triangles) << "level " << l;
    EXPECT_EQ(a.levels[l].children, b.levels[l].children) << "level " << l;
    EXPECT_EQ(a.levels[l].distance_threshold, b.levels[l].distance_threshold);
    EXPECT_EQ(a.levels[l].geometric_error, b.levels[l].geometric_error);
    EXPECT_EQ(a.levels[l].shading_error, b.levels[l].shading_error);
    EXPECT_EQ(a.levels[l].lighting_distance, b.levels[l].lighting_distance);
  }
}

// Bit-identical GPU tables (what the kernel would see).
inline void expect_same_flat_scene(const scene::FlatScene& a, const scene::FlatScene& b) {
  EXPECT_TRUE(same_bytes(a.points, b.points));
  EXPECT_TRUE(same_bytes(a.point_colours, b.point_colours));
  EXPECT_TRUE(same_bytes(a.triangles, b.triangles));
  EXPECT_TRUE(same_bytes(a.children, b.children));
  EXPECT_TRUE(same_bytes(a.levels, b.levels));
  EXPECT_TRUE(same_bytes(a.materials, b.materials));
  EXPECT_EQ(a.material_ids, b.material_ids);
  EXPECT_EQ(a.background, b.background);
}

// True if, with points merged by position (to 10 um), every edge of the finest triangles is
// shared by exactly two triangles, in opposite directions.
inline bool is_closed_surface(const scene::FlatScene& flat) {
  std::map<std::tuple<long, long, long>, std::uint32_t> ids;
  std::vector<std::uint32_t> merged(flat.points.size());
  for (std::size_t i = 0; i < flat.points.size(); ++i) {
    const glm::vec3& p = flat.points[i].position;
    const auto key = std::make_tuple(std::lround(p.x * 1e5), std::lround(p.y * 1e5), std::lround(p.z * 1e5));
    merged[i] = ids.emplace(key, static_cast<std::uint32_t>(ids.size())).first->second;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const gpu::GpuTriangle& t : flat.finest_triangles()) {
    const std::uint32_t v[3] = {merged[t.a], merged[t.b], merged[t.c]};
    for (int k = 0; k < 3; ++k) ++directed[{v[k], v[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) return false;
  }
  return !directed.empty();
}

}  // namespace nusselt::test
