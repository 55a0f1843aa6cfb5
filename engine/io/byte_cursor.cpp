// Bounds-checked byte reading.
#include "engine/io/byte_cursor.h"

#include <fmt/format.h>

namespace nusselt::io {

void ByteCursor::fail(std::string_view what, std::string_view message) const {
  throw ByteCursorError(fmt::format("{}: byte {}: {}: {}", label_, offset_, what, message));
}

std::string_view ByteCursor::bytes(std::size_t n, std::string_view what) {
  if (n > remaining())
    fail(what, fmt::format("the data ends early (needs {} more bytes, {} left)", n, remaining()));
  std::string_view out = bytes_.substr(offset_, n);
  offset_ += n;
  return out;
}

std::string ByteCursor::string(std::string_view what, std::size_t max_length) {
  const std::uint32_t length = u32(what);
  if (length > max_length) fail(what, fmt::format("string of {} bytes, at most {} allowed", length, max_length));
  std::string_view s = bytes(length, what);
  if (s.find('\0') != std::string_view::npos) fail(what, "string contains a NUL byte");
  return std::string(s);
}

void ByteCursor::expect_end() {
  if (remaining() != 0) fail("end of data", fmt::format("{} bytes follow the last field", remaining()));
}

}  // namespace nusselt::io
