// The game without a window (`nusselt game --headless`): N frames at a fixed frame time with the
// sun moving, each written as a PNG, and one stats CSV row per frame. Needs no display (EGL).
#pragma once
#include <filesystem>
#include <functional>
#include <string>

#include "apps/game/game_session.h"

namespace nusselt::game {

struct HeadlessOptions {
  int frames = 8;
  double frame_time_s = 1.0 / 30.0;   // game seconds per frame
  std::filesystem::path out;          // the folder (created): frame_NNNN.png, stats.csv
  bool write_points = false;          // points_NNNN.npy: the resolved per-point table of each frame
  // At this frame (>= 0) the suns' clock jumps by step_s, all at once: the full-refresh benchmark.
  int step_frame = -1;
  double step_s = 0;
  // Called after each frame (progress).
  std::function<void(int frame, const FrameRecord&)> on_frame;
};

// The stats CSV's header: one column per FrameRecord field.
extern const char* const kStatsColumns;

// Runs the frames; returns the last frame's record. Throws io::IoError if a file cannot be written.
FrameRecord run_headless(GameSession& session, const HeadlessOptions& options);

}  // namespace nusselt::game
