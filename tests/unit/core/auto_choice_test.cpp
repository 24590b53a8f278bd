// Auto mode's choice per cluster (shading/auto_mode.hpp) on constructed clusters, from exact
// counts: each of Gouraud, per-pixel Phong and subdivision must win where the cost model says it
// costs least, and the frame-wide rule (the patch path's cost per draw) must move clusters to
// per-pixel shading only when that is cheaper in total.
#include "shading/auto_mode.hpp"

#include <gtest/gtest.h>

namespace fdphong::shading {
namespace {

// 1 us a patch, 0.5 us a further generated triangle, 0.01 us a pixel-light, 100 us a patch draw.
CostModel costs() { return {1.0, 0.5, 0.01, 100.0}; }

TEST(AutoChoice, EachKindWinsWhereItCostsLeast) {
  ClusterEstimate flat{124, 62, 20000, 62, true};
  EXPECT_EQ(cheapestKind(flat, costs(), 8), ClusterKind::Plain) << "every sample at level 1: Gouraud";

  // 62 front patches of 400 pixels each, at level 3: subdivision adds 62 + 8 x 62 x 0.5 = 310 us,
  // lighting their 24 800 pixels with 8 lights 1984 us.
  ClusterEstimate large{124, 62, 24800, 9 * 62, false};
  EXPECT_EQ(cheapestKind(large, costs(), 8), ClusterKind::Patch);
  EXPECT_DOUBLE_EQ(subdivisionCost(large, costs()), 62 + 8 * 62 * 0.5);
  EXPECT_DOUBLE_EQ(perPixelCost(large, costs(), 8), 24800 * 8 * 0.01);

  // The same patches at 5 pixels each: 310 pixels cost 24.8 us per pixel, far below subdivision.
  ClusterEstimate small = large;
  small.pixels = 310;
  EXPECT_EQ(cheapestKind(small, costs(), 8), ClusterKind::Phong);

  // With one light instead of 8 the same large cluster is cheaper per pixel only below 310 us /
  // 0.01 = 31 000 pixels: at 24 800 it goes per pixel.
  EXPECT_EQ(cheapestKind(large, costs(), 1), ClusterKind::Phong);
}

ClusterSet clustersOf(int count) {
  ClusterSet set;
  for (int i = 0; i < count; ++i) {
    Cluster k;
    k.firstIndex = std::uint32_t(i) * 372;
    k.indexCount = 372;
    set.clusters.push_back(k);
  }
  return set;
}

TEST(AutoChoice, KindsOtherThanPatchAreKept) {
  // No patch cluster: nothing to sample, nothing changes (a mirror is never asked).
  ClusterSet set = clustersOf(3);
  std::vector<ClusterKind> kinds = {ClusterKind::Culled, ClusterKind::Plain, ClusterKind::Culled};
  std::vector<ClusterEstimate> estimates;
  MeshGeometry mesh;
  FrameBlock block{};
  const PatchCeilings mirror(mesh, block, 64);
  chooseAutoKinds(set, mirror, costs(), 8, kinds, estimates);
  EXPECT_EQ(kinds, (std::vector<ClusterKind>{ClusterKind::Culled, ClusterKind::Plain, ClusterKind::Culled}));
  ASSERT_EQ(estimates.size(), 3u);
  EXPECT_EQ(estimates[0].patches, 0.0);
}

}  // namespace
}  // namespace fdphong::shading
