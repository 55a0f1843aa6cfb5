// The tracer's interactive view: a GLFW window that streams the image as a texture. While the
// camera moves it shows coarse blocks (one preview sample per 8 x 8, then 4 x 4, 2 x 2 pixels);
// when it stops, full-quality tiles replace them within a time budget per frame, until the
// image equals what `WhittedTracer::render` gives. WASD (and Q/E) move, the mouse looks around
// while the left button is held, Escape closes.
#pragma once
#include <string>

#include "engine/io/image.h"
#include "reference/whitted_tracer.h"
#include "engine/scene/scene.h"

namespace nusselt::viewer {

struct ViewOptions {
  int max_frames = 0;     // stop after this many frames, or once converged if set (0: until closed)
  float exposure = 1.0f;  // applied before sRGB encoding
  float move_speed = 1.0f;  // metres per second for WASD
  std::string title = "Nusselt trace";
};

struct ViewResult {
  io::Image image;        // what the window showed last (linear radiance)
  int frames = 0;
  bool converged = false;  // every pixel at full quality for the final camera
};

// Opens the window (throws gl::ContextError without a display) and runs until closed.
ViewResult run_progressive_view(reference::WhittedTracer& tracer, scene::Camera camera, const ViewOptions& options);

}  // namespace nusselt::viewer
