// Embree 3 behind RayScene: one device, one scene with up to three geometries (triangles,
// sphere points, quads), committed once and then only queried.
#include "engine/raycast/ray_scene.h"

#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace nusselt::raycast {
namespace {

constexpr unsigned kTriangles = 0, kSpheres = 1, kQuads = 2;  // geometry ids, in attach order

// Embree reports errors through the device; an exception must not unwind through its C code,
// so the builder checks the device after the calls that can fail.
void check(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE) throw std::runtime_error(fmt::format("Embree: {} failed (error {})", what, int(code)));
}

}  // namespace

struct RayScene::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  unsigned ids[3] = {RTC_INVALID_GEOMETRY_ID, RTC_INVALID_GEOMETRY_ID, RTC_INVALID_GEOMETRY_ID};
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

bool Hit::front_facing(const glm::vec3& direction) const { return glm::dot(normal, direction) < 0.0f; }

RayScene::RayScene(const scene::FlatScene& flat, std::vector<Sphere> spheres, std::vector<Quad> quads)
    : flat_(flat), triangles_(flat.finest_triangles()), spheres_(std::move(spheres)), quads_(std::move(quads)),
      embree_(std::make_unique<Embree>()) {
  Embree& e = *embree_;
  e.device = rtcNewDevice(nullptr);
  if (!e.device) throw std::runtime_error(fmt::format("Embree: cannot create a device (error {})", int(rtcGetDeviceError(nullptr))));
  e.scene = rtcNewScene(e.device);
  rtcSetSceneFlags(e.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(e.scene, RTC_BUILD_QUALITY_HIGH);

  float extent = 0.0f;
  auto grow = [&](const glm::vec3& p) { extent = std::max(extent, std::max(std::abs(p.x), std::max(std::abs(p.y), std::abs(p.z)))); };
  if (!triangles_.empty()) {
    RTCGeometry g = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), flat.points.size()));
    for (std::size_t i = 0; i < flat.points.size(); ++i) {
      const glm::vec3& p = flat.points[i].position;
      v[3 * i] = p.x, v[3 * i + 1] = p.y, v[3 * i + 2] = p.z;
      grow(p);
    }
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), triangles_.size()));
    for (std::size_t i = 0; i < triangles_.size(); ++i)
      idx[3 * i] = triangles_[i].a, idx[3 * i + 1] = triangles_[i].b, idx[3 * i + 2] = triangles_[i].c;
    rtcCommitGeometry(g);
    e.ids[kTriangles] = rtcAttachGeometry(e.scene, g);
    rtcReleaseGeometry(g);
  }
  if (!spheres_.empty()) {
    RTCGeometry g = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* v = static_cast<glm::vec4*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                              sizeof(glm::vec4), spheres_.size()));
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
      if (!(spheres_[i].radius > 0.0f)) throw std::invalid_argument(fmt::format("sphere {}: radius must be positive", i));
      v[i] = glm::vec4(spheres_[i].centre, spheres_[i].radius);
      grow(glm::abs(spheres_[i].centre) + spheres_[i].radius);
    }
    rtcCommitGeometry(g);
    e.ids[kSpheres] = rtcAttachGeometry(e.scene, g);
    rtcReleaseGeometry(g);
  }
  if (!quads_.empty()) {
    RTCGeometry g = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_QUAD);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), 4 * quads_.size()));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                                                               4 * sizeof(unsigned), quads_.size()));
    for (std::size_t i = 0; i < quads_.size(); ++i)
      for (int k = 0; k < 4; ++k) {
        const glm::vec3& p = quads_[i].corners[k];
        v[3 * (4 * i + k)] = p.x, v[3 * (4 * i + k) + 1] = p.y, v[3 * (4 * i + k) + 2] = p.z;
        idx[4 * i + k] = unsigned(4 * i + k);
        grow(p);
      }
    rtcCommitGeometry(g);
    e.ids[kQuads] = rtcAttachGeometry(e.scene, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(e.scene);
  check(e.device, "building the BVH");
  epsilon_ = std::max(1e-6f, extent * 1e-6f);
}

RayScene::~RayScene() = default;

Hit RayScene::intersect(const glm::vec3& origin, const glm::vec3& direction, float t_near, float t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = origin.x, rh.ray.org_y = origin.y, rh.ray.org_z = origin.z;
  rh.ray.dir_x = direction.x, rh.ray.dir_y = direction.y, rh.ray.dir_z = direction.z;
  rh.ray.tnear = t_near;
  rh.ray.tfar = t_far;
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->scene, &context, &rh);
  Hit hit;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.t = rh.ray.tfar;
  hit.index = rh.hit.primID;
  hit.u = rh.hit.u;
  hit.v = rh.hit.v;
  if (rh.hit.geomID == embree_->ids[kTriangles]) {
    hit.primitive = Primitive::Triangle;
    const gpu::GpuTriangle& t = triangles_[hit.index];
    const glm::vec3 a = flat_.points[t.a].position, b = flat_.points[t.b].position, c = flat_.points[t.c].position;
    hit.normal = glm::normalize(glm::cross(b - a, c - a));
  } else if (rh.hit.geomID == embree_->ids[kSpheres]) {
    hit.primitive = Primitive::Sphere;
    hit.normal = glm::normalize(origin + hit.t * direction - spheres_[hit.index].centre);
  } else {
    hit.primitive = Primitive::Quad;
    const glm::vec3* q = quads_[hit.index].corners;
    hit.normal = glm::normalize(glm::cross(q[2] - q[0], q[3] - q[1]));
  }
  if (!(glm::dot(hit.normal, hit.normal) > 0.5f)) hit.normal = glm::vec3(0.0f);  // degenerate
  return hit;
}

std::uint32_t RayScene::material(const Hit& hit) const {
  switch (hit.primitive) {
    case Primitive::Triangle: return triangles_[hit.index].material;
    case Primitive::Sphere: return spheres_[hit.index].material;
    case Primitive::Quad: return quads_[hit.index].material;
    default: throw std::logic_error("material of no hit");
  }
}

}  // namespace nusselt::raycast
