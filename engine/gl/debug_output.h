// Turns GL errors into exceptions. KHR_debug delivers the driver's message synchronously inside
// the failing call; glad's post-call hook (every GL call goes through it) then throws a GlError
// naming the GL function. glGetError is the backstop for drivers that stay silent.
#pragma once

namespace nusselt::gl {

// Enables synchronous debug output on the current context and error checking after every call.
void enable_debug_output();

// Stops checking after every call (the debug callback stays installed but only logs).
void disable_error_checking();

}  // namespace nusselt::gl
