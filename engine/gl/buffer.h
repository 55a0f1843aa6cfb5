// A GL buffer object owning its name, with typed upload and read-back for SSBOs. Uses only
// GL 4.3 entry points (no direct state access), the baseline Nusselt promises.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/gl/gl.h"

namespace nusselt::gl {

class Buffer {
 public:
  Buffer() = default;
  explicit Buffer(size_t bytes, const void* data = nullptr, GLenum usage = GL_DYNAMIC_COPY);
  template <class T>
  static Buffer from(const std::vector<T>& items, GLenum usage = GL_DYNAMIC_COPY) {
    return Buffer(items.size() * sizeof(T), items.data(), usage);
  }
  // A shader storage table of `items`; an empty one gets one unused item, because a zero-sized
  // buffer cannot be bound.
  template <class T>
  static Buffer table(const std::vector<T>& items) {
    return items.empty() ? Buffer(sizeof(T)) : from(items);
  }
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  GLuint id() const { return id_; }
  size_t size() const { return bytes_; }
  void bind_storage(GLuint binding) const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, id_); }
  void read(void* out, size_t bytes, size_t offset = 0) const;
  void write(const void* data, size_t bytes, size_t offset = 0) const;
  // Sets every 32-bit word of the buffer to `word`, on the GPU (glClearBufferData).
  void fill_words(std::uint32_t word) const;
  template <class T>
  void write_all(const std::vector<T>& items) const {
    write(items.data(), items.size() * sizeof(T));
  }
  template <class T>
  std::vector<T> read_all() const {
    std::vector<T> items(bytes_ / sizeof(T));
    read(items.data(), items.size() * sizeof(T));
    return items;
  }

 private:
  GLuint id_ = 0;
  size_t bytes_ = 0;
};

}  // namespace nusselt::gl
