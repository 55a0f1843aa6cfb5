// The heightfield terrain's surface: hills of value noise over a valley along x, the same height
// for the terrain mesh (terrain.cpp) and the foliage planted on it (foliage.cpp).
#pragma once
#include <cmath>
#include <cstdint>

#include "engine/scene/generators/generator_kit.h"
#include "engine/scene/param_set.h"

namespace nusselt::scene::procedural {

struct Terrain {
  double size, amplitude, valley_depth, feature;
  std::uint64_t seed;
  explicit Terrain(const ParamSet& p)
      : size(p.number("size", 2000.0, 1.0, kBig)),
        amplitude(p.number("amplitude", 120.0, 0.0, kBig)),
        valley_depth(p.number("valley_depth", 150.0, 0.0, kBig)),
        feature(p.number("feature_size", 400.0, 1e-3, kBig)),
        seed(static_cast<std::uint64_t>(p.integer("seed", 1, 0, 1 << 30))) {}

  // Smooth value noise on the integer lattice, quintic fade, in [0, 1).
  double noise(double x, double z, std::uint64_t octave) const {
    const double fx = std::floor(x), fz = std::floor(z);
    const auto ix = static_cast<std::int64_t>(fx), iz = static_cast<std::int64_t>(fz);
    auto fade = [](double t) { return t * t * t * (t * (t * 6 - 15) + 10); };
    const double u = fade(x - fx), v = fade(z - fz);
    auto h = [&](std::int64_t a, std::int64_t b) { return hash01(seed * 131 + octave, a, b); };
    const double a = h(ix, iz) + (h(ix + 1, iz) - h(ix, iz)) * u;
    const double b = h(ix, iz + 1) + (h(ix + 1, iz + 1) - h(ix, iz + 1)) * u;
    return a + (b - a) * v;
  }

  // Five octaves of noise for hills, plus a parabolic valley running along x.
  double height(double x, double z) const {
    double h = 0, scale = 1.0 / feature, weight = 1.0, total = 0;
    for (std::uint64_t o = 0; o < 5; ++o) {
      h += weight * (noise(x * scale, z * scale, o) - 0.5);
      total += weight;
      weight *= 0.5;
      scale *= 2.0;
    }
    const double across = 2.0 * z / size;  // -1 .. 1 over the terrain
    return amplitude * 2.0 * h / total + valley_depth * (across * across - 1.0 / 3.0);
  }
};

}  // namespace nusselt::scene::procedural
