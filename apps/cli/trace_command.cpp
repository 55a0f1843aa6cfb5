// `nusselt trace SCENE --out image.png [--spp N --width W --height H --interactive]`: the CPU
// Whitted ray tracer (reference/whitted_tracer.h), offline to a PNG/PPM file or in the
// progressive view; without a display the interactive view falls back to the file.
#include <chrono>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <spdlog/spdlog.h>

#include "apps/cli/commands.h"
#include "apps/cli/exposure_option.h"
#include "apps/cli/option_checks.h"
#include "apps/cli/progress_bar.h"
#include "engine/gl/gl_error.h"
#include "apps/viewer/progressive_view.h"
#include "engine/raycast/ray_scene.h"
#include "engine/render/exposure.h"
#include "reference/whitted_tracer.h"
#include "engine/scene/flatten.h"
#include "content/scene_loader.h"

namespace nusselt::cli {
namespace {

struct TraceArgs {
  std::string scene, out, camera, exposure = "auto";
  int width = 640, height = 360, spp = 4, light_samples = 16, depth = 8, frames = 0;
  std::uint64_t seed = 1;
  double time = 0.0;
  bool interactive = false;
};

// The named camera, the scene's first, or one that frames the scene's bounds.
scene::Camera pick_camera(const scene::Scene& s, const scene::FlatScene& flat, const std::string& name) {
  for (const scene::Camera& c : s.cameras)
    if (name.empty() || c.name == name) return c;
  if (!name.empty()) throw std::invalid_argument(fmt::format("the scene has no camera '{}'", name));
  return scene::framing_camera(flat);
}

// The exposure given, or the key-value rule's (engine/render/exposure.h); 1 for an image that
// sees no light.
float exposure_for(const std::string& spec, const io::Image& image) {
  if (const float e = parse_exposure(spec); e > 0) return e;
  return render::key_exposure(render::log_luminance(image), render::kTraceKey).value_or(1.0f);
}

void run(const TraceArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const scene::Scene s = content::load_scene(a.scene);
  const scene::FlatScene flat = scene::flatten(s, a.time);
  const raycast::RayScene rays(flat);
  reference::TraceOptions options;
  options.width = a.width;
  options.height = a.height;
  options.supersampling = int(std::ceil(std::sqrt(double(a.spp)) - 1e-9));
  options.light_samples = a.light_samples;
  options.max_depth = a.depth;
  options.seed = a.seed;
  const scene::Camera camera = pick_camera(s, flat, a.camera);
  reference::WhittedTracer tracer(rays, camera, options);

  io::Image image;
  float exposure = 1.0f;
  bool shown = false;
  if (a.interactive) {
    try {
      viewer::ViewOptions view;
      view.max_frames = a.frames;
      view.exposure = a.exposure == "auto" ? exposure_for("auto", [&] {
        io::Image probe(a.width / 8 + 1, a.height / 8 + 1);
        for (int y = 0; y < probe.height; ++y)
          for (int x = 0; x < probe.width; ++x) probe.at(x, y) = tracer.preview(std::min(a.width - 1, 8 * x), std::min(a.height - 1, 8 * y));
        return probe;
      }()) : exposure_for(a.exposure, image);
      view.move_speed = std::max(0.1f, 0.25f * glm::length(flat.bounds.max - flat.bounds.min));
      const viewer::ViewResult result = viewer::run_progressive_view(tracer, camera, view);
      image = result.image;
      exposure = view.exposure;
      shown = true;
      fmt::print("interactive view: {} frames, {}\n", result.frames, result.converged ? "converged" : "closed before converging");
    } catch (const gl::ContextError& e) {
      spdlog::warn("no window ({}); rendering to the file instead", e.what());
    }
  }
  if (!shown) {
    ProgressBar bar("trace");
    image = tracer.render([&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    bar.finish();
    exposure = exposure_for(a.exposure, image);
  }
  io::write_image(a.out, image, exposure);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{}: {} x {}, {} samples per pixel, {} light samples, camera '{}', exposure {:.4g}\n", a.scene, a.width,
             a.height, options.supersampling * options.supersampling, a.light_samples, camera.name, exposure);
  fmt::print("wrote {} in {:.2f} s\n", a.out, seconds);
}

}  // namespace

void add_trace_command(CLI::App& app, int& /*status*/) {
  auto* cmd = app.add_subcommand("trace", "Render an image with the CPU Whitted ray tracer (Embree)");
  auto a = std::make_shared<TraceArgs>();
  cmd->add_option("SCENE", a->scene, "Built-in scene name, scene .json, .numeta mesh set or mesh file")->required();
  cmd->add_option("--out", a->out, "Image file (.png or .ppm)")->required()->check(output_file({".png", ".ppm"}));
  cmd->add_option("--width", a->width, "Image width in pixels")->check(whole_in(1, 16384));
  cmd->add_option("--height", a->height, "Image height in pixels")->check(whole_in(1, 16384));
  cmd->add_option("--spp", a->spp, "Samples per pixel (n x n jittered, rounded up to a square)")->check(whole_in(1, 4096));
  cmd->add_option("--light-samples", a->light_samples, "Emitter samples per shading point")->check(whole_in(1, 4096));
  cmd->add_option("--depth", a->depth, "Reflections and refractions followed")->check(whole_in(0, 64));
  cmd->add_option("--camera", a->camera, "Camera name (default: the scene's first, or a framing one)");
  cmd->add_option("--exposure", a->exposure,
                  "Multiplier before sRGB encoding, or 'auto' (the lit pixels' geometric mean luminance to 18 % grey)");
  cmd->add_option("--seed", a->seed, "Random seed");
  cmd->add_option("--time", a->time, "Seconds since the start (places the suns)");
  cmd->add_flag("--interactive", a->interactive, "Progressive view in a window (WASD, mouse); the file gets the last image");
  cmd->add_option("--frames", a->frames, "Interactive: stop after N frames or once converged (0: until closed)")
      ->check(whole_in(0, 1 << 30));
  cmd->callback([a] { run(*a); });
}

}  // namespace nusselt::cli
