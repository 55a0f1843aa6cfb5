#include "engine/gl/shader_program.h"

#include <fmt/format.h>

#include "engine/gl/gl_error.h"

namespace nusselt::gl {
namespace {

// The info log of a shader or program (get_iv/get_log: glGetShaderiv/glGetShaderInfoLog or the
// program pair).
template <class GetIv, class GetLog>
std::string info_log(GLuint object, GetIv get_iv, GetLog get_log) {
  GLint length = 0;
  get_iv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
  get_log(object, length, nullptr, log.data());
  log.resize(std::char_traits<char>::length(log.c_str()));
  return log;
}

}  // namespace

GLenum stage_from_extension(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".comp") return GL_COMPUTE_SHADER;
  if (ext == ".vert") return GL_VERTEX_SHADER;
  if (ext == ".frag") return GL_FRAGMENT_SHADER;
  if (ext == ".geom") return GL_GEOMETRY_SHADER;
  if (ext == ".tesc") return GL_TESS_CONTROL_SHADER;
  if (ext == ".tese") return GL_TESS_EVALUATION_SHADER;
  throw ShaderError(fmt::format("{}: unknown shader stage extension '{}'", file.string(), ext));
}

ShaderProgram::ShaderProgram(const std::vector<ShaderStage>& stages, const ShaderDefines& defines,
                             const std::filesystem::path& root) {
  std::vector<GLuint> shaders;
  auto release = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  id_ = glCreateProgram();
  try {
    std::string names;
    for (const ShaderStage& stage : stages) {
      ExpandedShader source = expand_shader(root, stage.name, defines);
      GLuint shader = glCreateShader(stage.type);
      shaders.push_back(shader);
      const char* text = source.text.c_str();
      glShaderSource(shader, 1, &text, nullptr);
      glCompileShader(shader);
      GLint ok = GL_FALSE;
      glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
      if (!ok)
        throw ShaderError(fmt::format("shader {} failed to compile:\n{}", stage.name,
                                      map_log_to_files(info_log(shader, glGetShaderiv, glGetShaderInfoLog), source)));
      glAttachShader(id_, shader);
      names += (names.empty() ? "" : " + ") + stage.name;
    }
    glLinkProgram(id_);
    GLint ok = GL_FALSE;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) throw ShaderError(fmt::format("program {} failed to link:\n{}", names, info_log(id_, glGetProgramiv, glGetProgramInfoLog)));
  } catch (...) {
    release();
    glDeleteProgram(id_);
    id_ = 0;
    throw;
  }
  release();
}

ShaderProgram ShaderProgram::compute(const std::string& name, const ShaderDefines& defines,
                                     const std::filesystem::path& root) {
  return ShaderProgram({{GL_COMPUTE_SHADER, name}}, defines, root);
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : id_(other.id_) { other.id_ = 0; }

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteProgram(id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

}  // namespace nusselt::gl
