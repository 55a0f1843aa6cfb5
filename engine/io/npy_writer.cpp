// .npy encoding.
#include "io/npy_writer.h"

#include <stdexcept>

#include <fmt/format.h>

namespace nusselt::io {
namespace {

template <class T>
std::string encode(const std::vector<T>& values, std::size_t rows, std::size_t columns, const char* descr) {
  if (values.size() != rows * columns) throw std::invalid_argument("npy_bytes: values.size() != rows * columns");
  std::string header = fmt::format("{{'descr': '{}', 'fortran_order': False, 'shape': ({}, {}), }}", descr, rows, columns);
  // Magic (6) + version (2) + header length (2) + header + '\n', padded to a multiple of 64.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  out += header;
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  return out;
}

}  // namespace

std::string npy_bytes(const std::vector<float>& values, std::size_t rows, std::size_t columns) {
  return encode(values, rows, columns, "<f4");
}
std::string npy_bytes(const std::vector<double>& values, std::size_t rows, std::size_t columns) {
  return encode(values, rows, columns, "<f8");
}

}  // namespace nusselt::io
