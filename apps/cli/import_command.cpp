// `nusselt import IN... -o OUT.numeta [--levels N ...]`: mesh files in, one binary mesh set with its
// LOD hierarchy out (content/lod/lod_builder.h); `nusselt import --check MESHSET` checks and
// tabulates an existing set.
#include <chrono>

#include <fmt/format.h>

#include "apps/cli/commands.h"
#include "apps/cli/option_checks.h"
#include "apps/cli/progress_bar.h"
#include "content/import/mesh_import.h"
#include "content/lod/lod_builder.h"
#include "content/lod/lod_check.h"
#include "content/lod/mesh_merge.h"
#include "engine/scene/mesh_format.h"
#include "engine/scene/scene_error.h"

namespace nusselt::cli {
namespace {

struct ImportArgs {
  std::vector<std::string> inputs;
  std::string out, check;
  int levels = 4;
  float budget_ratio = 4.0f, voxel_size = 0.0f, adaptivity = 0.0f, metres_per_unit = 1.0f;
};

void print_table(const scene::Mesh& mesh, const content::LodCheck& check) {
  fmt::print("| level | triangles | geometric error (m) | refinement distance (m) |\n|---|---|---|---|\n");
  for (std::size_t l = 0; l < check.levels.size(); ++l)
    fmt::print("| {} | {} | {:.4g} | {:.4g} |\n", l, check.levels[l].triangles, check.levels[l].geometric_error,
               check.levels[l].distance_threshold);
  fmt::print("{} points, {} materials\n", mesh.points.size(), mesh.materials.size());
}

int run_check(const ImportArgs& a) {
  const scene::Mesh mesh = scene::read_mesh_set(a.check);
  const content::LodCheck check = content::check_lod(mesh);
  print_table(mesh, check);
  for (const std::string& p : check.problems) fmt::print(stderr, "{}: {}\n", a.check, p);
  fmt::print("{}: {}\n", a.check, check.problems.empty() ? "every LOD invariant holds" : "INVALID");
  return check.problems.empty() ? 0 : 1;
}

int run_import(const ImportArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  if (a.inputs.empty()) throw std::invalid_argument("nothing to import: give mesh files (or --check MESHSET)");
  if (a.out.empty()) throw std::invalid_argument("give the output mesh set with -o OUT.numeta");
  content::ImportOptions import_options;
  import_options.metres_per_unit = a.metres_per_unit;
  content::LodOptions lod;
  lod.levels = a.levels;
  lod.budget_ratio = a.budget_ratio;
  lod.voxel_size = a.voxel_size;
  lod.adaptivity = a.adaptivity;
  ProgressBar bar("import");
  std::vector<scene::Mesh> parts;
  for (std::size_t i = 0; i < a.inputs.size(); ++i) {
    content::ImportResult imported = content::import_mesh_file(a.inputs[i], import_options);
    for (const std::string& w : imported.warnings) fmt::print(stderr, "{}: {}\n", a.inputs[i], w);
    lod.progress = [&](const std::string&, int done, int total) {
      bar.update(i * 100 + std::size_t(100.0 * done / std::max(1, total)), a.inputs.size() * 100);
    };
    content::LodReport report;
    try {
      parts.push_back(content::build_lod(imported.mesh, lod, &report));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}: {}", a.inputs[i], e.what()));
    }
    fmt::print("{}: {} ({}), triangles per level:", a.inputs[i], report.summary(), report.why);
    for (std::size_t n : report.triangles) fmt::print(" {}", n);
    fmt::print("\n");
  }
  bar.finish();
  scene::Mesh mesh = content::merge_meshes(parts);
  mesh.name = std::filesystem::path(a.out).stem().string();
  std::filesystem::path out(a.out);
  if (out.extension() != scene::kMetaExtension)
    throw std::invalid_argument(fmt::format("{}: the output must be a mesh set's {} file", a.out, scene::kMetaExtension));
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  scene::write_mesh_set(mesh, out);
  const content::LodCheck check = content::check_lod(mesh);
  print_table(mesh, check);
  if (!check.problems.empty()) throw scene::SceneError(fmt::format("{}: {}", a.out, check.problems.front()));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("wrote {} in {:.2f} s\n", a.out, seconds);
  return 0;
}

}  // namespace

void add_import_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("import", "Mesh files (OBJ+MTL, PLY, STL, OFF, glTF) in, a mesh set with LOD levels out");
  auto a = std::make_shared<ImportArgs>();
  cmd->add_option("IN", a->inputs, "Mesh files, merged into one mesh set");
  cmd->add_option("-o,--out", a->out, "Output mesh set (.numeta; its .nupoints and .nulod go beside it)")
      ->check(output_file({std::string(scene::kMetaExtension)}));
  cmd->add_option("--check", a->check, "Check a mesh set's LOD invariants and print its levels (no import)");
  cmd->add_option("--levels", a->levels, "Levels, the source included")->check(whole_in(1, int(NU_MAX_LOD_LEVELS)));
  cmd->add_option("--budget-ratio", a->budget_ratio, "Triangles of a level per triangle of the next coarser one")
      ->check(finite_in(1.5f, 64.0f));
  cmd->add_option("--voxel-size", a->voxel_size, "Voxel size of the finest remeshed level, metres (0: the mean edge length)")
      ->check(finite_in(0.0f, 1e6f));
  cmd->add_option("--adaptivity", a->adaptivity, "OpenVDB volumeToMesh adaptivity")->check(finite_in(0.0f, 1.0f));
  cmd->add_option("--metres-per-unit", a->metres_per_unit, "Scale of OBJ, PLY, STL and OFF files")->check(finite_in(1e-9f, 1e9f));
  cmd->callback([a, &status] { status = a->check.empty() ? run_import(*a) : run_check(*a); });
}

}  // namespace nusselt::cli
