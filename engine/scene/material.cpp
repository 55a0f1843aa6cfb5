// Material kinds, their field names and admissibility.
#include "engine/scene/material.h"

#include <array>
#include <cmath>

#include <fmt/format.h>

namespace nusselt::scene {
namespace {

struct KindInfo {
  MaterialKind kind;
  std::string_view name, albedo, param;
};
constexpr std::array<KindInfo, 5> kKinds{{
    {MaterialKind::Diffuse, "diffuse", "albedo", ""},
    {MaterialKind::Card, "card", "albedo", "transmission"},
    {MaterialKind::Transparent, "transparent", "albedo", "opacity"},
    {MaterialKind::Cloud, "cloud", "albedo", "extinction"},
    {MaterialKind::Atmosphere, "atmosphere", "scattering_colour", "extinction"},
}};

const KindInfo& info(MaterialKind kind) {
  for (const KindInfo& k : kKinds)
    if (k.kind == kind) return k;
  return kKinds[0];  // unreachable for values of the enum
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

bool Material::operator==(const Material& o) const {
  return id == o.id && kind == o.kind && albedo == o.albedo && emission == o.emission && param == o.param &&
         reflectance == o.reflectance && ior == o.ior &&
         (texture == o.texture || (texture && o.texture && *texture == *o.texture));
}

std::string_view kind_name(MaterialKind kind) { return info(kind).name; }
std::string_view param_name(MaterialKind kind) { return info(kind).param; }
std::string_view albedo_name(MaterialKind kind) { return info(kind).albedo; }

std::optional<MaterialKind> kind_from_name(std::string_view name) {
  for (const KindInfo& k : kKinds)
    if (k.name == name) return k.kind;
  return std::nullopt;
}

bool admissible_radiance(const glm::vec3& r) {
  for (int c = 0; c < 3; ++c)
    if (!(r[c] >= 0.0f && r[c] <= kMaxEmission)) return false;  // NaN fails too
  return true;
}

std::string validate(const Material& m) {
  const KindInfo* known = nullptr;
  for (const KindInfo& k : kKinds)
    if (k.kind == m.kind) known = &k;
  if (!known) return fmt::format("unknown material kind {}", static_cast<std::uint32_t>(m.kind));
  if (m.id.empty()) return "material id is empty";
  if (!finite(m.albedo) || m.albedo.x < 0 || m.albedo.y < 0 || m.albedo.z < 0 || m.albedo.x >= 1 || m.albedo.y >= 1 ||
      m.albedo.z >= 1)
    return fmt::format("{} must lie in [0, 1) per channel (an albedo of 1 or more makes the bounces diverge), got "
                       "({}, {}, {})",
                       known->albedo, m.albedo.x, m.albedo.y, m.albedo.z);
  if (!admissible_radiance(m.emission))
    return fmt::format("emission must lie in [0, {:g}] per channel, got ({}, {}, {})", kMaxEmission, m.emission.x,
                       m.emission.y, m.emission.z);
  if (!std::isfinite(m.param)) return fmt::format("{} must be finite", known->param.empty() ? "param" : known->param);
  for (int c = 0; c < 3; ++c)
    if (!(m.reflectance[c] >= 0.0f && m.albedo[c] + m.reflectance[c] < 1.0f))
      return fmt::format("reflectance must be >= 0 and albedo + reflectance below 1 per channel, got ({}, {}, {})",
                         m.reflectance.x, m.reflectance.y, m.reflectance.z);
  if (!(m.ior >= 1.0f && m.ior <= 10.0f)) return fmt::format("ior must lie in [1, 10], got {}", m.ior);
  if (m.ior != 1.0f && m.kind != MaterialKind::Transparent) return "only a transparent material refracts (ior must be 1)";
  if (m.texture)
    if (std::string why = validate(*m.texture); !why.empty()) return why;
  switch (m.kind) {
    case MaterialKind::Diffuse:
      if (m.param != 0) return "a diffuse material has no parameter (param must be 0)";
      break;
    case MaterialKind::Card:
    case MaterialKind::Transparent:
      if (m.param < 0 || m.param > 1) return fmt::format("{} must lie in [0, 1], got {}", known->param, m.param);
      break;
    case MaterialKind::Cloud:
    case MaterialKind::Atmosphere:
      if (m.param < 0) return fmt::format("extinction must be >= 0 per metre, got {}", m.param);
      break;
  }
  return {};
}

gpu::GpuMaterial to_gpu(const Material& m) {
  return gpu::GpuMaterial{m.albedo, static_cast<std::uint32_t>(m.kind), m.emission, m.param};
}

}  // namespace nusselt::scene
