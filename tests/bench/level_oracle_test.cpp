// The level oracle of fdphong-bench (tools/bench/level_oracle.*): its curve against brute force
// over every choice of levels, and its model of the error against the images on a corpus mesh.
#include "gl_fixture.hpp"
#include "level_oracle.hpp"

#include <fdphong/io.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

namespace fdphong {
namespace {

using bench::kOracleTop;
using bench::nativeTriangles;
using bench::OracleCurve;
using bench::PatchErrors;

// The fewest triangles over every choice of one level (1..top) per patch whose errors sum to at
// most `error`.
double bruteForce(const std::vector<PatchErrors>& patches, int top, double error) {
  double best = -1;
  std::vector<int> level(patches.size(), 1);
  while (true) {
    double e = 0, t = 0;
    for (std::size_t i = 0; i < patches.size(); ++i) {
      e += patches[i][std::size_t(level[i])];
      t += nativeTriangles(level[i]);
    }
    if (e <= error && (best < 0 || t < best)) best = t;
    std::size_t i = 0;
    while (i < level.size() && level[i] == top) level[i++] = 1;
    if (i == level.size()) return best;
    ++level[i];
  }
}

// Errors that fall with the level, unevenly (a highlight between vertices at some levels: not
// convex), beyond `top` no lower.
PatchErrors unevenErrors(std::mt19937& random, int top) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PatchErrors e{};
  e[0] = 100;
  e[1] = 1000.0 * u(random);
  for (int n = 2; n <= kOracleTop; ++n)
    e[std::size_t(n)] = n <= top ? e[std::size_t(n - 1)] * (0.2 + 0.8 * u(random)) : e[std::size_t(top)];
  return e;
}

TEST(LevelOracle, NeverAboveTheFewestTrianglesOfAnyChoiceOfLevels) {
  std::mt19937 random(7);
  constexpr int kTop = 6;  // 6^4 choices for 4 patches
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<PatchErrors> patches;
    for (int i = 0; i < 4; ++i) patches.push_back(unevenErrors(random, kTop));
    const OracleCurve curve(patches);
    double total = 0;
    for (const PatchErrors& p : patches) total += p[1];
    for (double share : {0.9, 0.5, 0.2, 0.05, 0.01}) {
      const double best = bruteForce(patches, kTop, share * total);
      const double oracle = curve.trianglesFor(share * total);
      if (best < 0) continue;  // out of reach with these levels
      EXPECT_GE(oracle, 4.0) << "every patch has at least its base triangle";
      EXPECT_LE(oracle, best + 1e-9) << "trial " << trial << ", " << share << " of the error";
    }
  }
}

TEST(LevelOracle, IdenticalSmoothPatchesTakeOneLevelEach) {
  // Errors falling as n^-4 (a smooth function's squared interpolation error): the same level for
  // all is the optimum at that level's error, and the curve is exact there (a vertex, not
  // interpolated).
  PatchErrors e{};
  e[0] = 50;
  for (int n = 1; n <= kOracleTop; ++n) e[std::size_t(n)] = 1e4 / std::pow(double(n), 4.0);
  const std::vector<PatchErrors> patches(10, e);
  const OracleCurve curve(patches);
  for (int level : {1, 2, 3, 5, 8, 16}) {
    EXPECT_NEAR(curve.trianglesFor(10 * e[std::size_t(level)]), 10 * nativeTriangles(level), 1e-6) << "L" << level;
  }
  // Halfway between two levels' errors: between their counts.
  const double between = curve.trianglesFor(5 * (e[4] + e[5]));
  EXPECT_GT(between, 10 * nativeTriangles(4));
  EXPECT_LT(between, 10 * nativeTriangles(5));
  EXPECT_EQ(curve.trianglesFor(0.0), -1) << "no error at all is out of reach";
  // A patch without pixels costs nothing.
  PatchErrors hidden = e;
  hidden[0] = 0;
  std::vector<PatchErrors> withHidden = patches;
  withHidden.push_back(hidden);
  EXPECT_DOUBLE_EQ(OracleCurve(withHidden).trianglesFor(10 * e[3]), 10 * nativeTriangles(3));
}

