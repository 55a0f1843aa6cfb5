// Scene graph queries and consistency checks.
#include "engine/scene/scene.h"

#include <cmath>
#include <functional>
#include <set>

#include <fmt/format.h>
#include <glm/mat4x4.hpp>

#include "engine/scene/procedural.h"
#include "engine/scene/scene_error.h"
#include "shaders/gpu_layout.h"

namespace nusselt::scene {

const Material* Scene::find_material(const std::string& id) const {
  for (const Material& m : materials)
    if (m.id == id) return &m;
  return nullptr;
}

std::optional<std::size_t> Scene::find_mesh(const std::string& mesh_name) const {
  for (std::size_t i = 0; i < meshes.size(); ++i)
    if (meshes[i].name == mesh_name) return i;
  return std::nullopt;
}

std::size_t Scene::add_generated_mesh(const std::string& mesh_name, const std::string& generator,
                                      const ParamSet& params) {
  auto mesh = std::make_shared<Mesh>(generate(generator, params));
  mesh->name = mesh_name;
  meshes.push_back(SceneMesh{mesh_name, GeneratorCall{generator, params}, std::move(mesh)});
  return meshes.size() - 1;
}

Node& Scene::add_instance(std::size_t mesh, const Transform& transform, const std::string& node_name) {
  Node node;
  node.name = node_name.empty() ? meshes.at(mesh).name : node_name;
  node.transform = transform;
  node.mesh = mesh;
  nodes.push_back(std::move(node));
  return nodes.back();
}

Bounds Scene::bounds(bool include_suns, double time) const {
  Bounds b;
  std::function<void(const Node&, const glm::mat4&)> visit = [&](const Node& node, const glm::mat4& parent) {
    const glm::mat4 world = parent * node.transform.matrix();
    if (node.mesh && *node.mesh < meshes.size() && meshes[*node.mesh].mesh)
      for (const glm::vec3& p : meshes[*node.mesh].mesh->points.positions) b.extend(glm::vec3(world * glm::vec4(p, 1)));
    for (const Node& child : node.children) visit(child, world);
  };
  for (const Node& root : nodes) visit(root, glm::mat4(1.0f));
  if (include_suns)
    for (const Sun& sun : suns) b.extend(sun.mesh(time).bounds());
  return b;
}

std::string validate(const Scene& scene) {
  if (!admissible_radiance(scene.background))
    return fmt::format("background radiance must lie in [0, {:g}] per channel", kMaxEmission);
  std::set<std::string> ids;
  for (const Material& m : scene.materials) {
    if (std::string why = validate(m); !why.empty()) return fmt::format("material '{}': {}", m.id, why);
    if (!ids.insert(m.id).second) return fmt::format("material id '{}' is defined twice", m.id);
  }
  std::set<std::string> names;
  for (const SceneMesh& m : scene.meshes) {
    if (m.name.empty()) return "a mesh has an empty name";
    if (!names.insert(m.name).second) return fmt::format("mesh name '{}' is used twice", m.name);
    if (!m.mesh) return fmt::format("mesh '{}' has no data", m.name);
    if (std::holds_alternative<GeneratorCall>(m.origin))
      for (const Material& mm : m.mesh->materials)
        if (!ids.count(mm.id))
          return fmt::format("mesh '{}' uses material '{}', which the scene does not define", m.name, mm.id);
  }
  if (scene.suns.size() > NU_MAX_SUNS)
    return fmt::format("{} suns: the sun pass lights at most {} (NU_MAX_SUNS)", scene.suns.size(), NU_MAX_SUNS);
  std::set<std::string> suns;
  for (const Sun& s : scene.suns) {
    if (std::string why = validate(s); !why.empty()) return fmt::format("sun '{}': {}", s.name, why);
    if (!suns.insert(s.name).second) return fmt::format("sun name '{}' is used twice", s.name);
    if (ids.count(s.material_id())) return fmt::format("material id '{}' is reserved for the sun '{}'", s.material_id(), s.name);
  }
  std::function<std::string(const Node&)> check = [&](const Node& node) -> std::string {
    const glm::vec3& s = node.transform.scale;
    const glm::vec3& t = node.transform.translation;
    const glm::quat& q = node.transform.rotation;
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z) || s.x == 0 || s.y == 0 || s.z == 0)
      return fmt::format("node '{}': scale must be finite and non-zero on every axis", node.name);
    if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z))
      return fmt::format("node '{}': translation must be finite", node.name);
    if (!std::isfinite(q.w) || std::abs(glm::length(q) - 1.0f) > 1e-3f)
      return fmt::format("node '{}': rotation must be a unit quaternion", node.name);
    if (node.mesh && *node.mesh >= scene.meshes.size())
      return fmt::format("node '{}': mesh index {} but the scene has {} meshes", node.name, *node.mesh, scene.meshes.size());
    for (const Node& child : node.children)
      if (std::string why = check(child); !why.empty()) return why;
    return {};
  };
  for (const Node& root : scene.nodes)
    if (std::string why = check(root); !why.empty()) return why;
  for (const Camera& c : scene.cameras)
    if (!(c.vertical_fov_deg > 0 && c.vertical_fov_deg < 180))
      return fmt::format("camera '{}': vertical_fov_deg must lie in (0, 180)", c.name);
  return {};
}

}  // namespace nusselt::scene
