// OpenVDB's mesh -> level set -> mesh. The only file that includes OpenVDB (its headers cost
// a minute of compile time on two cores; nothing else should pay that).
#include "lod/vdb_remesh.h"

#include <mutex>
#include <stdexcept>

#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>

namespace nusselt::content {

TriangleSoup remesh_through_level_set(const TriangleSoup& mesh, float voxel_size, float adaptivity) {
  static std::once_flag initialized;
  std::call_once(initialized, [] { openvdb::initialize(); });
  if (!(voxel_size > 0.0f)) throw std::invalid_argument("the voxel size must be positive");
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