// The model against the images, on a corpus mesh at a ninth of the corpus's pixels: Gouraud's
// PSNR from the model (each patch's error from about two samples a pixel) within 0.5 dB of the
// images' (measured 0.03 dB at 1080p); every captured patch found; the oracle never above the
// run's own levels counted its way; and the adaptive levels within 1.5x the oracle's triangles
// (measured 1.1-1.4x at 1080p, docs/benchmarks.md) and below uniform's at the same error.
// The oracle over one view of `source` at 640x360 with the corpus's 8 lights and the mesh's own
// shininess: uniform `levels`, then adaptive at `targets`.
std::vector<bench::OracleView> oracleOf(const std::string& source, std::vector<int> levels,
                                        std::vector<float> targets) {
  auto scene = io::loadScene(source);
  EXPECT_TRUE(scene) << scene.error();
  if (!scene) return {};
  bench::Plan plan;
  plan.scenes = {{source, source}};
  bench::View view;
  view.width = 640;
  view.height = 360;
  view.shininess = 0;
  plan.views = {view};
  std::vector<bench::Method> methods;
  for (int level : levels) {
    bench::Method m;
    m.family = "uniform";
    m.config.mode = ShadingMode::Subdivision;
    m.config.level = level;
    methods.push_back(m);
  }
  for (float target : targets) {
    bench::Method m;
    m.family = "adaptive";
    m.config.mode = ShadingMode::Subdivision;
    m.config.adaptive = true;
    m.config.errorTarget = target;
    methods.push_back(m);
  }
  plan.methods = {methods};
  std::vector<bench::OracleView> views;
  const Status s = bench::runLevelOracle(testing::context(), plan, {*scene}, {},
                                         [&](const bench::OracleView& v) { views.push_back(v); });
  EXPECT_TRUE(s) << s.error();
  return views;
}

TEST(LevelOracle, ModelsTheImagesErrorAndPricesEachRun) {
  const std::vector<bench::OracleView> views = oracleOf("builtin:blob:1", {4, 6, 8}, {2.0f});
  ASSERT_EQ(views.size(), 1u);
  const bench::OracleView& v = views[0];
  EXPECT_GT(v.patches, 40u);
  EXPECT_TRUE(v.visibility) << v.visibilityMissing;
  EXPECT_EQ(v.unmatched, 0u);
  EXPECT_NEAR(v.gouraudModelPsnr, v.gouraudImagePsnr, 0.5);
  ASSERT_EQ(v.runs.size(), 4u);
  for (const bench::OracleRun& r : v.runs) {
    EXPECT_GT(r.oracleTriangles, 0) << r.method;
    EXPECT_LE(r.oracleTriangles, r.pricedTriangles + 1e-6) << r.method;
    EXPECT_GE(r.pricedTriangles, double(r.triangles)) << r.method;
    std::printf("%s: %llu triangles (%.0f priced), model %.2f dB, oracle %.0f\n", r.method.c_str(),
                static_cast<unsigned long long>(r.triangles), r.pricedTriangles, r.modelPsnr, r.oracleTriangles);
  }
  const bench::OracleRun& a = v.runs.back();
  EXPECT_LE(double(a.triangles), 1.5 * a.oracleTriangles);
  // Uniform's triangles at the adaptive run's model PSNR, log-linear between the levels around it.
  bool bracketed = false;
  for (std::size_t i = 1; i + 1 < v.runs.size(); ++i) {
    const bench::OracleRun &lo = v.runs[i - 1], &hi = v.runs[i];
    if (a.modelPsnr < lo.modelPsnr || a.modelPsnr > hi.modelPsnr) continue;
    const double f = (a.modelPsnr - lo.modelPsnr) / (hi.modelPsnr - lo.modelPsnr);
    const double uniform = std::exp((1 - f) * std::log(double(lo.triangles)) + f * std::log(double(hi.triangles)));
    bracketed = true;
    EXPECT_LT(double(a.triangles), uniform) << "adaptive e2 against uniform at its error";
    std::printf("adaptive e2 / uniform at %.2f dB: %.2f\n", a.modelPsnr, double(a.triangles) / uniform);
  }
  EXPECT_TRUE(bracketed) << "adaptive e2's model PSNR " << a.modelPsnr << " is outside uniform L4-L8's";
}

// A model whose parts hide each other: each patch's error counts over the pixels the frame shows
// of it. Over its whole window area, hidden parts too, Gouraud's model PSNR was 35.1 dB against
// the images' 38.4 at 1080p; over its visible pixels 38.40 against 38.36.
TEST(LevelOracle, CountsOnlyThePixelsTheFrameShows) {
  const std::string wuson = "/usr/share/assimp/models/OBJ/WusonOBJ.obj";
  ASSERT_TRUE(std::filesystem::exists(wuson)) << wuson << " is missing: scripts/deps installs assimp-testmodels";
  const std::vector<bench::OracleView> views = oracleOf(wuson, {2}, {});
  ASSERT_EQ(views.size(), 1u);
  const bench::OracleView& v = views[0];
  ASSERT_TRUE(v.visibility) << v.visibilityMissing;
  EXPECT_EQ(v.unmatched, 0u);
  EXPECT_NEAR(v.gouraudModelPsnr, v.gouraudImagePsnr, 0.5);
  std::printf("WusonOBJ at 640x360: Gouraud %.2f dB from the images, %.2f from the model over %.0f pixels\n",
              v.gouraudImagePsnr, v.gouraudModelPsnr, v.pixels);
}

}  // namespace
}  // namespace fdphong

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
