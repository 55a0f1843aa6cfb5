#include "engine/gl/self_test.h"

#include <cstddef>
#include <cstdint>
#include <random>

#include <fmt/format.h>

#include "engine/gl/buffer.h"
#include "engine/gl/gpu_timer.h"
#include "engine/gl/shader_program.h"
#include "shaders/gpu_layout.h"

namespace nusselt::gl {
namespace {

constexpr std::uint32_t kScale = 3;  // SELFTEST_SCALE, injected as a define

void check_reduce(SelfTestReport& report, unsigned count) {
  std::mt19937 rng(20261213u);
  std::vector<std::uint32_t> values(count);
  for (auto& v : values) v = rng() & 0xffffu;
  const unsigned group = NU_SELFTEST_GROUP_SIZE;
  const unsigned groups = (count + group - 1) / group;

  ShaderProgram program = ShaderProgram::compute("selftest/reduce.comp", {{"SELFTEST_SCALE", fmt::format("{}u", kScale)}});
  Buffer input = Buffer::from(values);
  Buffer output(groups * sizeof(std::uint32_t));
  input.bind_storage(0);
  output.bind_storage(1);
  program.use();
  GpuTimer timer;
  timer.begin();
  glDispatchCompute(groups, 1, 1);
  timer.end();
  std::vector<std::uint32_t> sums = output.read_all<std::uint32_t>();
  report.reduce_gpu_ms = timer.elapsed_ms();

  unsigned wrong = 0;
  for (unsigned g = 0; g < groups; ++g) {
    std::uint32_t expect = 0;
    for (unsigned i = g * group; i < std::min(count, (g + 1) * group); ++i) expect += values[i] * kScale;
    wrong += sums[g] != expect;
  }
  report.passed &= wrong == 0;
  report.lines.push_back(wrong == 0 ? fmt::format("ok   reduce: {} groups exact ({:.3f} ms GPU)", groups, report.reduce_gpu_ms)
                                    : fmt::format("FAIL reduce: {} of {} group sums differ from the CPU", wrong, groups));
}

struct Member {
  const char* glsl_name;
  size_t cpp_offset;
};

void check_struct(SelfTestReport& report, GLuint program, const char* block_array, size_t cpp_size,
                  const std::vector<Member>& members) {
  std::vector<std::string> problems;
  for (const Member& m : members) {
    std::string name = fmt::format("{}[0].{}", block_array, m.glsl_name);
    GLuint index = glGetProgramResourceIndex(program, GL_BUFFER_VARIABLE, name.c_str());
    if (index == GL_INVALID_INDEX) {
      problems.push_back(name + " not found");
      continue;
    }
    const GLenum props[] = {GL_OFFSET, GL_TOP_LEVEL_ARRAY_STRIDE};
    GLint values[2] = {};
    glGetProgramResourceiv(program, GL_BUFFER_VARIABLE, index, 2, props, 2, nullptr, values);
    if (static_cast<size_t>(values[0]) != m.cpp_offset)
      problems.push_back(fmt::format("{} at offset {} in GLSL, {} in C++", m.glsl_name, values[0], m.cpp_offset));
    if (static_cast<size_t>(values[1]) != cpp_size)
      problems.push_back(fmt::format("array stride {} in GLSL, sizeof {} in C++", values[1], cpp_size));
  }
  report.passed &= problems.empty();
  std::string detail;
  for (const auto& p : problems) detail += "; " + p;
  report.lines.push_back(problems.empty() ? fmt::format("ok   layout: {} matches C++ ({} bytes)", block_array, cpp_size)
                                          : fmt::format("FAIL layout: {}{}", block_array, detail));
}

void check_layouts(SelfTestReport& report) {
  ShaderProgram probe = ShaderProgram::compute("selftest/layout_probe.comp");
  using gpu::GpuMaterial;
  using gpu::GpuPoint;
  using gpu::GpuTriangle;
  using gpu::GpuViewStats;
  using gpu::GpuLodLevel;
  using gpu::GpuChildRange;
  check_struct(report, probe.id(), "points", sizeof(GpuPoint),
               {{"position", offsetof(GpuPoint, position)},
                {"material", offsetof(GpuPoint, material)},
                {"normal", offsetof(GpuPoint, normal)},
                {"flags", offsetof(GpuPoint, flags)}});
  check_struct(report, probe.id(), "materials", sizeof(GpuMaterial),
               {{"albedo", offsetof(GpuMaterial, albedo)},
                {"kind", offsetof(GpuMaterial, kind)},
                {"emission", offsetof(GpuMaterial, emission)},
                {"param", offsetof(GpuMaterial, param)}});
  check_struct(report, probe.id(), "triangles", sizeof(GpuTriangle),
               {{"a", offsetof(GpuTriangle, a)},
                {"b", offsetof(GpuTriangle, b)},
                {"c", offsetof(GpuTriangle, c)},
                {"material", offsetof(GpuTriangle, material)}});
  check_struct(report, probe.id(), "levels", sizeof(GpuLodLevel),
               {{"first_triangle", offsetof(GpuLodLevel, first_triangle)},
                {"triangle_count", offsetof(GpuLodLevel, triangle_count)},
                {"distance_threshold", offsetof(GpuLodLevel, distance_threshold)},
                {"geometric_error", offsetof(GpuLodLevel, geometric_error)},
                {"lighting_distance", offsetof(GpuLodLevel, lighting_distance)}});
  check_struct(report, probe.id(), "children", sizeof(GpuChildRange),
               {{"first", offsetof(GpuChildRange, first)},
                {"count", offsetof(GpuChildRange, count)},
                {"distance_threshold", offsetof(GpuChildRange, distance_threshold)}});
  check_struct(report, probe.id(), "stats", sizeof(GpuViewStats),
               {{"triangles_visited", offsetof(GpuViewStats, triangles_visited)},
                {"triangles_rasterized", offsetof(GpuViewStats, triangles_rasterized)},
                {"queue_overflows", offsetof(GpuViewStats, queue_overflows)},
                {"triangles_culled", offsetof(GpuViewStats, triangles_culled)},
                {"triangles_recorded", offsetof(GpuViewStats, triangles_recorded)},
                {"regions_seen", offsetof(GpuViewStats, regions_seen)}});
  using gpu::GpuPointLod;
  using gpu::GpuPointSource;
  using gpu::GpuPointState;
  using gpu::GpuScheduleCounters;
  check_struct(report, probe.id(), "sources", sizeof(GpuPointSource),
               {{"a", offsetof(GpuPointSource, a)},
                {"b", offsetof(GpuPointSource, b)},
                {"c", offsetof(GpuPointSource, c)},
                {"direct", offsetof(GpuPointSource, direct)},
                {"weight", offsetof(GpuPointSource, weight)},
                {"level", offsetof(GpuPointSource, level)}});
  check_struct(report, probe.id(), "point_lods", sizeof(GpuPointLod),
               {{"first_source", offsetof(GpuPointLod, first_source)},
                {"first_level", offsetof(GpuPointLod, first_level)},
                {"level_count", offsetof(GpuPointLod, level_count)},
                {"flags", offsetof(GpuPointLod, flags)}});
  check_struct(report, probe.id(), "states", sizeof(GpuPointState),
               {{"flags", offsetof(GpuPointState, flags)},
                {"wait", offsetof(GpuPointState, wait)},
                {"lit_frame", offsetof(GpuPointState, lit_frame)},
                {"level", offsetof(GpuPointState, level)},
                {"seen", offsetof(GpuPointState, seen)},
                {"affects", offsetof(GpuPointState, affects)}});
  check_struct(report, probe.id(), "counters", sizeof(GpuScheduleCounters),
               {{"apply_groups_x", offsetof(GpuScheduleCounters, apply_groups_x)},
                {"queued", offsetof(GpuScheduleCounters, queued)},
                {"visible_pending", offsetof(GpuScheduleCounters, visible_pending)},
                {"changed", offsetof(GpuScheduleCounters, changed)},
                {"peak_irradiance", offsetof(GpuScheduleCounters, peak_irradiance)},
                {"changed_regions", offsetof(GpuScheduleCounters, changed_regions)},
                {"changed_regions_before", offsetof(GpuScheduleCounters, changed_regions_before)}});
  using gpu::GpuClusterNode;
  check_struct(report, probe.id(), "nodes", sizeof(GpuClusterNode),
               {{"centre", offsetof(GpuClusterNode, centre)},
                {"radius", offsetof(GpuClusterNode, radius)},
                {"cone_axis", offsetof(GpuClusterNode, cone_axis)},
                {"cone_cos", offsetof(GpuClusterNode, cone_cos)},
                {"first", offsetof(GpuClusterNode, first)},
                {"count_level", offsetof(GpuClusterNode, count_level)},
                {"triangles", offsetof(GpuClusterNode, triangles)},
                {"region", offsetof(GpuClusterNode, region)}});
  using gpu::GpuCutEntry;
  check_struct(report, probe.id(), "cut", sizeof(GpuCutEntry),
               {{"triangle", offsetof(GpuCutEntry, triangle)},
                {"weight", offsetof(GpuCutEntry, weight)},
                {"pixels", offsetof(GpuCutEntry, pixels)}});
  using gpu::GpuSun;
  check_struct(report, probe.id(), "suns", sizeof(GpuSun),
               {{"position", offsetof(GpuSun, position)},
                {"radius", offsetof(GpuSun, radius)},
                {"radiance", offsetof(GpuSun, radiance)},
                {"material", offsetof(GpuSun, material)}});
  using gpu::GpuSunStats;
  check_struct(report, probe.id(), "sun_stats", sizeof(GpuSunStats),
               {{"triangles_tested", offsetof(GpuSunStats, triangles_tested)},
                {"flags", offsetof(GpuSunStats, flags)}});
}

}  // namespace

SelfTestReport run_self_test(unsigned values) {
  SelfTestReport report;
  check_reduce(report, values);
  check_layouts(report);
  return report;
}

}  // namespace nusselt::gl
