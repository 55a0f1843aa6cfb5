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
// Before OpenVDB allocates anything, the peak memory is estimated from the surface area (see
// level_set_peak_bytes) and a voxel size whose grid would not fit in the memory available to this
// process is refused with std::invalid_argument naming the smallest size that fits: OpenVDB's
// allocation failures otherwise escape through its destructors and abort the process.
TriangleSoup remesh_through_level_set(const TriangleSoup& mesh, float voxel_size, float adaptivity);

// The peak memory of remesh_through_level_set for a surface of `surface_area` square metres at
// `voxel_size` metres: a fixed cost per voxel of surface (the narrow band's leaves in two grids,
// the extracted mesh and its copies), measured on the import sample.
double level_set_peak_bytes(double surface_area, float voxel_size);

// What this process may still allocate: the smaller of the system's available memory and the
// control group's limit less its usage (bytes; a large number when neither can be read).
double available_memory_bytes();

}  // namespace nusselt::content
