// The player: spawn at the scene's camera, ground following when walking (a ray down through
// Embree, past see-through surfaces and cards), free flight, respawn.
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "apps/game/player.h"
#include "engine/scene/flatten.h"
#include "engine/scene/scene_json.h"

namespace nusselt::game {
namespace {

TEST(Player, WalksOnTheOpaqueGroundAndFliesFreely) {
  const scene::Scene s = scene::read_scene_json(NUSSELT_TEST_DATA "/scenes/hillside.json");
  const scene::FlatScene flat = scene::flatten(s);
  Player player(flat, s.cameras.at(0));
  EXPECT_EQ(player.eye(), s.cameras.at(0).position);
  EXPECT_TRUE(player.flying());
  const glm::vec3 look = glm::normalize(s.cameras.at(0).target - s.cameras.at(0).position);
  EXPECT_GT(glm::dot(player.forward(), look), 0.9999f);

  float ground = 0;
  ASSERT_TRUE(player.ground_height(0, 0, ground));
  EXPECT_FLOAT_EQ(ground, 30.0f) << "the pillar's top (y = 30) is ground";
  ASSERT_TRUE(player.ground_height(-60, 20, ground));
  EXPECT_GT(ground, -40.0f);
  EXPECT_LT(ground, 40.0f);

  PlayerInput walk;
  walk.toggle_fly = true;
  player.update(walk, 0.0);
  EXPECT_FALSE(player.flying());
  PlayerInput ahead;
  ahead.move.z = 1;
  for (int k = 0; k < 10; ++k) {
    player.update(ahead, 0.1);
    ASSERT_TRUE(player.ground_height(player.eye().x, player.eye().z, ground));
    EXPECT_NEAR(player.eye().y, ground + 1.7f, 1e-3f) << "the eye stays 1.7 m above the ground";
  }
  const glm::vec3 walked = player.eye() - s.cameras.at(0).position;
  EXPECT_NEAR(glm::length(glm::vec2(walked.x, walked.z)), player.speed() * 1.0f, 1e-3f);

  PlayerInput fly;
  fly.toggle_fly = true;
  fly.move.y = 1;
  const float before = player.eye().y;
  player.update(fly, 0.5);
  EXPECT_TRUE(player.flying());
  EXPECT_GT(player.eye().y, before + 1.0f) << "flying rises on Space";

  PlayerInput back;
  back.respawn = true;
  player.update(back, 0.0);
  EXPECT_EQ(player.eye(), s.cameras.at(0).position);
}

}  // namespace
}  // namespace nusselt::game
