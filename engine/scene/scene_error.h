// Errors of the scene layer. A SceneError is for untrusted input (scene files, mesh files,
// generator parameters): its message says which file, which field or byte, and what was
// expected, so that a user can fix the input without reading code.
#pragma once
#include <stdexcept>
#include <string>

namespace nusselt::scene {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nusselt::scene
