// libFuzzer targets: each decoder of the binary mesh set on arbitrary bytes (one binary per
// file kind, chosen by NUSSELT_FUZZ_FILE at compile time). Any input must decode or throw
// SceneError. The points and LOD decoders take the counts they are checked against from the
// input's own header where it has one, so that mutations reach the record checks instead of
// failing the count comparison every time.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "engine/scene/mesh_format.h"
#include "engine/scene/scene_error.h"

namespace {
[[maybe_unused]] std::uint32_t word_at(const std::uint8_t* data, std::size_t size, std::size_t offset, std::uint32_t fallback) {
  if (offset + 4 > size) return fallback;
  std::uint32_t v;
  std::memcpy(&v, data + offset, 4);
  return v;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace nusselt::scene;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
#if NUSSELT_FUZZ_FILE == 0
    decode_mesh_meta(bytes, "fuzz.numeta");
#elif NUSSELT_FUZZ_FILE == 1
    decode_mesh_points(bytes, 4, "fuzz.nupoints");
#else
    // Header: magic (8), version (4), levels (4), points (4), materials (4).
    decode_mesh_lod(bytes, word_at(data, size, 16, 0), word_at(data, size, 20, 1), "fuzz.nulod");
#endif
  } catch (const SceneError&) {
  }
  return 0;
}
