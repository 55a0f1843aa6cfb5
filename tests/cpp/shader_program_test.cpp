// Shader programs: every stage file in shaders/ compiles and links on the real driver, and a
// broken shader's error names the file and line where the mistake is.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/gl/gl_error.h"
#include "engine/gl/shader_program.h"
#include "tests/cpp/gl_test_context.h"

namespace nusselt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kBroken = fs::path(NUSSELT_TEST_DATA) / "broken_shaders";

std::vector<std::string> stage_files() {
  std::vector<std::string> files;
  const fs::path root = gl::default_shader_root();
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    if (ext == ".comp" || ext == ".vert" || ext == ".frag" || ext == ".geom")
      files.push_back(fs::relative(entry.path(), root).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class ShaderTree : public test::HeadlessBackends {};

TEST_P(ShaderTree, EveryStageFileCompilesAndLinks) {
  std::vector<std::string> files = stage_files();
  ASSERT_FALSE(files.empty());
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    EXPECT_NO_THROW(gl::ShaderProgram({{gl::stage_from_extension(file), file}}));
  }
}

std::string compile_error(const std::string& name) {
  try {
    gl::ShaderProgram::compute(name, {}, kBroken);
  } catch (const gl::ShaderError& e) {
    return e.what();
  }
  return "no error";
}

TEST_P(ShaderTree, CompileErrorNamesTheFileAndLine) {
  std::string message = compile_error("syntax_error.comp");
  EXPECT_THAT(message, HasSubstr("syntax_error.comp:8:")) << message;
  EXPECT_THAT(message, Not(HasSubstr("0:8"))) << message;
}

TEST_P(ShaderTree, CompileErrorInAnIncludeNamesTheIncludedFile) {
  std::string message = compile_error("include_error.comp");
  EXPECT_THAT(message, HasSubstr("bad_helper.glsl:4:")) << message;
  EXPECT_THAT(message, HasSubstr("undeclared_name")) << message;
}

TEST_P(ShaderTree, LinkErrorIsReported) {
  // A compute shader without main() compiles but cannot link.
  // One folder per process: ctest runs the EGL and OSMesa instances side by side, and one's
  // remove_all must not take the other's file away.
  fs::path dir = fs::temp_directory_path() / ("nusselt_link_error_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "no_main.comp") << "#version 430\nlayout(local_size_x = 1) in;\nvoid helper() {}\n";
  try {
    gl::ShaderProgram::compute("no_main.comp", {}, dir);
    FAIL() << "a program without main() linked";
  } catch (const gl::ShaderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("failed to link"));
    EXPECT_THAT(e.what(), HasSubstr("no_main.comp"));
  }
  fs::remove_all(dir);
}

NUSSELT_INSTANTIATE_HEADLESS(ShaderTree);

}  // namespace
}  // namespace nusselt
