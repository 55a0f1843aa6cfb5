// The generators by name (engine/scene/procedural.cpp lists them): each makes a mesh from its
// parameters, within `max_triangles`, or throws ParamError naming the parameter.
#pragma once
#include <cstddef>

#include "engine/scene/mesh.h"
#include "engine/scene/param_set.h"

namespace nusselt::scene::procedural {

// Primitive shapes (shapes.cpp).
Mesh make_quad(const ParamSet& params, std::size_t max_triangles);
Mesh make_disk(const ParamSet& params, std::size_t max_triangles);
Mesh make_box(const ParamSet& params, std::size_t max_triangles);
Mesh make_sphere(const ParamSet& params, std::size_t max_triangles);
Mesh make_clouds(const ParamSet& params, std::size_t max_triangles);
// The heightfield terrain (terrain.cpp).
Mesh make_heightfield(const ParamSet& params, std::size_t max_triangles);
// Foliage cards planted on that terrain (foliage.cpp).
Mesh make_foliage(const ParamSet& params, std::size_t max_triangles);

}  // namespace nusselt::scene::procedural
