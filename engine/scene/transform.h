// A node's local transform: translation, rotation (unit quaternion), scale, applied as T * R * S
// (glTF's convention). Scale must be non-zero on every axis so that normals stay defined.
#pragma once
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace nusselt::scene {

struct Transform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  glm::vec3 scale{1.0f};

  glm::mat4 matrix() const;
};

// The matrix that maps object-space normals to world space for `model` (inverse transpose).
glm::mat3 normal_matrix(const glm::mat4& model);

}  // namespace nusselt::scene
