// Materials: what a surface does with light. One struct serves every kind; the kind decides what
// `param` means (the same table drives the JSON reader, the binary format and the GPU layout).
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "shaders/gpu_layout.h"
#include "engine/scene/texture.h"

namespace nusselt::scene {

enum class MaterialKind : std::uint32_t {
  Diffuse = NU_MATERIAL_DIFFUSE,          // opaque Lambertian surface
  Card = NU_MATERIAL_CARD,                // two-sided translucent foliage card
  Transparent = NU_MATERIAL_TRANSPARENT,  // blended surface
  Cloud = NU_MATERIAL_CLOUD,              // cloud volume boundary
  Atmosphere = NU_MATERIAL_ATMOSPHERE,    // atmosphere volume boundary
};

// The largest emitted radiance a material or a sun may have, W/(m^2 sr): 13 orders of magnitude
// above the sun's surface (about 2e7), and low enough that no sum the kernel forms can leave
// float's range. Radiance grows through the bounces to at most Le / (1 - albedo), 1.7e7 x Le for
// the largest albedo below 1 (1 - 6e-8), and a view sums radiance times its triangles' weights,
// at most the disk's 3,228 pixels (R = 64) for each of ~1,000 overlapping layers, times pi:
// 1e20 x 1.7e7 x 3.2e6 x pi = 1.7e34, far below float's 3.4e38 (1e36 overflowed before).
inline constexpr float kMaxEmission = 1e20f;

// Whether a radiance (an emission, a sun's surface, the background) is finite and within
// [0, kMaxEmission] per channel.
bool admissible_radiance(const glm::vec3& radiance);

struct Material {
  std::string id;  // unique within a scene; meshes refer to materials by id
  MaterialKind kind = MaterialKind::Diffuse;
  // Diffuse reflectance per channel in [0, 1); for an atmosphere, its scattering colour.
  glm::vec3 albedo{0.5f};
  glm::vec3 emission{0.0f};  // emitted radiance Le, W/(m^2 sr)
  // Card: transmission in [0, 1]; transparent: opacity in [0, 1]; cloud and atmosphere:
  // extinction per metre (>= 0); unused (0) for diffuse.
  float param = 0.0f;
  // For the CPU tracer's Whitted terms (reference/); the GPU kernel lights every surface as
  // diffuse. Mirror reflectance per channel in [0, 1] (albedo + reflectance must stay below 1),
  // the index of refraction of a transparent material (1: no bending), and an albedo texture
  // (null: the constant albedo).
  glm::vec3 reflectance{0.0f};
  float ior = 1.0f;
  std::shared_ptr<const Texture> texture;

  bool operator==(const Material& other) const;
  bool operator!=(const Material& other) const { return !(*this == other); }
};

// Names as they appear in scene files: "diffuse", "card", "transparent", "cloud", "atmosphere".
std::string_view kind_name(MaterialKind kind);
std::optional<MaterialKind> kind_from_name(std::string_view name);
// The scene-file name of `param` for a kind ("transmission", "opacity", "extinction"), or empty
// for diffuse, which has none.
std::string_view param_name(MaterialKind kind);
// The scene-file name of `albedo` for a kind ("albedo", or "scattering_colour" for atmospheres).
std::string_view albedo_name(MaterialKind kind);

// Empty if the material is physically admissible, else what is wrong. Albedo must be below 1 in
// every channel: with albedo >= 1 the bounce iteration would not converge (docs/bounces.md).
std::string validate(const Material& material);

gpu::GpuMaterial to_gpu(const Material& material);

}  // namespace nusselt::scene
