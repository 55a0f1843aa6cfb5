// A test scene of the GI tests: the inside of an emitting sphere, whose every view sees pi Le.
#pragma once
#include <string>

#include <glm/vec3.hpp>

#include "engine/scene/scene.h"

namespace nusselt::test {

// A unit sphere of 256 x 128 segments with five levels, its normals inward, emitting 1 with
// albedo `albedo`: fine enough that an R = 64 view asking for 100 times the refinement
// (lod_pixels 0.01) fills its lists.
inline scene::Scene emitting_shell(float albedo) {
  scene::Scene s;
  scene::Material shell;
  shell.id = "shell";
  shell.albedo = glm::vec3(albedo);
  shell.emission = glm::vec3(1.0f);
  s.materials = {shell};
  s.add_instance(s.add_generated_mesh("shell", "sphere",
                                      scene::ParamSet{{"radius", 1.0}, {"segments", 256.0}, {"rings", 128.0},
                                                      {"levels", 5.0}, {"inward", true},
                                                      {"material", std::string("shell")}}));
  return s;
}

}  // namespace nusselt::test
