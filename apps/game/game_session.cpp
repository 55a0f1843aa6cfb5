// The game's frame: clocks, suns, player, scheduler; then the display.
#include "apps/game/game_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>

namespace nusselt::game {
GameSession::GameSession(scene::Scene scene, const GameOptions& options)
    : scene_(std::move(scene)), options_(options), flat_(scene::flatten(scene_, options.start_time_s)) {
  scene_time_s_ = options.start_time_s;
  shown_scene_time_s_ = scene_time_s_;
  player_ = std::make_unique<Player>(flat_, scene_.cameras.empty() ? scene::framing_camera(flat_) : scene_.cameras.front());
  scheduler_ = std::make_unique<gi::UpdateScheduler>(flat_, options.scheduler);
  display_ = std::make_unique<render::DisplayPass>(flat_, scheduler_->points(), scheduler_->display(), options.width,
                                                   options.height);
  display_->set_cloud_look(options.clouds);
  display_->set_lod_error(options.display_error_px);
}

GameSession::~GameSession() = default;

void GameSession::resize(int width, int height) { display_->resize(width, height); }

glm::mat4 GameSession::view_projection() const {
  return player_->projection(float(display_->width()) / float(display_->height())) * player_->view();
}

FrameRecord GameSession::step(double dt_s, const PlayerInput& input) {
  const auto start = std::chrono::steady_clock::now();
  game_time_s_ += dt_s;
  scene_time_s_ += dt_s * options_.time_speed;
  player_->update(input, dt_s);

  // Move the suns whose place changed: the scheduler wakes the points they concern (set_points).
  bool suns_moved = false;
  if (scene_time_s_ != shown_scene_time_s_) {
    for (const scene::Sun& sun : scene_.suns) {
      if (sun.period_s == 0) continue;
      // The flat scene follows, so that the view hierarchy's bounds can be refitted around the sun.
      const scene::FlatInstance* inst = scene::find_instance(flat_, sun.name);
      const std::vector<gpu::GpuPoint> moved = scene::sun_points(flat_, sun, scene_time_s_);
      std::copy(moved.begin(), moved.end(), flat_.points.begin() + inst->first_point);
      scene::refit_cluster_tree(flat_, flat_.cluster_tree, static_cast<std::uint32_t>(inst - flat_.instances.data()));
      scheduler_->set_points(inst->first_point, moved);
      display_->points_moved(*inst);
      suns_moved = true;
    }
    if (suns_moved) {
      scheduler_->set_cluster_nodes(flat_.cluster_tree.nodes);
      scheduler_->set_sun_time(scene_time_s_);
    }
    shown_scene_time_s_ = scene_time_s_;
  }

  gi::FrameInput in;
  in.camera = player_->eye();
  in.view_projection = view_projection();
  const bool warm_start = options_.warm_start && frames_ == 0;
  in.budget = warm_start ? static_cast<std::uint32_t>(flat_.points.size()) : options_.budget;
  in.budget_ms = warm_start ? 0.0 : options_.budget_ms;
  in.visible_only = warm_start;
  in.dt_s = dt_s;
  FrameRecord r;
  r.gi = scheduler_->update(in);
  ++frames_;
  r.game_time_s = game_time_s_;
  r.scene_time_s = scene_time_s_;
  if (!scene_.suns.empty()) {
    const glm::vec3 d = scene_.suns.front().direction_at(scene_time_s_);
    r.sun_elevation_deg = glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f)));
  }
  r.cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  last_ = r;
  return r;
}

void GameSession::render(GLuint framebuffer, double dt_s) {
  const auto start = std::chrono::steady_clock::now();
  display_->render(view_projection(), player_->eye(), dt_s, options_.exposure, framebuffer);
  add_display_times(start);
}

std::vector<std::uint8_t> GameSession::render_pixels(double dt_s) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::uint8_t> rgb = display_->render_to_pixels(view_projection(), player_->eye(), dt_s, options_.exposure);
  add_display_times(start);
  return rgb;
}

void GameSession::add_display_times(std::chrono::steady_clock::time_point start) {
  last_.cpu_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  last_.display_ms = display_->gpu_ms();
  last_.display = display_->draw_stats();
  last_.exposure = display_->exposure();
}

}  // namespace nusselt::game
