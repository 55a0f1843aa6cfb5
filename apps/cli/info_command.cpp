// `nusselt info`: which GL backends work here, and what each driver offers for compute.
#include <iostream>
#include <set>

#include <fmt/format.h>

#include "apps/cli/commands.h"
#include "engine/gl/context.h"
#include "engine/gl/gl_error.h"

namespace nusselt::cli {
namespace {

void print_info(gl::Backend backend, const gl::ContextInfo& i) {
  fmt::print("{}: OpenGL {}.{} core\n", gl::backend_name(backend), i.major, i.minor);
  fmt::print("  vendor                {}\n", i.vendor);
  fmt::print("  renderer              {}\n", i.renderer);
  fmt::print("  version               {}\n", i.version);
  fmt::print("  GLSL                  {}\n", i.glsl_version);
  fmt::print("  compute shared memory {} bytes\n", i.max_compute_shared_memory);
  fmt::print("  invocations per group {}\n", i.max_compute_invocations);
  fmt::print("  group size            {} x {} x {}\n", i.max_compute_group_size[0], i.max_compute_group_size[1],
             i.max_compute_group_size[2]);
  fmt::print("  group count           {} x {} x {}\n", i.max_compute_group_count[0], i.max_compute_group_count[1],
             i.max_compute_group_count[2]);
  fmt::print("  SSBO size             {} MiB\n", i.max_ssbo_size >> 20);
}

}  // namespace

void add_info_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("info", "Report every GL backend that works on this machine");
  auto backends = std::make_shared<std::vector<std::string>>();
  auto required = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--backend", *backends, "Only these backends (egl, osmesa, glfw)")->delimiter(',');
  cmd->add_option("--require", *required, "Fail unless these backends work")->delimiter(',');
  cmd->callback([backends, required, &status] {
    std::vector<gl::Backend> chosen;
    for (const auto& name : *backends) chosen.push_back(gl::parse_backend(name));
    if (chosen.empty()) chosen = gl::all_backends();
    std::set<gl::Backend> must;
    for (const auto& name : *required) {
      must.insert(gl::parse_backend(name));
      if (std::find(chosen.begin(), chosen.end(), gl::parse_backend(name)) == chosen.end())
        chosen.push_back(gl::parse_backend(name));
    }
    int working = 0;
    for (gl::Backend b : chosen) {
      try {
        auto context = gl::create_context(b);
        print_info(b, context->info());
        ++working;
      } catch (const gl::ContextError& e) {
        fmt::print("{}: not available: {}\n", gl::backend_name(b), e.what());
        if (must.count(b)) status = 1;
      }
    }
    if (working == 0) status = 1;
  });
}

}  // namespace nusselt::cli
