// A linear-radiance RGB image and its files: PNG (stb_image_write) or binary PPM, 8-bit sRGB
// after an exposure, written atomically (no partial file on failure).
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace nusselt::io {

struct Image {
  int width = 0, height = 0;
  std::vector<glm::vec3> pixels;  // row-major, top row first; linear radiance

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h), glm::vec3(0.0f)) {}
  glm::vec3& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  const glm::vec3& at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// 8-bit sRGB of linear radiance times `exposure`, clamped to [0, 1], 3 bytes per pixel.
std::vector<std::uint8_t> to_srgb8(const Image& image, float exposure);
std::uint8_t srgb8(float linear);

// Writes .png or .ppm by the extension; throws std::invalid_argument for another, and
// io::IoError when the file cannot be written.
void write_image(const std::filesystem::path& path, const Image& image, float exposure = 1.0f);

// Already encoded 8-bit sRGB pixels (RGB, rows top to bottom) as a PNG file, written atomically.
void write_png_srgb8(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgb);

// Reads an 8-bit PNG or JPEG into linear values (sRGB decoded), for image textures and tests.
// Throws std::runtime_error naming the file and stb_image's reason.
Image read_image(const std::filesystem::path& path);

}  // namespace nusselt::io
