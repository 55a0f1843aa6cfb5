// Factories of the three context backends; only context.cpp calls them.
#pragma once
#include "engine/gl/context.h"

namespace nusselt::gl {
std::unique_ptr<Context> create_egl_context(const ContextOptions& options);
std::unique_ptr<Context> create_osmesa_context(const ContextOptions& options);
std::unique_ptr<Context> create_glfw_context(const ContextOptions& options);
}  // namespace nusselt::gl
