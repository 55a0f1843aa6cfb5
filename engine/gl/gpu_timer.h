// GPU time of a stretch of GL commands, from two GL_TIMESTAMP queries (glQueryCounter).
// Timestamps rather than GL_TIME_ELAPSED: llvmpipe runs compute dispatches outside the
// draw-scene bookkeeping its TIME_ELAPSED queries rely on and reports 0 or garbage for them,
// while timestamps are taken when the command stream reaches them on every driver.
// Reading the result waits for the GPU.
#pragma once
#include "engine/gl/gl.h"

namespace nusselt::gl {

class GpuTimer {
 public:
  GpuTimer();
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  void begin();
  void end();
  // Milliseconds between begin() and end(); blocks until the GPU has finished.
  double elapsed_ms() const;

 private:
  GLuint queries_[2] = {};
  bool ended_ = false;
};

}  // namespace nusselt::gl
