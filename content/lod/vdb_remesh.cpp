// OpenVDB's mesh -> level set -> mesh. The only file that includes OpenVDB (its headers cost
// a minute of compile time on two cores; nothing else should pay that).
#include "content/lod/vdb_remesh.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>

namespace nusselt::content {

namespace {

// Measured with `/usr/bin/time -v nusselt import tests/data/import/torus_lamp.obj --voxel-size V`
// (13.7 m² of surface): peak resident sizes of 340 MB at V = 5 mm and 1,224 MB at 2.5 mm are 620
// and 560 bytes per (area / V²); rounded up, with room for meshes that fold more per voxel.
constexpr double kPeakBytesPerSurfaceVoxel = 800.0;

double surface_area(const TriangleSoup& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles)
    area += 0.5 * double(glm::length(glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                                mesh.positions[t[2]] - mesh.positions[t[0]])));
  return area;
}

// The first number after `key` in a /proc or /sys file, times `scale`; -1 if absent.
double read_number(const char* file, const std::string& key, double scale) {
  std::ifstream in(file);
  std::string word;
  while (in >> word)
    if (word == key) {
      double value = 0.0;
      return in >> value ? value * scale : -1.0;
    }
  return -1.0;
}

double read_whole_number(const char* file) {
  std::ifstream in(file);
  double value = 0.0;
  return in >> value ? value : -1.0;  // "max" (no limit) does not parse
}

}  // namespace

double level_set_peak_bytes(double surface_area, float voxel_size) {
  return kPeakBytesPerSurfaceVoxel * surface_area / (double(voxel_size) * double(voxel_size));
}

double available_memory_bytes() {
  double available = std::numeric_limits<double>::max();
  if (const double system = read_number("/proc/meminfo", "MemAvailable:", 1024.0); system >= 0) available = system;
  const double limit = read_whole_number("/sys/fs/cgroup/memory.max");
  const double used = read_whole_number("/sys/fs/cgroup/memory.current");
  if (limit >= 0 && used >= 0) available = std::min(available, std::max(0.0, limit - used));
  return available;
}

TriangleSoup remesh_through_level_set(const TriangleSoup& mesh, float voxel_size, float adaptivity) {
  static std::once_flag initialized;
  std::call_once(initialized, [] { openvdb::initialize(); });
  if (!(voxel_size > 0.0f)) throw std::invalid_argument("the voxel size must be positive");
  const double area = surface_area(mesh);
  // Beyond 2^31 voxels of surface OpenVDB's Int32 indices into the extracted mesh overflow too.
  const double voxels = area / (double(voxel_size) * double(voxel_size));
  const double need = level_set_peak_bytes(area, voxel_size), have = available_memory_bytes();
  if (need > have || voxels > 2e9) {
    const double smallest = std::sqrt(kPeakBytesPerSurfaceVoxel * area / std::min(have, 2e9 * kPeakBytesPerSurfaceVoxel));
    throw std::invalid_argument(fmt::format(
        "a level set at voxel size {:.3g} m would need about {:.3g} GiB for this mesh's {:.4g} m² of surface "
        "({:.3g} voxels on it), more than the {:.3g} GiB available; use a voxel size of at least {:.2g} m",
        voxel_size, need / 1073741824.0, area, voxels, have / 1073741824.0, smallest * 1.01));
  }
  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.positions.size());
  for (const glm::vec3& p : mesh.positions) points.emplace_back(p.x, p.y, p.z);
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  const openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(voxel_size);
  const openvdb::FloatGrid::Ptr grid = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, points, triangles, 3.0f);

  std::vector<openvdb::Vec3s> out_points;
  std::vector<openvdb::Vec3I> out_triangles;
  std::vector<openvdb::Vec4I> out_quads;
  openvdb::tools::volumeToMesh(*grid, out_points, out_triangles, out_quads, 0.0, adaptivity, true);
  TriangleSoup out;
  out.positions.reserve(out_points.size());
  for (const auto& p : out_points) out.positions.emplace_back(p.x(), p.y(), p.z());
  // Winding is settled by the caller against the source's normals, whatever OpenVDB's convention.
  for (const auto& t : out_triangles) out.triangles.push_back({t.x(), t.y(), t.z()});
  for (const auto& q : out_quads) {
    out.triangles.push_back({q.x(), q.y(), q.z()});
    out.triangles.push_back({q.x(), q.z(), q.w()});
  }
  return out;
}

}  // namespace nusselt::content
