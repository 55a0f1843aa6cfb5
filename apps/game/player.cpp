// FPS camera and ground following.
#include "apps/game/player.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/raycast/ray_scene.h"

namespace nusselt::game {

Player::Player(const scene::FlatScene& flat, const scene::Camera& spawn)
    : flat_(flat), spawn_(spawn), rays_(std::make_unique<raycast::RayScene>(flat)) {
  const glm::vec3 extent = flat.bounds.empty ? glm::vec3(100.0f) : flat.bounds.max - flat.bounds.min;
  far_ = std::max(100.0f, 4.0f * glm::length(extent));
  speed_ = std::clamp(0.01f * glm::length(extent), 2.0f, 30.0f);
  respawn();
}

Player::~Player() = default;

void Player::respawn() {
  eye_ = spawn_.position;
  const glm::vec3 d = glm::normalize(spawn_.target - spawn_.position);
  yaw_deg_ = glm::degrees(std::atan2(d.x, -d.z));
  pitch_deg_ = glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f)));
  fov_deg_ = spawn_.vertical_fov_deg;
  flying_ = true;
}

glm::vec3 Player::forward() const {
  const float yaw = glm::radians(yaw_deg_), pitch = glm::radians(pitch_deg_);
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

glm::mat4 Player::view() const { return glm::lookAt(eye_, eye_ + forward(), glm::vec3(0, 1, 0)); }

glm::mat4 Player::projection(float aspect) const {
  return glm::perspective(glm::radians(fov_deg_), aspect, 0.25f, far_);
}

bool Player::ground_height(float x, float z, float& height) const {
  // Down from above the scene, past see-through surfaces and cards (they are not ground).
  const float top = (flat_.bounds.empty ? 0.0f : flat_.bounds.max.y) + 10.0f;
  glm::vec3 origin(x, top, z);
  float t_near = 0;
  for (int crossing = 0; crossing < 64; ++crossing) {
    const raycast::Hit hit = rays_->intersect(origin, glm::vec3(0, -1, 0), t_near);
    if (!hit) return false;
    const gpu::GpuMaterial& m = flat_.materials[rays_->material(hit)];
    if (m.kind == NU_MATERIAL_DIFFUSE && glm::length(m.emission) == 0) {
      height = top - hit.t;
      return true;
    }
    t_near = raycast::next_t_near(hit.t);
  }
  return false;
}

void Player::update(const PlayerInput& in, double dt_s) {
  if (in.respawn) respawn();
  if (in.toggle_fly) flying_ = !flying_;
  yaw_deg_ = std::fmod(yaw_deg_ - in.yaw_deg, 360.0f);
  pitch_deg_ = std::clamp(pitch_deg_ + in.pitch_deg, -89.0f, 89.0f);
  const glm::vec3 f = forward();
  const glm::vec3 ahead = flying_ ? f : glm::normalize(glm::vec3(f.x, 0, f.z));
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  const float speed = speed_ * (flying_ ? 10.0f : 1.0f) * (in.sprint ? 4.0f : 1.0f);
  glm::vec3 step = right * in.move.x + ahead * in.move.z + (flying_ ? glm::vec3(0, in.move.y, 0) : glm::vec3(0));
  if (glm::length(step) > 1.0f) step = glm::normalize(step);
  eye_ += step * speed * float(dt_s);
  if (!flying_) {
    float ground = 0;
    if (ground_height(eye_.x, eye_.z, ground)) eye_.y = ground + eye_height_;
  }
}

}  // namespace nusselt::game
