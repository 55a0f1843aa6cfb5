// .npy encoding.
#include "engine/io/npy_writer.h"

#include <stdexcept>

#include <fmt/format.h>

namespace nusselt::io {
namespace {

std::string with_header(std::string header, const void* data, std::size_t bytes) {
  // Magic (6) + version (2) + header length (2) + header + '\n', padded to a multiple of 64.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  out += header;
  out.append(static_cast<const char*>(data), bytes);
  return out;
}

template <class T>
std::string encode(const std::vector<T>& values, std::size_t rows, std::size_t columns, const char* descr) {
  if (values.size() != rows * columns) throw std::invalid_argument("npy_bytes: values.size() != rows * columns");
  return with_header(fmt::format("{{'descr': '{}', 'fortran_order': False, 'shape': ({}, {}), }}", descr, rows, columns),
                     values.data(), values.size() * sizeof(T));
}

}  // namespace

std::string npy_bytes(const std::vector<float>& values, std::size_t rows, std::size_t columns) {
  return encode(values, rows, columns, "<f4");
}
std::string npy_bytes(const std::vector<double>& values, std::size_t rows, std::size_t columns) {
  return encode(values, rows, columns, "<f8");
}

std::string npy_records(const void* data, std::size_t bytes, std::size_t rows, const std::string& descr) {
  return with_header(fmt::format("{{'descr': {}, 'fortran_order': False, 'shape': ({},), }}", descr, rows), data, bytes);
}

}  // namespace nusselt::io
