// glReadPixels into RGB rows, top first.
#include "engine/render/read_pixels.h"

namespace nusselt::render {

std::vector<std::uint8_t> read_pixels_rgb(GLuint framebuffer, int width, int height) {
  std::vector<std::uint8_t> rgba(std::size_t(width) * height * 4), rgb(std::size_t(width) * height * 3);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glReadBuffer(framebuffer == 0 ? GL_BACK : GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c)
        rgb[(std::size_t(y) * width + x) * 3 + c] = rgba[(std::size_t(height - 1 - y) * width + x) * 4 + c];
  return rgb;
}

}  // namespace nusselt::render
