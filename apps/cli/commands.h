// The subcommands of the `nusselt` program. Each registers its options on the CLI11 app and
// returns the exit status it wants through the shared `status` slot.
#pragma once
#include <CLI/CLI.hpp>

namespace nusselt::cli {

void add_game_command(CLI::App& app, int& status);
void add_import_command(CLI::App& app, int& status);
void add_info_command(CLI::App& app, int& status);
void add_irradiance_command(CLI::App& app, int& status);
void add_reference_command(CLI::App& app, int& status);
void add_scene_command(CLI::App& app, int& status);
void add_selftest_command(CLI::App& app, int& status);
void add_shader_command(CLI::App& app, int& status);
void add_trace_command(CLI::App& app, int& status);

}  // namespace nusselt::cli
