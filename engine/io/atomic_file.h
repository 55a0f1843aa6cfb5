// Writing a file so that an interrupted write never leaves a partial file behind: the bytes go
// to a temporary file beside the target, which is flushed to disk and then renamed over it
// (rename is atomic within one file system). Readers see the old file or the new one.
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace nusselt::io {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws IoError (naming the path and the system's reason) if any step fails; the temporary
// file is removed then and the previous file, if any, is untouched.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// The whole file; throws IoError if it cannot be read or is larger than `max_bytes`.
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace nusselt::io
