// TRS composition and the normal matrix.
#include "engine/scene/transform.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace nusselt::scene {

glm::mat4 Transform::matrix() const {
  return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) * glm::scale(glm::mat4(1.0f), scale);
}

glm::mat3 normal_matrix(const glm::mat4& model) { return glm::inverseTranspose(glm::mat3(model)); }

}  // namespace nusselt::scene
