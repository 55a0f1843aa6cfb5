#include "engine/gl/gpu_timer.h"

#include <stdexcept>

namespace nusselt::gl {

GpuTimer::GpuTimer() { glGenQueries(2, queries_); }

GpuTimer::~GpuTimer() { glDeleteQueries(2, queries_); }

void GpuTimer::begin() {
  ended_ = false;
  glQueryCounter(queries_[0], GL_TIMESTAMP);
}

void GpuTimer::end() {
  glQueryCounter(queries_[1], GL_TIMESTAMP);
  ended_ = true;
}

double GpuTimer::elapsed_ms() const {
  if (!ended_) throw std::logic_error("GpuTimer::elapsed_ms called before end()");
  GLuint64 start = 0, stop = 0;
  glGetQueryObjectui64v(queries_[0], GL_QUERY_RESULT, &start);
  glGetQueryObjectui64v(queries_[1], GL_QUERY_RESULT, &stop);
  return stop >= start ? static_cast<double>(stop - start) * 1e-6 : 0.0;
}

}  // namespace nusselt::gl
