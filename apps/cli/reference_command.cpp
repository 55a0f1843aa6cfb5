// `nusselt reference SCENE --bounces B --mode consistent|physical --spp N --out FILE`: the CPU
// Monte Carlo reference of per-point irradiance, written with the columns of `nusselt irradiance`
// plus the standard error of E per channel.
#include <chrono>

#include <fmt/format.h>

#include "apps/cli/commands.h"
#include "apps/cli/option_checks.h"
#include "apps/cli/progress_bar.h"
#include "reference/irradiance_reference.h"
#include "engine/scene/flatten.h"
#include "engine/scene/point_table.h"
#include "content/scene_loader.h"

namespace nusselt::cli {
namespace {

struct ReferenceArgs {
  std::string scene, out, mode = "consistent";
  int bounces = 0;
  std::uint32_t spp = 4096, stride = 1;
  std::uint64_t seed = 1;
  double time = 0.0;
  bool float64 = false;
};

void run(const ReferenceArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const scene::FlatScene flat = scene::flatten(content::load_scene(a.scene), a.time);
  reference::ReferenceOptions options;
  options.model = a.mode == "physical" ? reference::Model::Physical : reference::Model::Consistent;
  options.bounces = a.bounces;
  options.samples = a.spp;
  options.seed = a.seed;
  if (a.stride > 1)
    for (std::uint32_t i = 0; i < flat.points.size(); i += a.stride) options.views.push_back(i);
  ProgressBar bar("reference");
  options.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  const reference::ReferenceSolution solution = reference::reference_irradiance(flat, options);
  bar.finish();
  scene::write_point_table(a.out, flat, {solution.irradiance, solution.radiance, &solution.standard_error},
                           a.float64 ? scene::Precision::Float64 : scene::Precision::Float32);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t views = options.views.empty() ? flat.points.size() : options.views.size();
  double worst = 0;
  for (std::size_t i = 0; i < flat.points.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (solution.irradiance[i][c] > 0) worst = std::max(worst, double(solution.standard_error[i][c] / solution.irradiance[i][c]));
  fmt::print("{}: {} points ({} estimated), {} model, {} bounces, {} samples per point and pass, {} rays\n", a.scene,
             flat.points.size(), views, a.mode, a.bounces, solution.samples, solution.rays);
  fmt::print("largest relative standard error {:.3e}\n", worst);
  fmt::print("wrote {} ({} rows: {} {}) in {:.2f} s\n", a.out, flat.points.size(), scene::kPointColumns,
             scene::kStandardErrorColumns, seconds);
}

}  // namespace

void add_reference_command(CLI::App& app, int& /*status*/) {
  auto* cmd = app.add_subcommand("reference", "Monte Carlo reference of per-point irradiance (CPU, Embree)");
  auto a = std::make_shared<ReferenceArgs>();
  cmd->add_option("SCENE", a->scene, "Built-in scene name, scene .json, .numeta mesh set or mesh file")->required();
  cmd->add_option("--out", a->out, "Output table (.npy or .csv)")->required()->check(output_file({".npy", ".csv"}));
  cmd->add_option("--mode", a->mode, "consistent: the kernel's vertex-radiance model; physical: path tracing")
      ->check(CLI::IsMember({"consistent", "physical"}));
  cmd->add_option("--bounces", a->bounces, "Bounces B")->check(whole_in(0, 100));
  cmd->add_option("--spp", a->spp, "Rays per point and pass (16 stratified sets, rounded up to squares)")->check(whole_in(1u, 1u << 24));
  cmd->add_option("--seed", a->seed, "Random seed (same seed, same numbers, any thread count)");
  cmd->add_option("--stride", a->stride, "Estimate every K-th point only (others get 0)")->check(whole_in(1u, 1u << 30));
  cmd->add_option("--time", a->time, "Seconds since the start (places the suns)");
  cmd->add_flag("--float64", a->float64, "Write .npy as float64 (default float32)");
  cmd->callback([a] { run(*a); });
}

}  // namespace nusselt::cli
