// Where the views' walks start (scene/walk_roots.h), on the valley: every instance's level is
// covered once, in entries of at most NU_WALK_MAX_COUNT triangles, the see-through instances
// (clouds, atmosphere) first; with LOD and a view hierarchy the walk starts at the tree's roots.
#include <gtest/gtest.h>

#include "engine/scene/builtin_scenes.h"
#include "engine/scene/cluster_tree.h"
#include "engine/scene/walk_roots.h"

namespace nusselt::scene {
namespace {

// Triangles each instance's entries cover, and whether the see-through ones all come first.
void expect_covers(const FlatScene& flat, const WalkRoots& roots, RootLevel which) {
  std::vector<std::uint32_t> covered(flat.instances.size(), 0);
  std::uint32_t see_through_entries = 0;
  for (std::size_t e = 0; e < roots.ranges.size(); ++e) {
    const std::uint32_t count = gpu::nu_walk_count(roots.ranges[e].y), level = gpu::nu_walk_level(roots.ranges[e].y);
    ASSERT_GE(count, 1u);
    ASSERT_LE(count, NU_WALK_MAX_COUNT);
    for (std::size_t i = 0; i < flat.instances.size(); ++i) {
      const FlatInstance& inst = flat.instances[i];
      const std::uint32_t expected = inst.first_level + (which == RootLevel::Coarsest ? 0 : inst.level_count - 1);
      if (level < inst.first_level || level >= inst.first_level + inst.level_count) continue;
      EXPECT_EQ(level, expected) << inst.name;
      const gpu::GpuLodLevel& l = flat.levels[level];
      EXPECT_GE(roots.ranges[e].x, l.first_triangle);
      EXPECT_LE(roots.ranges[e].x + count, l.first_triangle + l.triangle_count);
      covered[i] += count;
      const bool see = holds_see_through(flat, inst);
      EXPECT_EQ(see, e < roots.see_through) << inst.name << ": see-through instances come first";
      see_through_entries += see;
    }
  }
  EXPECT_EQ(see_through_entries, roots.see_through);
  for (std::size_t i = 0; i < flat.instances.size(); ++i) {
    const FlatInstance& inst = flat.instances[i];
    const std::uint32_t level = inst.first_level + (which == RootLevel::Coarsest ? 0 : inst.level_count - 1);
    EXPECT_EQ(covered[i], flat.levels[level].triangle_count) << inst.name << ": covered once";
  }
}

TEST(WalkRoots, CoverEveryInstanceOnceSeeThroughFirst) {
  const FlatScene flat = flatten(make_builtin_scene("valley"));
  const WalkRoots coarsest = instance_roots(flat, RootLevel::Coarsest);
  const WalkRoots finest = instance_roots(flat, RootLevel::Finest);
  EXPECT_GE(coarsest.see_through, 2u) << "the clouds and the atmosphere";
  expect_covers(flat, coarsest, RootLevel::Coarsest);
  expect_covers(flat, finest, RootLevel::Finest);
  EXPECT_GT(finest.ranges.size(), coarsest.ranges.size()) << "the terrain's finest level spans several entries";

  ASSERT_FALSE(flat.cluster_tree.empty());
  const WalkRoots lod = walk_roots(flat, true), no_lod = walk_roots(flat, false);
  EXPECT_EQ(lod.ranges, flat.cluster_tree.roots);
  EXPECT_EQ(lod.see_through, flat.cluster_tree.see_through_roots);
  EXPECT_EQ(no_lod.ranges, finest.ranges);
  EXPECT_EQ(no_lod.see_through, finest.see_through);
}

}  // namespace
}  // namespace nusselt::scene
