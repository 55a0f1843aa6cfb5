// Headless frames, PNG files and the stats CSV.
#include "apps/game/headless_game.h"

#include <stdexcept>

#include <fmt/format.h>

#include "engine/io/atomic_file.h"
#include "engine/io/image.h"
#include "engine/scene/point_table.h"

namespace nusselt::game {

const char* const kStatsColumns =
    "frame,game_time_s,scene_time_s,sun_elevation_deg,views,needed,waiting,overdue,visible,visible_pending,changed,"
    "schedule_ms,kernel_ms,resolve_ms,display_ms,cpu_ms,exposure,budget,regions_changed,display_triangles,"
    "display_cut_ms";

FrameRecord run_headless(GameSession& session, const HeadlessOptions& options) {
  if (options.frames < 1) throw std::invalid_argument("--frames must be at least 1");
  if (!(options.frame_time_s >= 0)) throw std::invalid_argument("the frame time must be >= 0");
  std::filesystem::create_directories(options.out);
  std::string csv = std::string(kStatsColumns) + "\n";
  FrameRecord r;
  for (int f = 0; f < options.frames; ++f) {
    if (f == options.step_frame) session.advance_scene_time(options.step_s);
    session.step(options.frame_time_s);
    const std::vector<std::uint8_t> rgb = session.render_pixels(options.frame_time_s);
    r = session.last_frame();
    io::write_png_srgb8(options.out / fmt::format("frame_{:04d}.png", f), session.display().width(),
                               session.display().height(), rgb);
    if (options.write_points) {
      const std::vector<glm::vec4> e4 = session.scheduler().read_irradiance();
      const std::vector<glm::vec4> l4 = session.scheduler().read_display();
      std::vector<glm::vec3> e(e4.begin(), e4.end()), l(l4.begin(), l4.end());
      scene::write_point_table(options.out / fmt::format("points_{:04d}.npy", f), session.flat(), {e, l});
    }
    const gi::FrameStats& g = r.gi;
    csv += fmt::format("{},{:.6f},{:.6f},{:.4f},{},{},{},{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.6g},{},{},"
                       "{},{:.3f}\n",
                       f,
                       r.game_time_s, r.scene_time_s, r.sun_elevation_deg, g.queued, g.needed, g.waiting, g.overdue,
                       g.visible, g.visible_pending, g.changed ? 1 : 0, g.schedule_ms, g.kernel_ms, g.resolve_ms,
                       r.display_ms, r.cpu_ms, r.exposure, g.budget, g.regions_changed,
                       r.display.triangles + 2 * r.display.skirts, r.display.cut_ms);
    if (options.on_frame) options.on_frame(f, r);
  }
  io::write_file_atomically(options.out / "stats.csv", csv);
  return r;
}

}  // namespace nusselt::game
