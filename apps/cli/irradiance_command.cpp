// `nusselt irradiance SCENE --res 32 --bounces B --out FILE`: per-point irradiance of any scene
// (built-in, scene file, mesh set or mesh file), written as .npy or .csv, with timing and view
// statistics per pass.
#include <chrono>

#include <fmt/format.h>

#include "apps/cli/commands.h"
#include "apps/cli/option_checks.h"
#include "gi/irradiance_solver.h"
#include "engine/gl/context.h"
#include "engine/scene/flatten.h"
#include "engine/scene/point_table.h"
#include "content/scene_loader.h"

namespace nusselt::cli {
namespace {

struct IrradianceArgs {
  std::string scene, out, backend, coverage = "area", mode = "jacobi";
  int res = 32, bounces = 0, views_per_group = 0;
  double tolerance = 0.0, time = 0.0, lod_pixels = gi::kDefaultLodPixels;
  std::uint32_t chunk = 1024, stride = 1;
  bool float64 = false, no_lod = false, profile = false, sharp_emitters = false, static_patches = false,
       suns_in_views = false;
};

// What each pass of the kernel costs on these views: one emitters-only pass per stage of
// NU_PROFILE_STAGE, each run twice (the first compiles the variant), the second's GPU time kept;
// a pass's time is its stage's minus the one before.
void print_pass_profile(const scene::FlatScene& flat, gi::SolveOptions options, std::size_t views) {
  static const char* const kStages[] = {"walk the cut, draw nothing", "depth pass", "id pass",
                                        "optical-depth pass (see-through scenes)", "shade pass and sums"};
  options.bounces = 0;
  options.tolerance = 0;
  double times[5];
  for (int stage = 0; stage < 5; ++stage) {
    options.kernel.profile_stage = stage;
    gi::solve_irradiance(flat, options);
    times[stage] = gi::solve_irradiance(flat, options).passes[0].gpu_ms;
  }
  fmt::print("\nper-pass profile, emitters only ({} views):\n", views);
  fmt::print("| stage | adds | GPU ms | ms per view | share |\n|---|---|---|---|---|\n");
  for (int stage = 0; stage < 5; ++stage) {
    const double own = stage == 0 ? times[0] : times[stage] - times[stage - 1];
    fmt::print("| {} | {} | {:.1f} | {:.4f} | {:.0f} % |\n", stage, kStages[stage], own, own / double(views),
               100.0 * own / times[4]);
  }
}

void run(const IrradianceArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const scene::FlatScene flat = scene::flatten(content::load_scene(a.scene), a.time);
  auto context = gl::create_context(a.backend.empty() ? gl::default_backend() : gl::parse_backend(a.backend));
  gi::SolveOptions options;
  options.kernel.resolution = a.res;
  options.kernel.coverage = a.coverage == "point" ? gi::Coverage::Point : gi::Coverage::Area;
  options.bounces = a.bounces;
  options.mode = a.mode == "in-place" ? gi::BounceMode::InPlace : gi::BounceMode::Jacobi;
  options.tolerance = a.tolerance;
  options.chunk = a.chunk;
  options.lod = !a.no_lod;
  options.radiance_refinement = !a.static_patches;
  options.kernel.lod_pixels = static_cast<float>(a.lod_pixels);
  options.kernel.sharp_emitters = a.sharp_emitters;
  options.kernel.sun_light = !a.suns_in_views;
  options.kernel.views_per_group = a.views_per_group;
  if (a.stride > 1)
    for (std::uint32_t i = 0; i < flat.points.size(); i += a.stride) options.views.push_back(i);
  const gi::Solution solution = gi::solve_irradiance(flat, options);
  scene::write_point_table(a.out, flat, {solution.irradiance, solution.radiance},
                           a.float64 ? scene::Precision::Float64 : scene::Precision::Float32);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::size_t views = options.views.empty() ? flat.points.size() : options.views.size();
  fmt::print("{}: {} points ({} rendered), {} finest-level triangles, R = {}, {} coverage, LOD {}, {} bounces ({})\n",
             a.scene, flat.points.size(), views, solution.finest_triangles, a.res, a.coverage, a.no_lod ? "off" : "on",
             a.bounces, a.mode);
  fmt::print("| pass | relative change | GPU ms | views/s | visited per view | rasterized per view | culled per view | "
             "recorded per view | walked again | queue overflows |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const gi::PassStats& p : solution.passes)
    fmt::print("| {} | {:.3e} | {:.1f} | {:.0f} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {} | {} |\n", p.pass,
               p.relative_change, p.gpu_ms, p.gpu_ms > 0 ? p.views / (p.gpu_ms / 1000) : 0.0,
               p.triangles_visited_per_view, p.triangles_rasterized_per_view, p.triangles_culled_per_view,
               p.triangles_recorded_per_view, p.views_walked_again, p.queue_overflows);
  if (!solution.passes.empty() && solution.passes.front().sun_gpu_ms > 0)
    fmt::print("sun pass: {:.1f} GPU ms of pass 0's, {:.1f} finest triangles tested per point\n",
               solution.passes.front().sun_gpu_ms, solution.passes.front().sun_triangles_tested_per_view);
  if (a.tolerance > 0)
    fmt::print("{} (tolerance {:g})\n", solution.converged ? "converged" : "not converged", a.tolerance);
  fmt::print("wrote {} ({} rows: {}) in {:.2f} s\n", a.out, flat.points.size(), scene::kPointColumns, seconds);
  if (a.profile) print_pass_profile(flat, options, views);
}

}  // namespace

void add_irradiance_command(CLI::App& app, int& /*status*/) {
  auto* cmd = app.add_subcommand("irradiance", "Per-point irradiance of a scene, written as .npy or .csv");
  auto a = std::make_shared<IrradianceArgs>();
  cmd->add_option("SCENE", a->scene, "Built-in scene name, scene .json, .numeta mesh set or mesh file")->required();
  cmd->add_option("--out", a->out, "Output table (.npy or .csv)")->required()->check(output_file({".npy", ".csv"}));
  cmd->add_option("--res", a->res, "View resolution")->check(CLI::IsMember(view_resolutions()));
  cmd->add_option("--bounces", a->bounces, "Bounces B (B + 1 passes; 0: emitters only)")->check(whole_in(0, 1000));
  cmd->add_option("--tolerance", a->tolerance, "Stop once the relative change per pass is below this")
      ->check(finite_in(0.0, 1.0));
  cmd->add_option("--mode", a->mode, "Bounce iteration")->check(CLI::IsMember({"jacobi", "in-place"}));
  cmd->add_option("--coverage", a->coverage, "Kernel coverage")->check(CLI::IsMember({"area", "point"}));
  cmd->add_option("--chunk", a->chunk, "Views per dispatch")->check(whole_in(1u, 1u << 20));
  cmd->add_option("--time", a->time, "Seconds since the start (places the suns)");
  cmd->add_option("--backend", a->backend, "GL backend (egl, osmesa, glfw); default NUSSELT_GL_BACKEND or egl");
  cmd->add_flag("--float64", a->float64, "Write .npy as float64 (default float32)");
  cmd->add_flag("--no-lod", a->no_lod, "Every view draws the finest levels (no LOD selection)");
  cmd->add_flag("--static-patches", a->static_patches,
                "Flat patches refine by their levels' shading error alone, not by the radiance they show");
  cmd->add_flag("--sharp-emitters", a->sharp_emitters,
                "Shade emitters from samples below the pixel lattice (exact partial occlusion at R <= 32; slower)");
  cmd->add_flag("--suns-in-views", a->suns_in_views,
                "Light from the suns as the views' pixels see them, not from the sun pass's rays (the way before "
                "the sun pass: wrong for a low sun behind an edge; for comparisons)");
  cmd->add_option("--views-per-group", a->views_per_group,
                  fmt::format("Views each kernel workgroup renders (1 to {0}; 0: by the device, {0} on a CPU "
                              "rasterizer, 1 on a GPU)",
                              NU_MAX_VIEWS_PER_GROUP))
      ->check(whole_in(0, int(NU_MAX_VIEWS_PER_GROUP)));
  cmd->add_flag("--profile", a->profile,
                "Also time each pass of the kernel on the same views (emitters only, every variant twice)");
  cmd->add_option("--lod-pixels", a->lod_pixels,
                  "Refine a triangle where its level's geometric error spans more than this many view pixels")
      ->check(finite_in(1e-3, 1e3));
  cmd->add_option("--stride", a->stride, "Report every K-th point only (the others get E = 0): a probe of a large scene; with --bounces, "
                  "every pass but the last still renders every point, whose light the probes receive")
      ->check(whole_in(1u, 1u << 30));
  cmd->callback([a] { run(*a); });
}

}  // namespace nusselt::cli
