// `nusselt selftest`: runs the compute self-test (exact reduction, std430 layouts) on a backend.
#include <fmt/format.h>

#include "apps/cli/commands.h"
#include "engine/gl/context.h"
#include "engine/gl/self_test.h"

namespace nusselt::cli {

void add_selftest_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("selftest", "Check the compute path and GPU layouts on a GL backend");
  // The default is read when the command runs, not here: a bad NUSSELT_GL_BACKEND must fail the
  // commands that open a context, with its name, not every command (--help included).
  auto backend = std::make_shared<std::string>();
  cmd->add_option("--backend", *backend, "egl, osmesa or glfw; default NUSSELT_GL_BACKEND or egl");
  cmd->callback([backend, &status] {
    gl::ContextOptions options;
    options.debug = true;  // a self-test that hides GL errors would prove nothing
    const gl::Backend chosen = backend->empty() ? gl::default_backend() : gl::parse_backend(*backend);
    auto context = gl::create_context(chosen, options);
    gl::ContextInfo info = context->info();
    fmt::print("selftest on {} ({})\n", gl::backend_name(chosen), info.renderer);
    gl::SelfTestReport report = gl::run_self_test();
    for (const auto& line : report.lines) fmt::print("  {}\n", line);
    fmt::print("selftest {}\n", report.passed ? "passed" : "FAILED");
    if (!report.passed) status = 1;
  });
}

}  // namespace nusselt::cli
