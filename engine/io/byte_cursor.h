// Bounds-checked reading of little-endian binary data from untrusted bytes. Every read names
// what it reads, so that a short or corrupt file fails with "<label>: byte N: <what>: ...".
// Writing is the mirror image (ByteWriter), so formats read and write with the same field list.
#pragma once
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

namespace nusselt::io {

// Bytes that do not hold what their format says: "<label>: byte N: <what>: <message>". The
// layers above say which kind of input failed (scene::SceneError for mesh files).
class ByteCursorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the binary formats are little-endian, as is this host");

class ByteCursor {
 public:
  ByteCursor(std::string_view bytes, std::string label) : bytes_(bytes), label_(std::move(label)) {}

  std::uint32_t u32(std::string_view what) { return read<std::uint32_t>(what); }
  std::uint64_t u64(std::string_view what) { return read<std::uint64_t>(what); }
  float f32(std::string_view what) { return read<float>(what); }
  glm::vec3 vec3(std::string_view what) {
    const float x = f32(what), y = f32(what), z = f32(what);
    return {x, y, z};
  }
  // `n` raw bytes.
  std::string_view bytes(std::size_t n, std::string_view what);
  // A u32 length, then that many bytes, at most `max_length`, with no NUL byte.
  std::string string(std::string_view what, std::size_t max_length);

  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return bytes_.size() - offset_; }
  const std::string& label() const { return label_; }
  // Throws if bytes are left: every format accounts for all of its bytes.
  void expect_end();
  // A ByteCursorError at the current offset.
  [[noreturn]] void fail(std::string_view what, std::string_view message) const;

 private:
  template <typename T>
  T read(std::string_view what) {
    T value;
    std::memcpy(&value, bytes(sizeof(T), what).data(), sizeof(T));
    return value;
  }

  std::string_view bytes_;
  std::string label_;
  std::size_t offset_ = 0;
};

class ByteWriter {
 public:
  void u32(std::uint32_t v) { raw(&v, sizeof v); }
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void f32(float v) { raw(&v, sizeof v); }
  void vec3(const glm::vec3& v) { f32(v.x), f32(v.y), f32(v.z); }
  void string(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void raw(const void* data, std::size_t n) { out_.append(static_cast<const char*>(data), n); }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

}  // namespace nusselt::io
