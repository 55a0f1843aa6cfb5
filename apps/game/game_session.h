// One running game: the scene, its moving suns, the player, the update scheduler and the display,
// advanced a frame at a time. The window (game/window_game.h) and the headless run
// (game/headless_game.h) drive the same session.
#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "gi/update_scheduler.h"
#include "apps/game/player.h"
#include "engine/render/display_pass.h"
#include "engine/scene/flatten.h"
#include "engine/scene/scene.h"

namespace nusselt::game {

struct GameOptions {
  gi::SchedulerConfig scheduler;
  std::uint32_t budget = 256;      // views per frame
  double budget_ms = 0.0;          // and at most this much GI time per frame, ms (0: no limit)
  int width = 640, height = 360;
  double start_time_s = 0;         // scene time of the first frame (the sun's place)
  double time_speed = 1;           // scene seconds per game second (0 holds the sun)
  // The first frame lights every point it shows, whatever the budget (gi::FrameInput::visible_only:
  // the points out of view follow by priority).
  bool warm_start = true;
  render::ExposureSettings exposure;
  render::CloudLook clouds;  // how the display softens clouds
  float display_error_px = 1;  // the display's levels of detail (render/display_lod.h; 0: finest levels)
};

struct FrameRecord {
  gi::FrameStats gi;
  double game_time_s = 0;   // since the start
  double scene_time_s = 0;  // the suns' clock
  double sun_elevation_deg = 0;  // of the first sun, seen from its orbit centre
  double cpu_ms = 0;        // wall time of the frame's work: step() and the display (render or render_pixels)
  double display_ms = 0;    // GPU time of the display pass
  render::DisplayDrawStats display;  // what its opaque pass drew
  float exposure = 1;
};

class GameSession {
 public:
  // Flattens the scene at the start time; needs a current GL 4.3 context.
  GameSession(scene::Scene scene, const GameOptions& options);
  ~GameSession();

  // Advances the clocks by dt (the suns by dt * time_speed), moves the player, relights within
  // the budget. Call render() after it.
  FrameRecord step(double dt_s, const PlayerInput& input = {});
  const FrameRecord& last_frame() const { return last_; }
  // Draws the frame into `framebuffer` (0: the window) or returns its RGB pixels; step()'s record
  // gets the display's times added.
  void render(GLuint framebuffer, double dt_s);
  std::vector<std::uint8_t> render_pixels(double dt_s);

  const scene::Scene& scene() const { return scene_; }
  const scene::FlatScene& flat() const { return flat_; }
  Player& player() { return *player_; }
  gi::UpdateScheduler& scheduler() { return *scheduler_; }
  render::DisplayPass& display() { return *display_; }
  GameOptions& options() { return options_; }
  void resize(int width, int height);
  // Moves the suns' clock on by `seconds` at the next step, on top of the time speed.
  void advance_scene_time(double seconds) { scene_time_s_ += seconds; }
  glm::mat4 view_projection() const;

 private:
  void add_display_times(std::chrono::steady_clock::time_point start);

  scene::Scene scene_;
  GameOptions options_;
  scene::FlatScene flat_;
  std::unique_ptr<Player> player_;
  std::unique_ptr<gi::UpdateScheduler> scheduler_;
  std::unique_ptr<render::DisplayPass> display_;
  double game_time_s_ = 0, scene_time_s_ = 0, shown_scene_time_s_ = -1;
  std::uint32_t frames_ = 0;
  FrameRecord last_;
};

}  // namespace nusselt::game
