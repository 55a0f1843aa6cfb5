// The CPU reference's geometry: Embree's BVH over a flattened scene's finest-level triangles
// (what the kernel draws with LOD off), plus analytic spheres and quads for scenes the tracer
// builds itself. Embree stays inside ray_scene.cpp: nothing that includes this header sees it.
#pragma once
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "shaders/gpu_layout.h"
#include "engine/scene/flatten.h"

namespace nusselt::raycast {

struct Sphere {
  glm::vec3 centre{0.0f};
  float radius = 1.0f;
  std::uint32_t material = 0;  // index into the flat scene's material table
};

// A planar parallelogram-or-not quad, corners counter-clockwise seen from its front.
struct Quad {
  glm::vec3 corners[4];
  std::uint32_t material = 0;
};

enum class Primitive { None, Triangle, Sphere, Quad };

struct Hit {
  Primitive primitive = Primitive::None;
  std::uint32_t index = 0;  // into triangles(), the spheres or the quads
  float t = std::numeric_limits<float>::infinity();
  float u = 0, v = 0;       // triangle: weights of corners b and c (a gets 1 - u - v)
  glm::vec3 normal{0.0f};   // unit geometric normal of the front side (not flipped towards the ray)

  explicit operator bool() const { return primitive != Primitive::None; }
  bool front_facing(const glm::vec3& direction) const;  // the ray arrives at the front side
};

// Where to look for the next crossing along a ray after one at t: far enough that the same
// triangle (or its neighbour across the edge the ray went through) is not found again, a few
// float ulps of t.
inline float next_t_near(float t) { return t + std::max(t * 1e-6f, 1e-30f); }

class RayScene {
 public:
  // Builds the BVH (Embree's robust mode: watertight along shared edges) over `flat`'s
  // finest-level triangles and the given analytic primitives. `flat` must outlive the scene.
  explicit RayScene(const scene::FlatScene& flat, std::vector<Sphere> spheres = {}, std::vector<Quad> quads = {});
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // The nearest hit along origin + t * direction with t in [t_near, t_far], or none.
  // Thread-safe (Embree queries are read-only).
  Hit intersect(const glm::vec3& origin, const glm::vec3& direction, float t_near,
                float t_far = std::numeric_limits<float>::infinity()) const;

  const scene::FlatScene& flat() const { return flat_; }
  const std::vector<gpu::GpuTriangle>& triangles() const { return triangles_; }
  const std::vector<Sphere>& spheres() const { return spheres_; }
  const std::vector<Quad>& quads() const { return quads_; }
  // The material of a hit's primitive.
  std::uint32_t material(const Hit& hit) const;
  // A length below which two points of the scene count as the same (a few float ulps of its extent).
  float epsilon() const { return epsilon_; }

 private:
  struct Embree;
  const scene::FlatScene& flat_;
  std::vector<gpu::GpuTriangle> triangles_;
  std::vector<Sphere> spheres_;
  std::vector<Quad> quads_;
  float epsilon_ = 1e-6f;
  std::unique_ptr<Embree> embree_;
};

}  // namespace nusselt::raycast
