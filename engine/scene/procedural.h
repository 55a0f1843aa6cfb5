// Procedural mesh generators, called by name with a ParamSet so that a scene file can name them
// and a scene can be written back exactly as it was made. Every generator is deterministic: the
// same parameters give bit-identical meshes on every machine (integer hashing, no std::
// distributions, whose output the standard leaves to the implementation).
//
// A generated mesh's material table holds placeholder materials that carry only the ids given in
// the parameters; the scene resolves them by id when it is flattened (scene/scene.h).
#pragma once
#include <string_view>
#include <vector>

#include "engine/scene/mesh.h"
#include "engine/scene/param_set.h"

namespace nusselt::scene {

struct Generator {
  std::string_view name;
  std::string_view summary;  // one line, parameters and defaults
  Mesh (*make)(const ParamSet& params, std::size_t max_triangles);
};

// Every generator, in a fixed order.
const std::vector<Generator>& generators();

// Most triangles one generator call may make unless the caller says otherwise (the valley's
// terrain has 340,000 over all its levels).
inline constexpr std::size_t kDefaultMaxGeneratedTriangles = std::size_t(1) << 24;

// Runs generator `name`; throws SceneError for an unknown name, ParamError for a bad or unknown
// parameter or one that would exceed `max_triangles`. The result passes validate(Mesh) and
// records the call in Mesh::source.
Mesh generate(std::string_view name, const ParamSet& params,
              std::size_t max_triangles = kDefaultMaxGeneratedTriangles);

}  // namespace nusselt::scene
