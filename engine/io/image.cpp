// Image files through stb_image and stb_image_write (Debian's libstb).
#include "engine/io/image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include "engine/io/atomic_file.h"

namespace nusselt::io {
namespace {

float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

void append(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
}

}  // namespace

std::uint8_t srgb8(float linear) {
  const float c = std::clamp(std::isfinite(linear) ? linear : 0.0f, 0.0f, 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(s * 255.0f));
}

std::vector<std::uint8_t> to_srgb8(const Image& image, float exposure) {
  std::vector<std::uint8_t> out;
  out.reserve(image.pixels.size() * 3);
  for (const glm::vec3& p : image.pixels)
    for (int c = 0; c < 3; ++c) out.push_back(srgb8(p[c] * exposure));
  return out;
}

void write_image(const std::filesystem::path& path, const Image& image, float exposure) {
  const std::string ext = path.extension().string();
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("an image needs a positive size");
  // A non-finite pixel would be written as black without a word: refuse the image instead.
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    if (!std::isfinite(image.pixels[i].x) || !std::isfinite(image.pixels[i].y) || !std::isfinite(image.pixels[i].z) ||
        !std::isfinite(exposure))
      throw std::runtime_error(fmt::format("{}: pixel ({}, {}) is not finite; nothing written", path.string(),
                                           i % std::size_t(image.width), i / std::size_t(image.width)));
  const std::vector<std::uint8_t> rgb = to_srgb8(image, exposure);
  std::string bytes;
  if (ext == ".png") {
    if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, rgb.data(), image.width * 3))
      throw std::runtime_error(fmt::format("{}: PNG encoding failed", path.string()));
  } else if (ext == ".ppm") {
    bytes = fmt::format("P6\n{} {}\n255\n", image.width, image.height);
    bytes.append(reinterpret_cast<const char*>(rgb.data()), rgb.size());
  } else {
    throw std::invalid_argument(fmt::format("{}: the image must end in .png or .ppm", path.string()));
  }
  io::write_file_atomically(path, bytes);
}

void write_png_srgb8(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != std::size_t(width) * height * 3)
    throw std::invalid_argument(fmt::format("{}: {} bytes are not a {}x{} RGB image", path.string(), rgb.size(), width, height));
  std::string bytes;
  if (!stbi_write_png_to_func(append, &bytes, width, height, 3, rgb.data(), width * 3))
    throw std::runtime_error(fmt::format("{}: PNG encoding failed", path.string()));
  io::write_file_atomically(path, bytes);
}

Image read_image(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.string().c_str(), &w, &h, &channels, 3);
  if (!data) throw std::runtime_error(fmt::format("{}: cannot read the image ({})", path.string(), stbi_failure_reason()));
  Image image(w, h);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) image.pixels[i][c] = srgb_to_linear(data[3 * i + c] / 255.0f);
  stbi_image_free(data);
  return image;
}

}  // namespace nusselt::io
