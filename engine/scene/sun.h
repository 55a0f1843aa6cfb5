// A sun: an emissive sphere on a circular orbit around a centre, the only kind of light besides
// emissive meshes (docs/conventions.md: a sun is an emissive sphere). Its angular size is what a viewer at
// the orbit's centre sees; its radiance is that of the sphere's surface.
#pragma once
#include <string>

#include <glm/vec3.hpp>

#include "engine/scene/mesh.h"

namespace nusselt::scene {

struct Sun {
  std::string name = "sun";
  glm::vec3 centre{0.0f};                // orbit centre, metres
  glm::vec3 direction{0.0f, 1.0f, 0.0f};  // from the centre towards the sun at time 0 (unit)
  glm::vec3 axis{0.0f, 0.0f, 1.0f};      // orbit axis (unit); the sun turns counter-clockwise about it
  double period_s = 600.0;               // one orbit; 0 holds the sun still
  double phase_deg = 0.0;                // added to the orbit angle
  double angular_diameter_deg = 0.53;    // as seen from the centre (the real sun: 0.53)
  double distance = 10000.0;             // metres from the centre
  glm::vec3 radiance{1.6e7f, 1.5e7f, 1.4e7f};  // surface radiance, W/(m^2 sr) (about 1000 W/m^2 at noon)
  int segments = 24;                     // of the sphere mesh (rings = segments / 2)

  // Unit vector from the centre towards the sun at time t (seconds).
  glm::vec3 direction_at(double t) const;
  double radius() const;  // of the sphere, metres
  // Id of the emissive material the sun's mesh uses: "sun:" + name.
  std::string material_id() const;
  // The sun's sphere at time t, with its one emissive material: a latitude-longitude polytope of
  // `segments`, scaled to the sphere's surface area so that its light, averaged over directions,
  // is the sphere's.
  Mesh mesh(double t) const;
};

// Empty if the sun's parameters are admissible, else what is wrong.
std::string validate(const Sun& sun);

}  // namespace nusselt::scene
