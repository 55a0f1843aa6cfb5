// Diffuse textures for the CPU tracer (reference/): what multiplies a material's albedo at a
// surface point. Points carry no texture coordinates, so textures are solid (a 3D checker) or
// projected along a world axis (an image). The GPU kernel lights with the material's constant
// albedo; textures are the offline renderer's detail.
#pragma once
#include <memory>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace nusselt::scene {

struct Texture {
  enum class Kind { Constant, Checker, Image };
  Kind kind = Kind::Constant;
  glm::vec3 colour{1.0f};  // constant: the multiplier, each channel in [0, 1]
  // Checker: cubes of `size` metres alternate between two nested textures.
  float size = 1.0f;
  std::shared_ptr<const Texture> even, odd;
  // Image: a PNG or JPEG file, projected along `axis` (0 = x, 1 = y, 2 = z) and repeated every
  // `scale` metres in the plane's two other axes (in order); sRGB texels are linearized.
  std::string file;
  int axis = 1;
  glm::vec2 scale{1.0f};

  bool operator==(const Texture& other) const;
  bool operator!=(const Texture& other) const { return !(*this == other); }
};

// Empty if the texture (and every texture nested in it) is admissible, else what is wrong.
std::string validate(const Texture& texture);

}  // namespace nusselt::scene
