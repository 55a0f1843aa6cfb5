// The loader's text rules (engine/gl/shader_source.h), on small shader trees written to a
// temporary directory. The Python suite checks the harness's loader against the same rules and
// compares both implementations byte for byte.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/gl/gl_error.h"
#include "engine/gl/shader_source.h"

namespace nusselt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class ShaderSource : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("nusselt_loader_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  void write(const std::string& name, const std::string& text) {
    fs::create_directories((root_ / name).parent_path());
    std::ofstream(root_ / name, std::ios::binary) << text;
  }
  std::string error_of(const std::string& name, const gl::ShaderDefines& defines = {}) {
    try {
      gl::expand_shader(root_, name, defines);
    } catch (const gl::ShaderError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path root_;
};

TEST_F(ShaderSource, DefinesFollowTheVersionLineSortedByName) {
  write("a.comp", "#version 430\nvoid main() {}\n");
  gl::ExpandedShader s = gl::expand_shader(root_, "a.comp", {{"ZETA", "2"}, {"ALPHA", ""}, {"MID", "1.5"}});
  EXPECT_EQ(s.text, "#version 430\n#define ALPHA\n#define MID 1.5\n#define ZETA 2\n#line 2 0\nvoid main() {}\n");
  EXPECT_EQ(s.files, std::vector<std::string>{"a.comp"});
}

TEST_F(ShaderSource, IncludesAreRootRelativeWithLineDirectives) {
  write("lib/common.glsl", "float one() { return 1.0; }\n");
  write("passes/a.comp", "#version 430\n// x\n#include \"lib/common.glsl\"\nvoid main() {}\n");
  gl::ExpandedShader s = gl::expand_shader(root_, "passes/a.comp");
  EXPECT_EQ(s.text,
            "#version 430\n#line 2 0\n// x\n#line 1 1\nfloat one() { return 1.0; }\n#line 4 0\nvoid main() {}\n");
  EXPECT_EQ(s.files, (std::vector<std::string>{"passes/a.comp", "lib/common.glsl"}));
}

TEST_F(ShaderSource, EachFileIsIncludedOnceAndLaterIncludesKeepLineNumbers) {
  write("b.glsl", "int b;\n");
  write("a.glsl", "#include \"b.glsl\"\nint a;\n");
  write("m.comp", "#version 430\n#include \"a.glsl\"\n#include \"b.glsl\"\nvoid main() {}\n");
  gl::ExpandedShader s = gl::expand_shader(root_, "m.comp");
  EXPECT_EQ(s.text,
            "#version 430\n#line 2 0\n#line 1 1\n#line 1 2\nint b;\n#line 2 1\nint a;\n#line 3 0\n\nvoid main() {}\n");
  EXPECT_EQ(s.files, (std::vector<std::string>{"m.comp", "a.glsl", "b.glsl"}));
}

TEST_F(ShaderSource, CrlfBecomesLfAndAFinalNewlineIsAdded) {
  write("a.comp", "#version 430\r\nvoid main() {}");
  EXPECT_EQ(gl::expand_shader(root_, "a.comp").text, "#version 430\n#line 2 0\nvoid main() {}\n");
}

TEST_F(ShaderSource, SystemIncludesPassThroughForSharedCppHeaders) {
  write("a.comp", "#version 430\n#ifdef __cplusplus\n#include <cstdint>\n#endif\n");
  EXPECT_THAT(gl::expand_shader(root_, "a.comp").text, HasSubstr("\n#include <cstdint>\n"));
}

TEST_F(ShaderSource, IncludeCycleIsNamedWithItsChain) {
  write("a.glsl", "#include \"b.glsl\"\n");
  write("b.glsl", "\n#include \"a.glsl\"\n");
  write("m.comp", "#version 430\n#include \"a.glsl\"\n");
  EXPECT_EQ(error_of("m.comp"), "b.glsl:2: include cycle: m.comp -> a.glsl -> b.glsl -> a.glsl");
}

TEST_F(ShaderSource, DeepIncludeChainsAreRefusedBeforeTheStackRunsOut) {
  for (int i = 0; i < 99; ++i)
    write("d" + std::to_string(i) + ".glsl", "#include \"d" + std::to_string(i + 1) + ".glsl\"\n");
  write("d99.glsl", "int end;\n");
  write("m.comp", "#version 430\n#include \"d0.glsl\"\n");
  EXPECT_EQ(error_of("m.comp"), "d62.glsl:1: includes nested more than 64 deep (from m.comp)");
  write("n.comp", "#version 430\n#include \"d37.glsl\"\n");  // 63 includes deep: expanded
  EXPECT_NE(gl::expand_shader(root_, "n.comp", {}).text.find("int end;"), std::string::npos);
}

TEST_F(ShaderSource, MissingIncludeNamesTheIncludingFileAndLine) {
  write("m.comp", "#version 430\n\n#include \"nowhere.glsl\"\n");
  EXPECT_EQ(error_of("m.comp"), "m.comp:3: cannot open include \"nowhere.glsl\"");
}

TEST_F(ShaderSource, MissingTopFileIsAnError) { EXPECT_THAT(error_of("none.comp"), HasSubstr("none.comp: cannot open")); }

TEST_F(ShaderSource, FirstLineMustBeVersion) {
  write("m.comp", "// comment first\n#version 430\n");
  EXPECT_EQ(error_of("m.comp"), "m.comp:1: the first line must be #version");
  write("empty.comp", "");
  EXPECT_EQ(error_of("empty.comp"), "empty.comp:1: the first line must be #version");
}

TEST_F(ShaderSource, VersionInAnIncludeIsAnError) {
  write("v.glsl", "\n#version 430\n");
  write("m.comp", "#version 430\n#include \"v.glsl\"\n");
  EXPECT_EQ(error_of("m.comp"), "v.glsl:2: #version in an included file");
}

TEST_F(ShaderSource, MalformedAndEscapingIncludesAreErrors) {
  write("m.comp", "#version 430\n#include common.glsl\n");
  EXPECT_THAT(error_of("m.comp"), HasSubstr("m.comp:2: malformed #include"));
  for (const char* bad : {"../x.glsl", "/abs.glsl", "a/./b.glsl", "a//b.glsl", "a\\\\b.glsl"}) {
    write("m.comp", std::string("#version 430\n#include \"") + bad + "\"\n");
    EXPECT_THAT(error_of("m.comp"), HasSubstr("m.comp:2: include path")) << bad;
  }
}

TEST_F(ShaderSource, InvalidDefinesAreRejected) {
  write("a.comp", "#version 430\n");
  EXPECT_THAT(error_of("a.comp", {{"1BAD", "x"}}), HasSubstr("invalid define name '1BAD'"));
  EXPECT_THAT(error_of("a.comp", {{"OK", "a\nb"}}), HasSubstr("define OK contains a line break"));
}

TEST(ShaderLog, MesaNvidiaAndGlslangReferencesNameFiles) {
  gl::ExpandedShader s;
  s.files = {"top.comp", "lib/inc.glsl"};
  EXPECT_EQ(gl::map_log_to_files("1:4(10): error: bad\n", s), "lib/inc.glsl:4:10: error: bad\n");
  EXPECT_EQ(gl::map_log_to_files("0(7) : error C0000: bad\n", s), "top.comp:7: error C0000: bad\n");
  EXPECT_EQ(gl::map_log_to_files("ERROR: 1:3: 'x' : undeclared\n", s), "ERROR: lib/inc.glsl:3: 'x' : undeclared\n");
  EXPECT_EQ(gl::map_log_to_files("9:1(1): error: ?\n", s), "source 9:1:1: error: ?\n");
}

}  // namespace
}  // namespace nusselt
