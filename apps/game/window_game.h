// The game in a GLFW window: FPS controls, time-of-day keys, a Dear ImGui overlay, screenshots.
//   W A S D move, Space / C up and down in flight, right mouse button held: look around,
//   F toggles flying, R respawns, [ and ] halve and double the time speed, P pauses the sun,
//   F12 saves a screenshot, F1 hides and shows the overlay, Escape quits.
// The overlay is one compact panel, collapsible: frames per second, views per frame and the
// waiting points always; behind headers that start closed, the lighting statistics (staleness
// histogram, GPU times), the budget / resolution / time controls, and the hemisphere view of the
// lit point nearest the crosshair, enlarged.
#pragma once
#include <filesystem>

#include "apps/game/game_session.h"
#include "engine/gl/context.h"

namespace nusselt::game {

struct WindowOptions {
  int max_frames = 0;                  // stop after this many frames (0: until closed)
  std::filesystem::path screenshot;    // after the last frame (with max_frames), if set
  std::filesystem::path screenshot_dir = ".";  // where F12 saves
  bool overlay = true;
};

// Runs until the window closes (or max_frames); the context must be the GLFW window's.
void run_window(GameSession& session, gl::Context& context, const WindowOptions& options);

}  // namespace nusselt::game
