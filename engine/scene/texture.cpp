// Texture equality and admissibility.
#include "engine/scene/texture.h"

#include <cmath>

#include <fmt/format.h>

namespace nusselt::scene {
namespace {

bool same(const std::shared_ptr<const Texture>& a, const std::shared_ptr<const Texture>& b) {
  return a == b || (a && b && *a == *b);
}

// Nesting deeper than this is refused: a checker of checkers of ... is read recursively.
constexpr int kMaxDepth = 16;

std::string validate(const Texture& t, int depth) {
  if (depth > kMaxDepth) return fmt::format("textures nest more than {} deep", kMaxDepth);
  switch (t.kind) {
    case Texture::Kind::Constant:
      for (int c = 0; c < 3; ++c)
        if (!(t.colour[c] >= 0.0f && t.colour[c] <= 1.0f))
          return fmt::format("texture colour must lie in [0, 1] per channel, got ({}, {}, {})", t.colour.x, t.colour.y,
                             t.colour.z);
      return {};
    case Texture::Kind::Checker:
      if (!(t.size > 0.0f && std::isfinite(t.size))) return fmt::format("checker size must be positive, got {}", t.size);
      if (!t.even || !t.odd) return "a checker needs an even and an odd texture";
      if (std::string why = validate(*t.even, depth + 1); !why.empty()) return why;
      return validate(*t.odd, depth + 1);
    case Texture::Kind::Image:
      if (t.file.empty()) return "an image texture needs a file";
      if (t.axis < 0 || t.axis > 2) return fmt::format("image axis must be 0, 1 or 2, got {}", t.axis);
      if (!(t.scale.x > 0.0f && t.scale.y > 0.0f && std::isfinite(t.scale.x) && std::isfinite(t.scale.y)))
        return fmt::format("image scale must be positive, got ({}, {})", t.scale.x, t.scale.y);
      return {};
  }
  return "unknown texture kind";
}

}  // namespace

bool Texture::operator==(const Texture& o) const {
  return kind == o.kind && colour == o.colour && size == o.size && same(even, o.even) && same(odd, o.odd) &&
         file == o.file && axis == o.axis && scale == o.scale;
}

std::string validate(const Texture& texture) { return validate(texture, 0); }

}  // namespace nusselt::scene
