// Auto mode's choice per cluster (shading/auto_mode.hpp) on constructed clusters, from exact
// counts: Gouraud where its estimated error is within the aim, else the cheaper of per-pixel Phong
// and subdivision under the cost model, subdivision only where its levels meet the aim; and the
// per-draw rule (the patch path's cost per draw) must move clusters to per-pixel shading only when
// that is cheaper in total.
#include "shading/auto_mode.hpp"
#include "shading/frame_block.hpp"

#include <fdphong/math.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace fdphong::shading {
namespace {

// 1 us a patch, 0.5 us a further generated triangle, 0.01 us a pixel-light, 100 us a patch draw.
CostModel costs() { return {1.0, 0.5, 0.01, 100.0}; }

// Target 2: the aim is 0.7 x 2 = 1.4 (RMSE), 1.96 in squared error.
constexpr double kTarget = 2.0;

ClusterKind kindOf(const ClusterEstimate& e, int lights = 8, CostModel c = costs()) {
  std::vector<ClusterKind> kinds = {ClusterKind::Patch};
  allocateKinds({e}, c, lights, kTarget, kinds);
  return kinds[0];
}

TEST(AutoChoice, EachKindWinsWhereItCostsLeast) {
  // 62 front patches of 400 pixels each, at level 3: subdivision adds 62 + 8 x 62 x 0.5 = 310 us,
  // lighting their 24 800 pixels with 8 lights 1984 us.
  ClusterEstimate large{124, 62, 24800, 9 * 62, false, 9.0, 1.0};
  EXPECT_DOUBLE_EQ(subdivisionCost(large, costs()), 62 + 8 * 62 * 0.5);
  EXPECT_DOUBLE_EQ(perPixelCost(large, costs(), 8), 24800 * 8 * 0.01);

  ClusterEstimate flat = large;
  flat.gouraudError = 1.9;  // RMSE 1.38, within the aim of 1.4
  EXPECT_EQ(kindOf(flat), ClusterKind::Plain) << "Gouraud within the aim";

  EXPECT_EQ(kindOf(large), ClusterKind::Patch) << "RMSE 3 as Gouraud, 1 subdivided, for 310 us against 1984 us";

  // The same patches at 5 pixels each: 310 pixels cost 24.8 us per pixel, far below subdivision.
  ClusterEstimate small = large;
  small.pixels = 310;
  EXPECT_EQ(kindOf(small), ClusterKind::Phong);

  // With one light instead of 8 the same large cluster costs 248 us per pixel, under 310 us.
  EXPECT_EQ(kindOf(large, 1), ClusterKind::Phong);
}

TEST(AutoChoice, SubdivisionOnlyWhereItBringsAClusterWithinTheTarget) {
  // Over the target as Gouraud (RMSE 3); subdivision is cheaper than per pixel, but its sampled
  // levels leave RMSE 2.1 (squared 4.41 > 4): per pixel. At RMSE 1.5 it is subdivided.
  ClusterEstimate short_{124, 62, 24800, 9 * 62, false, 9.0, 4.41};
  EXPECT_EQ(kindOf(short_), ClusterKind::Phong);
  short_.subdividedError = 2.25;
  EXPECT_EQ(kindOf(short_), ClusterKind::Patch);
  // Every sampled patch at level 1: subdividing changes nothing, and Gouraud is over the aim.
  ClusterEstimate levelOne{124, 62, 24800, 62, true, 9.0, 9.0};
  EXPECT_EQ(kindOf(levelOne), ClusterKind::Phong);
  // Subdivision's error is never taken below what adaptive subdivision keeps at its target
  // ((0.85 x 1.2)^2 at target 1.2), nor above Gouraud's.
  ClusterEstimate exact{124, 62, 24800, 9 * 62, false, 9.0, 0.0};
  EXPECT_DOUBLE_EQ(subdivisionError(exact, 1.2), 0.85 * 0.85 * 1.2 * 1.2);
  exact.subdividedError = 20.0;
  EXPECT_DOUBLE_EQ(subdivisionError(exact, 1.2), 9.0);
}

TEST(AutoChoice, ThePatchDrawGoesPerPixelWhenThatCostsLessInTotal) {
  // Two clusters subdivided at 310 us each; per pixel 400 us each. With a patch draw of 100 us
  // subdivision costs 720 us against 800: it stays. At 300 us a draw, 920 against 800: per pixel.
  ClusterEstimate e{124, 62, 5000, 9 * 62, false, 9.0, 1.0};
  ASSERT_DOUBLE_EQ(perPixelCost(e, costs(), 8), 400.0);
  std::vector<ClusterKind> kinds = {ClusterKind::Patch, ClusterKind::Patch};
  allocateKinds({e, e}, costs(), 8, kTarget, kinds);
  EXPECT_EQ(kinds, (std::vector<ClusterKind>{ClusterKind::Patch, ClusterKind::Patch}));
  CostModel dear = costs();
  dear.patchDrawUs = 300;
  kinds = {ClusterKind::Patch, ClusterKind::Patch};
  allocateKinds({e, e}, dear, 8, kTarget, kinds);
  EXPECT_EQ(kinds, (std::vector<ClusterKind>{ClusterKind::Phong, ClusterKind::Phong}));
}

TEST(AutoChoice, ADrawSharesItsErrorBudget) {
  // RMSE 1.8 on 10 000 pixels (over the aim of 1.4, under the target of 2) beside RMSE 0.5 on
  // 30 000: the draw holds (10 000 x 3.24 + 30 000 x 0.25) / 40 000 = 1.0 < 1.96, both Gouraud.
  ClusterEstimate over{124, 62, 10000, 9 * 62, false, 1.8 * 1.8, 1.0};
  ClusterEstimate under{124, 62, 30000, 9 * 62, false, 0.5 * 0.5, 0.1};
  std::vector<ClusterKind> kinds = {ClusterKind::Patch, ClusterKind::Patch};
  allocateKinds({over, under}, costs(), 8, kTarget, kinds);
  EXPECT_EQ(kinds, (std::vector<ClusterKind>{ClusterKind::Plain, ClusterKind::Plain}));
  // Alone, the first is over the aim: it is upgraded (subdivided: 310 us against 800 us per pixel).
  kinds = {ClusterKind::Patch};
  allocateKinds({over}, costs(), 8, kTarget, kinds);
  EXPECT_EQ(kinds[0], ClusterKind::Patch);
  // Over the target on its own (RMSE 2.5), a cluster is upgraded whatever its neighbours hold.
  ClusterEstimate far{124, 62, 1000, 9 * 62, false, 2.5 * 2.5, 1.0};
  kinds = {ClusterKind::Patch, ClusterKind::Patch};
  allocateKinds({far, under}, costs(), 8, kTarget, kinds);
  EXPECT_EQ(kinds, (std::vector<ClusterKind>{ClusterKind::Phong, ClusterKind::Plain}))
      << "80 us per pixel, 310 subdivided";
  // Two clusters over the aim, where upgrading either one suffices: one of them goes.
  ClusterEstimate big{124, 62, 20000, 62, true, 2.0 * 2.0, 4.0}, small = big;
  small.pixels = 10000;
  ClusterEstimate calm{124, 62, 60000, 62, true, 0.2 * 0.2, 0.04};
  kinds = {ClusterKind::Patch, ClusterKind::Patch, ClusterKind::Patch};
  allocateKinds({big, small, calm}, costs(), 8, kTarget, kinds);
  // Excess: 20 000 x 2.04 + 10 000 x 2.04 - 60 000 x 1.92 < 0: all Gouraud.
  EXPECT_EQ(kinds, (std::vector<ClusterKind>{ClusterKind::Plain, ClusterKind::Plain, ClusterKind::Plain}));
  calm.pixels = 20000;  // excess 61 200 - 38 400 = 22 800; either upgrade removes 40 000 or more,
  kinds = {ClusterKind::Patch, ClusterKind::Patch, ClusterKind::Patch};  // both 50 per microsecond
  allocateKinds({big, small, calm}, costs(), 8, kTarget, kinds);
  EXPECT_EQ(kinds[2], ClusterKind::Plain);
  EXPECT_EQ(int(kinds[0] == ClusterKind::Phong) + int(kinds[1] == ClusterKind::Phong), 1) << "one upgrade is enough";
}

// With frames, the error is the frame's: a draw over the target on its own stays Gouraud where the
// frame's other draws leave error to spare, and where the frame is over its aim the best upgrades
// of the whole frame are made, in whichever draw they are.
TEST(AutoChoice, AFrameSharesItsErrorAcrossDraws) {
  // Draw A: one cluster at RMSE 3 (over the target alone), 24 800 pixels. Draw B: a flat cluster
  // (squared error 0.25) of 2 480 000 pixels: the frame's mean squared error is
  // (24 800 x 9 + 2 480 000 x 0.25) / 2 504 800 = 0.34, under the aim's 1.96.
  const ClusterEstimate a{124, 62, 24800, 9 * 62, false, 9.0, 1.0};
  const ClusterEstimate b{12400, 6200, 2480000, 6200, false, 0.25, 0.25};
  AutoFramePrice frame;
  std::vector<ClusterKind> kindsA = {ClusterKind::Patch}, kindsB = {ClusterKind::Patch};
  // The first frame has no price yet: each draw meets the aim alone.
  allocateKinds({a}, costs(), 8, kTarget, kindsA, &frame);
  allocateKinds({b}, costs(), 8, kTarget, kindsB, &frame);
  EXPECT_EQ(kindsA[0], ClusterKind::Patch);
  EXPECT_EQ(kindsB[0], ClusterKind::Plain);
  frame.endFrame();
  ASSERT_TRUE(frame.known());
  EXPECT_EQ(frame.price(0.7 * kTarget), std::numeric_limits<double>::infinity()) << "the frame is within its aim";
  kindsA = {ClusterKind::Patch};
  allocateKinds({a}, costs(), 8, kTarget, kindsA, &frame);
  EXPECT_EQ(kindsA[0], ClusterKind::Plain) << "the frame has error to spare for draw A's cluster";

  // A frame over its aim: B at RMSE 1.87 (3.5, within the target, over the aim), and a third draw
  // C, at 2.5 on 100 000 pixels, whose patches are all at level 1 (per pixel is its one upgrade:
  // 250 000 for 8 000 us, 31 a microsecond). The excess over the aim is
  // 24 800 x 9 + 2 480 000 x 3.5 + 100 000 x 2.5 - 1.96 x 2 604 800 = 4 047 792. Subdividing B
  // removes 2 480 000 x (3.5 - 1.0404) for 6 200 us (984 a microsecond; 1.0404 = (0.85 x 1.2)^2,
  // what subdivision keeps), more than the excess alone: that is the frame's price. Alone, C's
  // draw is over its aim and lit per pixel; in the frame it is not worth the price and stays
  // Gouraud. A, over the target on its own, keeps its own promise (subdivided, the cheapest that
  // meets it) as the frame has no error to spare.
  ClusterEstimate rough = b;
  rough.gouraudError = 3.5;
  const ClusterEstimate c{500, 250, 100000, 250, true, 2.5, 2.5};
  std::vector<ClusterKind> kindsRough, kindsC = {ClusterKind::Patch};
  allocateKinds({c}, costs(), 8, kTarget, kindsC);
  EXPECT_EQ(kindsC[0], ClusterKind::Phong) << "alone, C's draw is over its aim";
  const auto frameOf = [&] {
    kindsA = {ClusterKind::Patch};
    kindsRough = {ClusterKind::Patch};
    kindsC = {ClusterKind::Patch};
    allocateKinds({a}, costs(), 8, kTarget, kindsA, &frame);
    allocateKinds({rough}, costs(), 8, kTarget, kindsRough, &frame);
    allocateKinds({c}, costs(), 8, kTarget, kindsC, &frame);
    frame.endFrame();
  };
  frameOf();
  const double bPrice = 2480000 * (3.5 - 1.02 * 1.02) / 6200;
  EXPECT_NEAR(frame.price(0.7 * kTarget), bPrice, 1e-9 * bPrice);
  frameOf();
  EXPECT_EQ(kindsRough[0], ClusterKind::Patch) << "the frame's best upgrade";
  EXPECT_EQ(kindsC[0], ClusterKind::Plain) << "not worth the frame's price";
  EXPECT_EQ(kindsA[0], ClusterKind::Patch) << "over the target on its own, in a frame without error to spare";
  // At a tighter target the upgrades cannot bring the frame to its aim: every one is worth it.
  EXPECT_DOUBLE_EQ(frame.price(0.7 * 1.0), 0.0);
}

TEST(AutoChoice, TheAimIsAShareOfTheTarget) {
  EXPECT_FLOAT_EQ(autoSubdivisionTarget(2.0f), float(kAutoSubdivisionAim * 2.0));
  // RMSE 1.45 as Gouraud: over the aim at target 2 (1.4), within it at target 2.2 (1.54).
  ClusterEstimate e{124, 62, 24800, 9 * 62, false, 1.45 * 1.45, 1.0};
  EXPECT_NE(kindOf(e), ClusterKind::Plain);
  std::vector<ClusterKind> kinds = {ClusterKind::Patch};
  allocateKinds({e}, costs(), 8, 2.2, kinds);
  EXPECT_EQ(kinds[0], ClusterKind::Plain);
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
  const PatchCeilings mirror(mesh, block, 64, true);
  chooseAutoKinds(set, mirror, costs(), 8, kTarget, kinds, estimates);
  EXPECT_EQ(kinds, (std::vector<ClusterKind>{ClusterKind::Culled, ClusterKind::Plain, ClusterKind::Culled}));
  ASSERT_EQ(estimates.size(), 3u);
  EXPECT_EQ(estimates[0].patches, 0.0);
}

// Auto's estimate of Gouraud's error (PatchCeilings::gouraudError) on one triangle facing the eye
// under a point light close above it, the material so bright that without a texture both Gouraud
// and per-pixel lighting clamp to white everywhere: no error to see. With a base-colour texture
// (whose texels the CPU does not have) the estimate must not clamp, or it would call the cluster
// exact where any texel under 1 shows the lighting's variation.
TEST(AutoChoice, ATexturedMaterialsErrorIsBoundedNotTakenAsWhite) {
  MeshGeometry mesh;
  mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  mesh.normals = {normalize(Vec3{-0.6f, -0.6f, 1}), normalize(Vec3{0.6f, -0.6f, 1}), normalize(Vec3{0, 0.6f, 1})};
  mesh.indices = {0, 1, 2};
  Camera camera;
  camera.view = lookAt({0, 0, 4}, {0, 0, 0}, {0, 1, 0});
  camera.projection = perspective(0.8f, 1.0f, 0.1f, 100.0f);
  camera.viewportWidth = camera.viewportHeight = 512;
  Material material;
  material.diffuse = {50, 50, 50};  // saturates wherever N.L > 0.02
  material.shininess = 16;
  Light light;
  light.position = {0.2f, 0.1f, 1.5f};
  const std::vector<Light> lights = {light};
  const Config config;
  FrameBlock block{};
  packFrame(block, {camera, material, lights, config, 64}, Mat4{});
  const float untextured = PatchCeilings(mesh, block, 64, true).gouraudError(0);
  material.baseColourTexture = 1;  // only the flag matters on the CPU
  packFrame(block, {camera, material, lights, config, 64}, Mat4{});
  const float textured = PatchCeilings(mesh, block, 64, true).gouraudError(0);
  EXPECT_EQ(untextured, 0.0f) << "saturated: Gouraud and per-pixel lighting are both white";
  EXPECT_GT(textured, 4.0f) << "a texel under 1 shows the lighting's variation: an RMSE of 2/255 or more here";
}

}  // namespace
}  // namespace fdphong::shading
