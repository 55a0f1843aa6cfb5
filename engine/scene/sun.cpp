// Sun orbits and sun meshes.
#include "engine/scene/sun.h"

#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/scene/param_set.h"
#include "engine/scene/procedural.h"

namespace nusselt::scene {
namespace {
constexpr double kPi = 3.14159265358979323846;
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool unit(const glm::vec3& v) { return finite(v) && std::abs(glm::length(v) - 1.0f) < 1e-3f; }
}  // namespace

glm::vec3 Sun::direction_at(double t) const {
  const double turns = period_s > 0 ? std::fmod(t / period_s, 1.0) : 0.0;
  const double angle = 2 * kPi * turns + phase_deg * kPi / 180;
  return glm::normalize(glm::angleAxis(float(angle), axis) * direction);
}

double Sun::radius() const { return distance * std::tan(angular_diameter_deg * kPi / 360); }

std::string Sun::material_id() const { return "sun:" + name; }

Mesh Sun::mesh(double t) const {
  const glm::vec3 c = centre + float(distance) * direction_at(t);
  Mesh m = generate("sphere", ParamSet{{"centre", c},
                                       {"radius", radius()},
                                       {"segments", double(segments)},
                                       {"rings", double(segments / 2)},
                                       {"material", material_id()}});
  // Scaled about its centre so that its surface area is the sphere's: by Cauchy's formula the
  // projected area of a convex body, averaged over directions, is a quarter of its surface area,
  // so the sunlight of this polytope is the sphere's on average (an inscribed 24 x 12 one gives
  // 1.4 % less, a 12 x 6 one 5.6 %), and what is left depends on direction only (within
  // -0.6 % .. +0.3 % at 24 segments, -2.3 % .. +1.3 % at 12).
  double area = 0.0;
  for (const MeshTriangle& t : m.finest().triangles) {
    const glm::dvec3 a(m.points.positions[t.v[0]]), b(m.points.positions[t.v[1]]), d(m.points.positions[t.v[2]]);
    area += 0.5 * glm::length(glm::cross(b - a, d - a));
  }
  const double r = radius(), scale = std::sqrt(4 * kPi * r * r / area);
  for (glm::vec3& p : m.points.positions) p = c + float(scale) * (p - c);
  m.name = name;
  m.source = "sun:" + name;
  m.materials[0].albedo = glm::vec3(0.0f);
  m.materials[0].emission = radiance;
  return m;
}

std::string validate(const Sun& s) {
  if (s.name.empty()) return "a sun needs a name";
  if (!finite(s.centre)) return "centre must be finite";
  if (!unit(s.direction)) return "direction must be a unit vector";
  if (!unit(s.axis)) return "axis must be a unit vector";
  if (!std::isfinite(s.period_s) || s.period_s < 0) return "period_s must be finite and >= 0";
  if (!std::isfinite(s.phase_deg)) return "phase_deg must be finite";
  if (!(s.angular_diameter_deg > 0 && s.angular_diameter_deg < 90)) return "angular_diameter_deg must lie in (0, 90)";
  if (!(s.distance > 0 && s.distance < 1e9)) return "distance must lie in (0, 1e9) metres";
  if (!admissible_radiance(s.radiance))
    return fmt::format("radiance must lie in [0, {:g}] per channel", kMaxEmission);
  if (s.segments < 4 || s.segments > 1024) return "segments must lie in [4, 1024]";
  return {};
}

}  // namespace nusselt::scene
