// The built-in scenes, by name: the standard Cornell box, the analytic cases of docs/reference.md
// (each with its closed form in `summary`), and the valley, the default scene of the
// demo and the benchmarks. Every one is built from generators, so it writes to JSON and reads
// back identically.
#pragma once
#include <string_view>
#include <vector>

#include "engine/scene/scene.h"

namespace nusselt::scene {

struct BuiltinScene {
  std::string_view name;
  std::string_view summary;
  Scene (*make)();
};

const std::vector<BuiltinScene>& builtin_scenes();
// Throws SceneError naming the known scenes if `name` is not one of them.
Scene make_builtin_scene(std::string_view name);

// The default scene of the demo and the benchmarks.
inline constexpr std::string_view kDefaultScene = "valley";

}  // namespace nusselt::scene
