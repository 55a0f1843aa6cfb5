// nusselt: the one program of the project. Subcommands: game, import, info, irradiance, reference, scene,
// selftest, shader, trace.
#include <exception>
#include <string>

#include <spdlog/spdlog.h>

#include "apps/cli/commands.h"
#include "apps/cli/option_checks.h"

int main(int argc, char** argv) {
  CLI::App app{"Nusselt: unified dynamic global illumination"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Log GL debug messages and details");
  int status = 0;
  nusselt::cli::add_game_command(app, status);
  nusselt::cli::add_import_command(app, status);
  nusselt::cli::add_info_command(app, status);
  nusselt::cli::add_irradiance_command(app, status);
  nusselt::cli::add_reference_command(app, status);
  nusselt::cli::add_scene_command(app, status);
  nusselt::cli::add_selftest_command(app, status);
  nusselt::cli::add_shader_command(app, status);
  nusselt::cli::add_trace_command(app, status);
  nusselt::cli::check_numbers(app);
  if (const std::string unknown = nusselt::cli::unknown_subcommand(app, argc, argv); !unknown.empty()) {
    spdlog::error("{}", unknown);
    return 1;
  }
  app.parse_complete_callback([&] { spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info); });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return status;
}
