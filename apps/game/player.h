// The player's camera: FPS controls over a scene. Walking keeps the eye at a fixed height above
// the ground under it (a ray straight down through the opaque surfaces, engine/raycast/ray_scene.h);
// flying moves freely. Respawn returns to the scene's camera.
#pragma once
#include <memory>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/scene/flatten.h"
#include "engine/scene/scene.h"

namespace nusselt::raycast {
class RayScene;
}

namespace nusselt::game {

struct PlayerInput {
  glm::vec3 move{0.0f};     // right, up, forward, each in [-1, 1]
  float yaw_deg = 0;        // look left (+) / right (-)
  float pitch_deg = 0;      // look up (+) / down (-)
  bool toggle_fly = false;
  bool respawn = false;
  bool sprint = false;
};

class Player {
 public:
  Player(const scene::FlatScene& flat, const scene::Camera& spawn);
  ~Player();

  void update(const PlayerInput& input, double dt_s);
  void respawn();

  glm::vec3 eye() const { return eye_; }
  glm::vec3 forward() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  bool flying() const { return flying_; }
  float speed() const { return speed_; }
  // Height of the opaque ground under (x, z), or none (returns false).
  bool ground_height(float x, float z, float& height) const;

 private:
  const scene::FlatScene& flat_;
  scene::Camera spawn_;
  std::unique_ptr<raycast::RayScene> rays_;
  glm::vec3 eye_{0.0f};
  float yaw_deg_ = 0, pitch_deg_ = 0, fov_deg_ = 60;
  float speed_ = 10;          // metres per second walking; flying is 10 x faster
  float eye_height_ = 1.7f;
  float far_ = 1e4f;
  bool flying_ = true;  // a spawn camera above the ground starts in flight
};

}  // namespace nusselt::game
