// Remeshing through a narrow-band level set (OpenVDB): a closed triangle mesh turned into a
// signed distance field at a voxel size and back into a surface (the source write-up's way to
// coarser levels of detail). The only header of the LOD builder that mentions remeshing; OpenVDB
// itself stays inside vdb_remesh.cpp.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace nusselt::content {

struct TriangleSoup {
  std::vector<glm::vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// The iso-surface of `mesh`'s level set sampled at `voxel_size` metres (quads split into two
// triangles, winding as OpenVDB gives it). `adaptivity` in [0, 1] lets OpenVDB merge flat regions into larger polygons. The
// mesh should be closed; an open one gives a surface around it (callers detect that case first).
TriangleSoup remesh_through_level_set(const TriangleSoup& mesh, float voxel_size, float adaptivity);

}  // namespace nusselt::content
