// A linked GL program built from files under the shader root by the loader's rules
// (shader_source.h). Compile and link failures throw ShaderError with the driver's log
// rewritten to name the real file and line.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "engine/gl/gl.h"
#include "engine/gl/shader_source.h"

namespace nusselt::gl {

struct ShaderStage {
  GLenum type;       // GL_COMPUTE_SHADER, GL_VERTEX_SHADER, ...
  std::string name;  // root-relative file
};

class ShaderProgram {
 public:
  ShaderProgram() = default;
  ShaderProgram(const std::vector<ShaderStage>& stages, const ShaderDefines& defines = {},
                const std::filesystem::path& root = default_shader_root());
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  // A program made of one compute shader.
  static ShaderProgram compute(const std::string& name, const ShaderDefines& defines = {},
                               const std::filesystem::path& root = default_shader_root());

  GLuint id() const { return id_; }
  void use() const { glUseProgram(id_); }

 private:
  GLuint id_ = 0;
};

// Guesses the stage from the file extension: .comp .vert .frag .geom .tesc .tese.
GLenum stage_from_extension(const std::filesystem::path& file);

}  // namespace nusselt::gl
