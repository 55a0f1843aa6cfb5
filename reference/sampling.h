// Random numbers and hemisphere sampling for the Monte Carlo reference. Every sample is a pure
// function of (seed, stream, index), so results do not depend on how work is split across threads.
#pragma once
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace nusselt::reference {

// PCG32 (O'Neill, "PCG: A Family of Simple Fast Space-Efficient Statistically Good Algorithms
// for Random Number Generation", 2014): 64-bit LCG state, xorshift-rotate output.
class Pcg32 {
 public:
  Pcg32(std::uint64_t seed, std::uint64_t stream) : inc_((stream << 1u) | 1u) {
    next();
    state_ += seed;
    next();
  }
  std::uint32_t next() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  // Uniform in [0, 1): the top 24 bits, exactly representable as a float.
  float uniform() { return float(next() >> 8) * (1.0f / 16777216.0f); }

 private:
  std::uint64_t state_ = 0, inc_;
};

// A point of stratum `k` of an n x n grid over the unit square, jittered by `rng`.
inline glm::vec2 stratified(std::uint32_t k, std::uint32_t n, Pcg32& rng) {
  const float x = float(k % n) + rng.uniform(), y = float(k / n) + rng.uniform();
  return glm::vec2(x, y) / float(n);
}

// Shirley and Chiu's concentric map from the unit square to the unit disk (area-preserving, low
// distortion, so strata stay compact), lifted to the hemisphere (Malley's method): directions
// with density cos(theta) / pi about +z.
inline glm::vec3 cosine_weighted(const glm::vec2& u) {
  constexpr float kQuarterPi = 0.78539816339744831f;
  const float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
  float r = 0.0f, phi = 0.0f;
  if (a == 0.0f && b == 0.0f) return glm::vec3(0.0f, 0.0f, 1.0f);
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = kQuarterPi * (b / a);
  } else {
    r = b;
    phi = 2.0f * kQuarterPi - kQuarterPi * (a / b);
  }
  const float x = r * std::cos(phi), y = r * std::sin(phi);
  return glm::vec3(x, y, std::sqrt(std::max(0.0f, 1.0f - x * x - y * y)));
}

// An orthonormal frame (t, b, n) around unit n (Duff et al., "Building an Orthonormal Basis,
// Revisited", JCGT 2017): continuous except at n.z = -1 exactly, no normalization needed.
struct Frame {
  glm::vec3 t, b, n;
  explicit Frame(const glm::vec3& normal) : n(normal) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z), c = n.x * n.y * a;
    t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
  }
  glm::vec3 to_world(const glm::vec3& local) const { return local.x * t + local.y * b + local.z * n; }
};

}  // namespace nusselt::reference
