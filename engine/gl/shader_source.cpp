#include "engine/gl/shader_source.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "engine/gl/gl_error.h"

namespace nusselt::gl {
namespace {

// Deepest chain of includes expanded (the project's own shaders nest three deep).
constexpr std::size_t kMaxIncludeDepth = 64;
const std::regex include_line(R"re(^[ \t]*#[ \t]*include[ \t]+"([^"]+)"[ \t]*$)re");
const std::regex include_like(R"(^[ \t]*#[ \t]*include\b.*)");
// `#include <...>` is C++'s: it stays as it is, for `#ifdef __cplusplus` parts of shared headers.
const std::regex include_system(R"(^[ \t]*#[ \t]*include[ \t]*<[^>]+>[ \t]*$)");
const std::regex version_line(R"(^[ \t]*#[ \t]*version\b.*)");
const std::regex define_name(R"(^[A-Za-z_][A-Za-z0-9_]*$)");

// Splits into lines after CRLF -> LF; a final newline does not start another line.
std::vector<std::string> split_lines(std::string text) {
  std::string lf;
  lf.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i)
    if (!(text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) lf += text[i];
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < lf.size()) {
    size_t end = lf.find('\n', start);
    if (end == std::string::npos) end = lf.size();
    lines.push_back(lf.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

bool valid_include_path(const std::string& path) {
  if (path.empty() || path.front() == '/' || path.find('\\') != std::string::npos) return false;
  std::stringstream parts(path);
  std::string part;
  while (std::getline(parts, part, '/'))
    if (part.empty() || part == "." || part == "..") return false;
  return path.back() != '/';
}

class Expander {
 public:
  Expander(std::filesystem::path root, const ShaderDefines& defines) : root_(std::move(root)), defines_(defines) {}

  ExpandedShader run(const std::string& name) {
    for (const auto& [key, value] : defines_) {
      if (!std::regex_match(key, define_name)) throw ShaderError(fmt::format("{}: invalid define name '{}'", name, key));
      if (value.find_first_of("\r\n") != std::string::npos)
        throw ShaderError(fmt::format("{}: the value of define {} contains a line break", name, key));
    }
    std::ifstream probe(root_ / name, std::ios::binary);
    if (!probe) throw ShaderError(fmt::format("{}: cannot open shader file (shader root {})", name, root_.string()));
    result_.files.push_back(name);
    expand(name, 0, true);
    return std::move(result_);
  }

 private:
  void emit(const std::string& line) {
    result_.text += line;
    result_.text += '\n';
  }

  void expand(const std::string& name, size_t id, bool top) {
    std::ifstream in(root_ / name, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    std::vector<std::string> lines = split_lines(buffer.str());
    stack_.push_back(name);
    for (size_t index = 0; index < lines.size(); ++index) {
      const std::string& line = lines[index];
      size_t number = index + 1;
      if (top && index == 0) {
        if (!std::regex_match(line, version_line))
          throw ShaderError(fmt::format("{}:1: the first line must be #version", name));
        emit(line);
        for (const auto& [key, value] : defines_) emit(value.empty() ? "#define " + key : "#define " + key + " " + value);
        emit(fmt::format("#line 2 {}", id));
        continue;
      }
      std::smatch match;
      if (std::regex_match(line, match, include_line)) {
        include(name, number, id, match[1].str());
        continue;
      }
      if (std::regex_match(line, include_like) && !std::regex_match(line, include_system))
        throw ShaderError(fmt::format("{}:{}: malformed #include (expected #include \"path\")", name, number));
      if (!top && std::regex_match(line, version_line))
        throw ShaderError(fmt::format("{}:{}: #version in an included file", name, number));
      emit(line);
    }
    if (top && lines.empty()) throw ShaderError(fmt::format("{}:1: the first line must be #version", name));
    stack_.pop_back();
    done_.push_back(name);
  }

  void include(const std::string& parent, size_t number, size_t parent_id, const std::string& path) {
    if (!valid_include_path(path))
      throw ShaderError(fmt::format("{}:{}: include path \"{}\" must be relative to the shader root, without "
                                    "'.' or '..' components",
                                    parent, number, path));
    if (std::find(stack_.begin(), stack_.end(), path) != stack_.end()) {
      std::string chain;
      for (const auto& f : stack_) chain += f + " -> ";
      throw ShaderError(fmt::format("{}:{}: include cycle: {}{}", parent, number, chain, path));
    }
    if (std::find(done_.begin(), done_.end(), path) != done_.end()) {
      emit("");
      return;
    }
    if (stack_.size() >= kMaxIncludeDepth)  // before the recursion can exhaust the stack
      throw ShaderError(fmt::format("{}:{}: includes nested more than {} deep (from {})", parent, number,
                                    kMaxIncludeDepth, stack_.front()));
    std::ifstream probe(root_ / path, std::ios::binary);
    if (!probe) throw ShaderError(fmt::format("{}:{}: cannot open include \"{}\"", parent, number, path));
    size_t id = result_.files.size();
    result_.files.push_back(path);
    emit(fmt::format("#line 1 {}", id));
    expand(path, id, false);
    emit(fmt::format("#line {} {}", number + 1, parent_id));
  }

  std::filesystem::path root_;
  const ShaderDefines& defines_;
  ExpandedShader result_;
  std::vector<std::string> stack_;  // files being expanded, outermost first
  std::vector<std::string> done_;   // files fully expanded
};

}  // namespace

ExpandedShader expand_shader(const std::filesystem::path& root, const std::string& name,
                             const ShaderDefines& defines) {
  return Expander(root, defines).run(name);
}

std::string map_log_to_files(std::string_view log, const ExpandedShader& shader) {
  // Mesa "0:12(5): ", NVIDIA "0(12) : ", glslang "ERROR: 0:12: ".
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\): )");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\) : )");
  static const std::regex glslang(R"(^(ERROR|WARNING): (\d+):(\d+): )");
  auto file = [&](const std::string& id) {
    size_t i = std::stoul(id);
    return i < shader.files.size() ? shader.files[i] : "source " + id;
  };
  std::string out;
  std::stringstream lines{std::string(log)};
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_search(line, m, mesa))
      line = fmt::format("{}:{}:{}: {}", file(m[1]), m[2].str(), m[3].str(), m.suffix().str());
    else if (std::regex_search(line, m, nvidia))
      line = fmt::format("{}:{}: {}", file(m[1]), m[2].str(), m.suffix().str());
    else if (std::regex_search(line, m, glslang))
      line = fmt::format("{}: {}:{}: {}", m[1].str(), file(m[2]), m[3].str(), m.suffix().str());
    out += line + "\n";
  }
  return out;
}

std::filesystem::path default_shader_root() {
  const char* env = std::getenv("NUSSELT_SHADERS");
  if (env && *env) return env;
  return NUSSELT_SHADER_DIR;
}

}  // namespace nusselt::gl
