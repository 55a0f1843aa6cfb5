// What kind of device the current GL renderer is. A CPU rasterizer (Mesa's llvmpipe and
// softpipe, Google's SwiftShader) runs as many workgroups at once as it has threads, and starting
// each workgroup costs it about 0.1 ms (BENCHMARKS.md, "Views per workgroup"); a GPU runs
// thousands at once. The hemisphere kernel gives a CPU's workgroups several views each and a
// GPU's one (gi::KernelConfig::views_per_group).
#pragma once
#include <string_view>

namespace nusselt::gl {

// Whether a GL_RENDERER string names a CPU rasterizer.
bool is_cpu_renderer(std::string_view renderer);

// The same for the current context.
bool current_renderer_is_cpu();

}  // namespace nusselt::gl
