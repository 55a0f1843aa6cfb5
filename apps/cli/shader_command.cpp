// `nusselt shader NAME [-D KEY=VALUE ...]`: prints a shader exactly as the loader expands it
// (or its file table with --files). The harness compares this output with its own loader.
#include <iostream>

#include <fmt/format.h>

#include "apps/cli/commands.h"
#include "engine/gl/shader_source.h"

namespace nusselt::cli {

void add_shader_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("shader", "Print a shader as the loader expands it");
  auto name = std::make_shared<std::string>();
  auto defines = std::make_shared<std::vector<std::string>>();
  auto root = std::make_shared<std::string>(gl::default_shader_root().string());
  auto files = std::make_shared<bool>(false);
  cmd->add_option("name", *name, "Shader file, relative to the shader root")->required();
  cmd->add_option("-D,--define", *defines, "Inject #define KEY VALUE (KEY=VALUE, or KEY alone)");
  cmd->add_option("--shaders", *root, "Shader root")->capture_default_str();
  cmd->add_flag("--files", *files, "Print the #line file table instead of the source");
  cmd->callback([=, &status] {
    gl::ShaderDefines map;
    for (const auto& d : *defines) {
      auto eq = d.find('=');
      map[d.substr(0, eq)] = eq == std::string::npos ? "" : d.substr(eq + 1);
    }
    gl::ExpandedShader shader = gl::expand_shader(*root, *name, map);
    if (*files) {
      for (size_t i = 0; i < shader.files.size(); ++i) fmt::print("{} {}\n", i, shader.files[i]);
    } else {
      std::cout << shader.text;
    }
    status = 0;
  });
}

}  // namespace nusselt::cli
