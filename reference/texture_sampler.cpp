// Solid checkers and axis-projected images.
#include "reference/texture_sampler.h"

#include <cmath>

#include <glm/common.hpp>

namespace nusselt::reference {

const io::Image& TextureSampler::image(const std::string& file) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = images_[file];
  if (!slot) slot = std::make_unique<io::Image>(io::read_image(file));
  return *slot;
}

glm::vec3 TextureSampler::operator()(const scene::Texture& t, const glm::vec3& p) const {
  switch (t.kind) {
    case scene::Texture::Kind::Constant: return t.colour;
    case scene::Texture::Kind::Checker: {
      // A tiny offset keeps points on cell faces (a floor at y = 0) from flickering between cells.
      const glm::vec3 cell = glm::floor(p / t.size + 1e-4f);
      const long long parity = (long long)cell.x + (long long)cell.y + (long long)cell.z;
      return (*this)((parity & 1) ? *t.odd : *t.even, p);
    }
    case scene::Texture::Kind::Image: {
      const io::Image& img = image(t.file);
      const int u_axis = (t.axis + 1) % 3, v_axis = (t.axis + 2) % 3;
      const float u = p[u_axis] / t.scale.x, v = p[v_axis] / t.scale.y;
      const float x = (u - std::floor(u)) * img.width - 0.5f, y = (1.0f - (v - std::floor(v))) * img.height - 0.5f;
      const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
      const float fx = x - x0, fy = y - y0;
      auto texel = [&](int i, int j) {
        i = ((i % img.width) + img.width) % img.width;
        j = ((j % img.height) + img.height) % img.height;
        return img.at(i, j);
      };
      return (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
             fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
    }
  }
  return glm::vec3(1.0f);
}

}  // namespace nusselt::reference
