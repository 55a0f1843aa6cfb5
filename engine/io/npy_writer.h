// NumPy's .npy format (version 1.0), for tables of float32 or float64: a magic string, a
// header dictionary padded to 64 bytes, then the data in C order. The format is a page long
// (numpy.lib.format); no C++ library for it is packaged for Debian 12.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace nusselt::io {

// The bytes of a rows x columns .npy array, little-endian.
std::string npy_bytes(const std::vector<float>& values, std::size_t rows, std::size_t columns);
std::string npy_bytes(const std::vector<double>& values, std::size_t rows, std::size_t columns);

// A one-dimensional array of `rows` records of a structured dtype, given as numpy's descr
// text (e.g. "[('a', '<u4'), ('b', '<f4', (3,))]"), with `data` holding rows * record bytes.
std::string npy_records(const void* data, std::size_t bytes, std::size_t rows, const std::string& descr);

}  // namespace nusselt::io
