// The CRC-32 (zlib's) of a byte string of any length: the checksum the mesh-set metadata stores
// and the flattened tables' file names carry.
#pragma once
#include <cstdint>
#include <string_view>

namespace nusselt::io {

std::uint32_t crc32_of(std::string_view bytes);

}  // namespace nusselt::io
