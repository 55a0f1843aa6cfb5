#include "engine/gl/buffer.h"

#include <stdexcept>

namespace nusselt::gl {

Buffer::Buffer(size_t bytes, const void* data, GLenum usage) : bytes_(bytes) {
  glGenBuffers(1, &id_);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, id_);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(bytes), data, usage);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

Buffer::~Buffer() {
  if (id_) glDeleteBuffers(1, &id_);
}

Buffer::Buffer(Buffer&& other) noexcept : id_(other.id_), bytes_(other.bytes_) {
  other.id_ = 0;
  other.bytes_ = 0;
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteBuffers(1, &id_);
    id_ = other.id_;
    bytes_ = other.bytes_;
    other.id_ = 0;
    other.bytes_ = 0;
  }
  return *this;
}

void Buffer::read(void* out, size_t bytes, size_t offset) const {
  if (offset + bytes > bytes_) throw std::out_of_range("Buffer::read past the end of the buffer");
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, id_);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), out);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void Buffer::fill_words(std::uint32_t word) const {
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, id_);
  glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &word);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void Buffer::write(const void* data, size_t bytes, size_t offset) const {
  if (offset + bytes > bytes_) throw std::out_of_range("Buffer::write past the end of the buffer");
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, id_);
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

}  // namespace nusselt::gl
