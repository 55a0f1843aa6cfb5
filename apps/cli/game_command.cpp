// `nusselt game [SCENE]`: the game prototype (apps/game/). In a GLFW window by default; with
// --headless, N frames with the sun moving, written as PNGs with a stats CSV, on EGL.
#include <chrono>
#include <cstdlib>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "apps/cli/commands.h"
#include "apps/cli/exposure_option.h"
#include "apps/cli/option_checks.h"
#include "apps/game/game_session.h"
#include "apps/game/headless_game.h"
#include "apps/game/window_game.h"
#include "engine/gl/context.h"
#include "engine/gl/gl_error.h"
#include "content/scene_loader.h"

namespace nusselt::cli {
namespace {

struct GameArgs {
  std::string scene = "valley", out, exposure = "auto", coverage = "area", screenshot, backend;
  bool headless = false, points = false, no_warm_start = false, no_overlay = false, sharp_emitters = false,
       suns_in_views = false;
  int frames = 0, width = 0, height = 0, resolution = 16, step_frame = -1;  // 0 x 0: the mode's default size
  int views_per_group = 0;  // gi::KernelConfig::views_per_group (0: by the device)
  std::uint32_t budget = 256, max_wait = 120;
  double frame_time = 1.0 / 30.0, time = 0, time_speed = 10, blend = 0.25, lod_scale = 1, step = 0, budget_ms = 0;
  // The staleness bound holds within this many metres (BENCHMARKS.md, "The game before and after
  // issue 16": frames 0.72x as long, visible points relit sooner on the valley).
  float wait_distance = 150;
  float cloud_softness = render::CloudLook{}.softness_m;
  float display_error = 1;  // pixels (render/display_lod.h)
};

// Frame sizes when none is given: headless frames small enough for the benchmarks' display share on
// llvmpipe; the window as a player meets it (shrunk to the screen's work area by the GLFW context).
constexpr int kHeadlessWidth = 640, kHeadlessHeight = 360, kWindowWidth = 1280, kWindowHeight = 720;

void run(GameArgs a) {
  if ((a.width == 0) != (a.height == 0)) throw std::invalid_argument("--width and --height go together");
  if (a.width == 0) {
    a.width = a.headless ? kHeadlessWidth : kWindowWidth;
    a.height = a.headless ? kHeadlessHeight : kWindowHeight;
  }
  if (a.headless && a.out.empty()) throw std::invalid_argument("--headless needs --out DIR");
  if (a.headless && a.frames < 1) throw std::invalid_argument("--headless needs --frames N (N >= 1)");
  game::GameOptions options;
  options.scheduler.resolution = a.resolution;
  options.scheduler.coverage = a.coverage == "point" ? gi::Coverage::Point : gi::Coverage::Area;
  options.scheduler.max_wait = a.max_wait;
  options.scheduler.wait_distance = a.wait_distance;
  options.scheduler.blend_time_s = float(a.blend);
  options.scheduler.lod_scale = float(a.lod_scale);
  options.scheduler.sharp_emitters = a.sharp_emitters;
  options.scheduler.sun_light = !a.suns_in_views;
  options.scheduler.views_per_group = a.views_per_group;
  options.budget = a.budget;
  options.budget_ms = a.budget_ms;
  options.width = a.width;
  options.height = a.height;
  options.start_time_s = a.time;
  options.time_speed = a.time_speed;
  options.warm_start = !a.no_warm_start;
  options.exposure.fixed = parse_exposure(a.exposure);
  options.clouds.softness_m = a.cloud_softness;
  options.display_error_px = a.display_error;
  scene::Scene s = content::load_scene(a.scene);

  gl::ContextOptions context_options;
  context_options.width = a.width;
  context_options.height = a.height;
  context_options.title = fmt::format("Nusselt: {}", s.name);
  const gl::Backend backend =
      a.headless ? (a.backend.empty() ? gl::default_backend() : gl::parse_backend(a.backend)) : gl::Backend::Glfw;
  if (a.headless && backend == gl::Backend::Glfw) throw std::invalid_argument("--headless runs on egl or osmesa");
  std::unique_ptr<gl::Context> context;
  try {
    context = gl::create_context(backend, context_options);
  } catch (const gl::ContextError& e) {
    if (backend != gl::Backend::Glfw) throw;
    throw gl::ContextError(std::string(e.what()) + "; without a display, run the game with --headless --frames N --out DIR");
  }
  const auto start = std::chrono::steady_clock::now();
  game::GameSession session(std::move(s), options);
  fmt::print("{}: {} points, {} finest triangles; views at {}x{}, budget {} per frame, staleness bound {} frames\n",
             session.scene().name, session.flat().points.size(), session.flat().finest_triangles().size(), a.resolution,
             a.resolution, a.budget, a.max_wait);

  if (a.headless) {
    game::HeadlessOptions h;
    h.frames = a.frames;
    h.frame_time_s = a.frame_time;
    h.out = a.out;
    h.write_points = a.points;
    h.step_frame = a.step_frame;
    h.step_s = a.step;
    h.on_frame = [](int f, const game::FrameRecord& r) {
      // The GI passes' GPU time as one sum: llvmpipe's timestamps move the kernel's share between them.
      fmt::print("frame {:4d}: sun {:6.2f} deg, {:6d} views, {:6d} waiting, {:6d} of {:6d} visible not yet relit, "
                 "GI {:8.1f} ms, display {:6.1f} ms\n",
                 f, r.sun_elevation_deg, r.gi.queued, r.gi.waiting, r.gi.visible_pending, r.gi.visible,
                 r.gi.schedule_ms + r.gi.kernel_ms + r.gi.resolve_ms, r.display_ms);
      std::fflush(stdout);
    };
    game::run_headless(session, h);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print("wrote {} frames (frame_0000.png ...) and stats.csv to {} in {:.1f} s\n", a.frames, a.out, seconds);
    return;
  }
  game::WindowOptions w;
  w.max_frames = a.frames;
  w.screenshot = a.screenshot;
  w.overlay = !a.no_overlay;
  game::run_window(session, *context, w);
}

}  // namespace

void add_game_command(CLI::App& app, int& /*status*/) {
  auto* cmd = app.add_subcommand("game", "The game prototype: a window with FPS controls, or --headless frames");
  auto a = std::make_shared<GameArgs>();
  cmd->add_option("SCENE", a->scene, "Built-in scene name, scene .json, .numeta mesh set or mesh file (default: valley)");
  cmd->add_flag("--headless", a->headless, "No window: render --frames N to PNGs and stats.csv in --out DIR (EGL)");
  cmd->add_option("--out", a->out, "Headless: the output folder");
  cmd->add_option("--frames", a->frames, "Frames to run (window: 0 runs until closed)")->check(whole_in(0, 1 << 24));
  cmd->add_option("--width", a->width, "Frame width (default: window 1280, or what the screen offers; headless 640)")
      ->check(whole_in(16, 8192));
  cmd->add_option("--height", a->height, "Frame height (default: window 720; headless 360)")->check(whole_in(16, 8192));
  cmd->add_option("--res", a->resolution, "Hemisphere view resolution")->check(CLI::IsMember(view_resolutions()));
  cmd->add_option("--coverage", a->coverage, "Kernel coverage mode")->check(CLI::IsMember({"area", "point"}));
  cmd->add_option("--budget", a->budget, "Views per frame (points past the staleness bound are added)");
  cmd->add_option("--budget-ms", a->budget_ms,
                  "And at most the views that fit this much GI time (schedule and kernel ms; 0: no limit)")
      ->check(finite_in(0.0, 1e5));
  cmd->add_option("--max-wait", a->max_wait, "Staleness bound: frames a needed point may wait")->check(whole_in(1, 65535));
  cmd->add_option("--wait-distance", a->wait_distance,
                  "Metres within which the staleness bound holds; beyond, it grows with distance (0: everywhere)")
      ->capture_default_str()
      ->check(finite_in(0.0, 1e7));
  cmd->add_option("--blend", a->blend, "Seconds for new lighting to blend in (1 - 1/e of the way); 0: at once")
      ->check(finite_in(0.0, 60.0));
  cmd->add_flag("--sharp-emitters", a->sharp_emitters,
                "Shade emitters from samples below the pixel lattice (exact partial occlusion at R <= 32; slower)");
  cmd->add_flag("--suns-in-views", a->suns_in_views,
                "The views draw the suns instead of the sun pass lighting the relit points from them (as `irradiance`)");
  cmd->add_option("--views-per-group", a->views_per_group,
                  fmt::format("Views each kernel workgroup renders (1 to {0}; 0: by the device, {0} on a CPU "
                              "rasterizer, 1 on a GPU)",
                              NU_MAX_VIEWS_PER_GROUP))
      ->check(whole_in(0, int(NU_MAX_VIEWS_PER_GROUP)));
  cmd->add_option("--lod-scale", a->lod_scale, "Multiplies the distances at which lighting moves to finer levels")
      ->check(finite_in(1e-3, 1e3));
  cmd->add_option("--time", a->time, "Scene time of the first frame, seconds (places the sun)");
  cmd->add_option("--time-speed", a->time_speed, "Scene seconds per game second (0 holds the sun)")->check(finite_in(0.0, 1e6));
  cmd->add_option("--frame-time", a->frame_time, "Headless: game seconds per frame")->check(finite_in(0.0, 3600.0));
  cmd->add_option("--cloud-softness", a->cloud_softness,
                  "Metres over which the display blurs clouds' edges at their distance (0: exact, no blur)")
      ->check(finite_in(0.0, 1e4));
  cmd->add_option("--display-error", a->display_error,
                  "Pixels of geometric error the display's levels of detail may show (0: every finest level whole)")
      ->capture_default_str()
      ->check(finite_in(0.0, 64.0));
  cmd->add_option("--exposure", a->exposure, "Exposure, or 'auto' (adapts to the frame's mean log luminance)");
  cmd->add_flag("--points", a->points, "Headless: also write each frame's per-point table (points_NNNN.npy)");
  cmd->add_option("--step-at", a->step_frame, "Headless: at this frame the sun's clock jumps by --step seconds");
  cmd->add_option("--step", a->step, "Headless: seconds the sun's clock jumps at --step-at");
  cmd->add_flag("--no-warm-start", a->no_warm_start, "Keep the budget on the first frame too (it starts unlit)");
  cmd->add_option("--screenshot", a->screenshot, "Window: save the last frame (with --frames) to this PNG")
      ->check(output_file({".png"}));
  cmd->add_flag("--no-overlay", a->no_overlay, "Window: no Dear ImGui overlay (F1 hides and shows it)");
  cmd->add_option("--backend", a->backend, "Headless GL backend (egl, osmesa); default NUSSELT_GL_BACKEND or egl");
  cmd->callback([a] { run(*a); });
}

}  // namespace nusselt::cli
