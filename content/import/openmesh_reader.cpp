// OpenMesh-based reading. The only file that includes OpenMesh's headers.
#include "import/openmesh_reader.h"

#include <map>
#include <tuple>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <fmt/format.h>

#include "scene/scene_error.h"

namespace nusselt::content {
namespace {
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;
}  // namespace

ImportedMesh read_with_openmesh(const std::filesystem::path& file) {
  TriMesh mesh;
  mesh.request_vertex_normals();
  mesh.request_vertex_colors();
  mesh.request_face_colors();
  OpenMesh::IO::Options options;
  options += OpenMesh::IO::Options::VertexNormal;
  options += OpenMesh::IO::Options::VertexColor;
  options += OpenMesh::IO::Options::FaceColor;
  if (!OpenMesh::IO::read_mesh(mesh, file.string(), options))
    throw scene::SceneError(fmt::format("{}: OpenMesh could not read it as a {} mesh", file.string(),
                                        file.extension().string()));

  ImportedMesh out;
  out.positions.reserve(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    out.positions.emplace_back(p[0], p[1], p[2]);
  }
  // OpenMesh's STL reader reports vertex normals but leaves them unset (STL stores facet normals
  // only, and OpenMesh's property storage is not zero-initialized): never take them from STL.
  const bool stl = file.extension() == ".stl";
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
