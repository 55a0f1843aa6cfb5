// `nusselt scene`: list the built-in scenes and generators, inspect a scene (load, validate,
// flatten, count), and export one to a scene file, optionally with binary mesh sets.
#include <fmt/format.h>

#include "apps/cli/commands.h"
#include "apps/cli/option_checks.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/flat_scene_files.h"
#include "engine/scene/flatten.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_json.h"
#include "content/scene_loader.h"

namespace nusselt::cli {
namespace {

void print_list() {
  fmt::print("built-in scenes:\n");
  for (const auto& b : scene::builtin_scenes()) fmt::print("  {:20} {}\n", b.name, b.summary);
  fmt::print("generators (for scene files):\n");
  for (const auto& g : scene::generators()) fmt::print("  {:20} {}\n", g.name, g.summary);
}

void print_info(const scene::Scene& s, double time) {
  const scene::FlatScene flat = scene::flatten(s, time);
  fmt::print("scene '{}': {} materials, {} meshes, {} cameras, {} suns\n", s.name, flat.materials.size(),
             s.meshes.size(), s.cameras.size(), s.suns.size());
  fmt::print("flattened at t = {} s: {} points, {} triangles over all levels, {} at the finest levels\n", time,
             flat.points.size(), flat.triangles.size(), flat.finest_triangles().size());
  for (const scene::FlatInstance& inst : flat.instances) {
    std::string levels;
    for (std::uint32_t l = 0; l < inst.level_count; ++l) {
      const auto& level = flat.levels[inst.first_level + l];
      levels += fmt::format("{}{}", l ? " / " : "", level.triangle_count);
    }
    fmt::print("  {:20} {:8} points  triangles per level {}\n", inst.name, inst.point_count, levels);
  }
  fmt::print("bounds: ({:.3f}, {:.3f}, {:.3f}) .. ({:.3f}, {:.3f}, {:.3f}) m\n", flat.bounds.min.x, flat.bounds.min.y,
             flat.bounds.min.z, flat.bounds.max.x, flat.bounds.max.y, flat.bounds.max.z);
}

}  // namespace

void add_scene_command(CLI::App& app, int& /*status*/) {
  auto* cmd = app.add_subcommand("scene", "Built-in scenes, scene files and mesh sets");
  cmd->require_subcommand(1);

  cmd->add_subcommand("list", "List the built-in scenes and the generators scene files can use")->callback(print_list);

  auto* info = cmd->add_subcommand("info", "Load, validate and flatten a scene; print its counts");
  auto spec = std::make_shared<std::string>();
  auto time = std::make_shared<double>(0.0);
  info->add_option("SCENE", *spec, "Built-in scene name, scene .json, .numeta mesh set or mesh file")->required();
  info->add_option("--time", *time, "Seconds since the start (places the suns)");
  info->callback([spec, time] { print_info(content::load_scene(*spec), *time); });

  auto* flat = cmd->add_subcommand("flatten", "Write the flattened GPU tables as .npy files (for the harness)");
  auto flat_source = std::make_shared<std::string>();
  auto flat_folder = std::make_shared<std::string>();
  auto flat_time = std::make_shared<double>(0.0);
  flat->add_option("SCENE", *flat_source, "Built-in scene name, scene .json, .numeta mesh set or mesh file")->required();
  flat->add_option("FOLDER", *flat_folder, "Where to write flat.json and the tables it names (points.CRC.npy, ...)")->required();
  flat->add_option("--time", *flat_time, "Seconds since the start (places the suns)");
  flat->callback([flat_source, flat_folder, flat_time] {
    const scene::FlatScene f = scene::flatten(content::load_scene(*flat_source), *flat_time);
    scene::write_flat_scene(f, *flat_folder);
    fmt::print("wrote {} ({} points, {} triangles over all levels)\n", *flat_folder, f.points.size(), f.triangles.size());
  });

  auto* out = cmd->add_subcommand("export", "Write a scene as a scene file (and mesh sets)");
  auto source = std::make_shared<std::string>();
  auto target = std::make_shared<std::string>();
  auto mesh_sets = std::make_shared<bool>(false);
  out->add_option("SCENE", *source, "Built-in scene name, scene .json, .numeta mesh set or mesh file")->required();
  out->add_option("OUT", *target, "The scene file to write (.json)")->required()->check(output_file({".json"}));
  out->add_flag("--mesh-sets", *mesh_sets, "Also write every mesh as a binary mesh set and refer to it");
  out->callback([source, target, mesh_sets] {
    scene::export_scene(content::load_scene(*source), *target, *mesh_sets);
    fmt::print("wrote {}{}\n", *target, *mesh_sets ? " and its mesh sets" : "");
  });
}

}  // namespace nusselt::cli
