// The point of a triangle closest to a point: how far a finer surface lies from a coarser level
// (its geometric error, refinement.h) and where a point's lighting comes from on a coarser level
// (gi/lighting_lod.h).
#pragma once
#include <glm/vec3.hpp>

namespace nusselt::lod {

// Distance from p to triangle (a, b, c), by the closest point's Voronoi region (Ericson,
// Real-Time Collision Detection, 5.1.5).
double point_triangle_distance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);
// Barycentric weights of the point of triangle (a, b, c) closest to p: each in [0, 1], summing
// to 1 (Ericson, Real-Time Collision Detection, 5.1.5). A degenerate triangle gives its nearest
// vertex or edge point.
glm::vec3 closest_point_weights(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

}  // namespace nusselt::lod
