#include "engine/gl/buffer_texture.h"

#include <stdexcept>

#include <fmt/format.h>

namespace nusselt::gl {

BufferTexture::~BufferTexture() {
  if (id_) glDeleteTextures(1, &id_);
}

BufferTexture::BufferTexture(BufferTexture&& other) noexcept : id_(other.id_) { other.id_ = 0; }

BufferTexture& BufferTexture::operator=(BufferTexture&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteTextures(1, &id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

void BufferTexture::bind(GLuint unit, const Buffer& buffer, GLenum format, size_t texel_bytes) {
  if (texel_bytes == 0 || buffer.size() % texel_bytes != 0)
    throw std::length_error(fmt::format("a buffer of {} bytes is not a whole number of {}-byte texels",
                                        buffer.size(), texel_bytes));
  GLint most = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &most);
  if (buffer.size() / texel_bytes > size_t(most))
    throw std::length_error(fmt::format("a table of {} texels passes this GL's texture buffer limit of {}",
                                        buffer.size() / texel_bytes, most));
  if (!id_) glGenTextures(1, &id_);
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_BUFFER, id_);
  glTexBuffer(GL_TEXTURE_BUFFER, format, buffer.id());
  glActiveTexture(GL_TEXTURE0);
}

void BufferTexture::bind_image(GLuint unit, GLenum format, GLenum access) const {
  if (!id_) throw std::logic_error("BufferTexture::bind_image before bind: there is no view to bind");
  glBindImageTexture(unit, id_, 0, GL_FALSE, 0, access, format);
}

}  // namespace nusselt::gl
