// A buffer texture (GL_TEXTURE_BUFFER) owning its name: a view of a Buffer's bytes as texels of one
// format, for shaders to read with texelFetch, or to read and write with imageLoad and imageStore
// once bound to an image unit. The hemisphere view kernel reads its largest tables so: llvmpipe
// turns every storage-buffer access at a varying address into a loop over the SIMD lanes, a texel
// fetch into one gather (gi/hemisphere_kernel.h).
#pragma once
#include "engine/gl/buffer.h"
#include "engine/gl/gl.h"

namespace nusselt::gl {

class BufferTexture {
 public:
  BufferTexture() = default;
  ~BufferTexture();
  BufferTexture(BufferTexture&& other) noexcept;
  BufferTexture& operator=(BufferTexture&& other) noexcept;
  BufferTexture(const BufferTexture&) = delete;
  BufferTexture& operator=(const BufferTexture&) = delete;

  // Views `buffer` as texels of `format` (e.g. GL_RGBA32F, 16 bytes each) and binds the view to
  // texture unit `unit`, leaving GL_TEXTURE0 active. Throws std::length_error when the buffer holds
  // more texels than GL_MAX_TEXTURE_BUFFER_SIZE, or is not a whole number of them.
  void bind(GLuint unit, const Buffer& buffer, GLenum format, size_t texel_bytes);
  // Binds the view (made by bind) to image unit `unit` as `format` with `access` (GL_READ_WRITE,
  // ...), for imageLoad and imageStore.
  void bind_image(GLuint unit, GLenum format, GLenum access) const;

  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

}  // namespace nusselt::gl
