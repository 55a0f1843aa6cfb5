// The scene graph: everything Nusselt lights. Nodes carry TRS transforms, children and at most one
// mesh instance; meshes come from a procedural generator or from a binary mesh set; materials
// are shared by id; suns are emissive spheres on orbits; cameras are where a viewer starts.
//
// Material resolution: a mesh refers to materials by id (its own material table). When the scene
// is flattened, an id the scene defines takes the scene's definition; an id it does not define
// keeps the mesh's own (a binary mesh set carries full definitions). Generated meshes must use
// ids the scene defines (the scene file reader checks).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/scene/material.h"
#include "engine/scene/mesh.h"
#include "engine/scene/param_set.h"
#include "engine/scene/sun.h"
#include "engine/scene/transform.h"

namespace nusselt::scene {

// Where a scene mesh comes from; writers write this back, not the triangles.
struct GeneratorCall {
  std::string generator;
  ParamSet params;
};
struct MeshFile {
  std::string path;  // the mesh set's metadata file, relative to the scene file's folder or absolute
  // The file's absolute path when it was read from a scene file or a command line (empty when
  // `path` is relative to the folder the scene is written to): a scene written elsewhere refers to
  // the same file, relative to its own folder.
  std::string resolved;
};

struct SceneMesh {
  std::string name;  // unique within the scene
  std::variant<GeneratorCall, MeshFile> origin;
  std::shared_ptr<const Mesh> mesh;
};

struct Node {
  std::string name;
  Transform transform;
  std::optional<std::size_t> mesh;  // index into Scene::meshes
  std::vector<Node> children;
};

struct Camera {
  std::string name = "camera";
  glm::vec3 position{0.0f, 1.7f, 0.0f};
  glm::vec3 target{0.0f, 1.7f, -1.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float vertical_fov_deg = 60.0f;
};

struct Scene {
  std::string name;
  glm::vec3 background{0.0f};  // radiance of directions that hit nothing, W/(m^2 sr)
  std::vector<Material> materials;
  std::vector<SceneMesh> meshes;
  std::vector<Node> nodes;  // the roots
  std::vector<Camera> cameras;
  std::vector<Sun> suns;

  const Material* find_material(const std::string& id) const;
  std::optional<std::size_t> find_mesh(const std::string& name) const;
  // Adds a generated mesh and returns its index; throws SceneError/ParamError like generate().
  std::size_t add_generated_mesh(const std::string& name, const std::string& generator, const ParamSet& params);
  // Adds a root node instancing mesh `mesh` with `transform`.
  Node& add_instance(std::size_t mesh, const Transform& transform = {}, const std::string& node_name = {});
  // World-space bounds of every mesh instance, and of the suns' spheres at `time` if asked.
  Bounds bounds(bool include_suns = false, double time = 0.0) const;
};

// Empty if the scene is consistent, else the first problem: unique, non-empty material, mesh and
// sun names; admissible materials and suns; every node's mesh index in range and its scale
// non-zero and finite; every generated mesh's material ids defined by the scene.
std::string validate(const Scene& scene);

}  // namespace nusselt::scene
