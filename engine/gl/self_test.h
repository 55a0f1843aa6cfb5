// Checks that the current context runs Nusselt's compute path correctly: an exact integer
// reduction (shaders/selftest/reduce.comp) against the CPU, and the driver's std430 offsets and
// strides of every struct in shaders/gpu_layout.h against the C++ side.
#pragma once
#include <string>
#include <vector>

namespace nusselt::gl {

struct SelfTestReport {
  bool passed = true;
  std::vector<std::string> lines;  // one per check, starting with "ok" or "FAIL"
  double reduce_gpu_ms = 0;        // GPU time of the reduction dispatch
};

// Runs on the current context. `values` words are reduced (a seeded pattern when 0).
SelfTestReport run_self_test(unsigned values = 1u << 20);

}  // namespace nusselt::gl
