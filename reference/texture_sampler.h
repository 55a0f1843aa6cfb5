// Evaluates scene textures (scene/texture.h) at world-space points, loading each image file once.
#pragma once
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <glm/vec3.hpp>

#include "engine/io/image.h"
#include "engine/scene/texture.h"

namespace nusselt::reference {

class TextureSampler {
 public:
  // The albedo multiplier of `texture` at world point p (bilinear texels for images, repeating).
  // Thread-safe. Throws std::runtime_error if an image cannot be read.
  glm::vec3 operator()(const scene::Texture& texture, const glm::vec3& p) const;

 private:
  const io::Image& image(const std::string& file) const;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::unique_ptr<io::Image>> images_;
};

}  // namespace nusselt::reference
