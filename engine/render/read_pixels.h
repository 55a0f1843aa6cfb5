// Reading a framebuffer back as 8-bit RGB, rows top to bottom (image files' order; GL's go up).
#pragma once
#include <cstdint>
#include <vector>

#include "engine/gl/gl.h"

namespace nusselt::render {

// `framebuffer` 0 reads the window's back buffer.
std::vector<std::uint8_t> read_pixels_rgb(GLuint framebuffer, int width, int height);

}  // namespace nusselt::render
