// Two-sided points: a card's vertex is two points, its front followed by its back (the same
// position, the opposite normal: NU_SIDE_FRONT / NU_SIDE_BACK in gpu_layout.h, made by
// scene/flatten.h). Each has its own view; each sends out Le + albedo / pi * (E_this_side +
// transmission * E_other_side).
#pragma once
#include <cstdint>
#include <vector>

#include "engine/scene/flatten.h"

namespace nusselt::scene {

// The point on the other side of point p, or p itself when it is one-sided.
inline std::uint32_t other_side(const FlatScene& flat, std::uint32_t p) {
  const std::uint32_t flags = flat.points[p].flags;
  return flags & NU_SIDE_FRONT ? p + 1 : flags & NU_SIDE_BACK ? p - 1 : p;
}

// `points` (indices into flat.points) and after them, in their order, the other side of each
// two-sided one that is not listed: what must be rendered for their radiance.
inline std::vector<std::uint32_t> with_other_sides(const FlatScene& flat, const std::vector<std::uint32_t>& points) {
  std::vector<std::uint32_t> out = points;
  std::vector<bool> listed(flat.points.size(), false);
  for (const std::uint32_t p : points) listed[p] = true;
  for (const std::uint32_t p : points) {
    const std::uint32_t other = other_side(flat, p);
    if (!listed[other]) out.push_back(other);
    listed[other] = true;
  }
  return out;
}

// The share of its other side's irradiance point p sends out with its own: a card's transmission,
// zero for a one-sided point.
inline float let_through(const FlatScene& flat, std::uint32_t p) {
  const gpu::GpuMaterial& m = flat.materials[flat.points[p].material];
  return other_side(flat, p) != p && m.kind == NU_MATERIAL_CARD ? m.param : 0.0f;
}

}  // namespace nusselt::scene
