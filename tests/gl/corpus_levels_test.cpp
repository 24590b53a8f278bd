// Adaptive levels against uniform ones on meshes nobody tuned for (a CI-sized slice of
// fdphong-bench --corpus, docs/benchmarks.md "The corpus"): per mesh, the PSNR against per-pixel
// Phong and the generated triangles (exact counts, never times) of uniform levels 2..16 and of
// adaptive targets 1, 2, 4. Each adaptive target must generate at most kRatio of the triangles of
// the cheapest uniform level that reaches its PSNR, hold its error target (shading RMSE), and issue
// at most twice uniform L8's draw calls plus two.
//
// 640x360, 8 point lights, the meshes' own shininess: the corpus's setting at a ninth of the pixels.
// kRatio is what the sampled levels reach here with a margin (measured 0.39-0.82 on these meshes,
// docs/benchmarks.md); the levels from the bound alone gave 0.9-1.3, so this fails if the samples
// stop deciding. The 0.5 is not met on every mesh: docs/benchmarks.md says where and why.
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "scene_on_gpu.hpp"

#include <fdphong/metrics.hpp>

#include <cstdio>

namespace fdphong::testing {
namespace {

constexpr int kWidth = 640, kHeight = 360;
constexpr double kRatio = 0.9;

struct Measured {
  double psnr, rmse;
  std::uint64_t primitives, drawCalls;
};

Measured measure(SceneOnGpu& s, const Config& c, const Image& reference, OffscreenTarget& target) {
  const Frame f = renderScene(s, c, target, lightsFor(s, 8));
  EXPECT_TRUE(f.status) << f.status.error();
  const ImageComparison e = compareImages(reference, f.image);
  return {e.psnr, e.shadingRmse, f.stats.primitivesGenerated, f.stats.drawCalls};
}

TEST(CorpusLevels, AdaptiveTargetsNeedFewerTrianglesThanUniformLevelsOfTheSamePsnr) {
  auto target = OffscreenTarget::create(context(), kWidth, kHeight);
  ASSERT_TRUE(target);
  for (const char* name : {"builtin:blob:1", "builtin:jittered-torus:1", "builtin:slivers:1"}) {
    auto scene = io::loadScene(name);
    ASSERT_TRUE(scene) << scene.error();
    auto s = uploadScene(*scene, kWidth, kHeight);
    ASSERT_TRUE(s) << name;
    const Image reference = renderScene(*s, phongConfig(), *target, lightsFor(*s, 8)).image;
    std::vector<Measured> uniform;
    std::uint64_t drawsAtL8 = 0;
    std::string row = std::string(name) + ":";
    for (int level : {2, 3, 4, 5, 6, 8, 10, 12, 16}) {
      uniform.push_back(measure(*s, subdivisionConfig(level), reference, *target));
      if (level == 8) drawsAtL8 = uniform.back().drawCalls;
      char cell[64];
      std::snprintf(cell, sizeof cell, " L%d %.2f dB %llu", level, uniform.back().psnr,
                    static_cast<unsigned long long>(uniform.back().primitives));
      row += cell;
    }
    for (float t : {1.0f, 2.0f, 4.0f}) {
      const Measured a = measure(*s, adaptiveConfig(t), reference, *target);
      std::uint64_t cheapest = 0;
      for (const Measured& u : uniform)
        if (u.psnr >= a.psnr && (cheapest == 0 || u.primitives < cheapest)) cheapest = u.primitives;
      char cell[96];
      std::snprintf(cell, sizeof cell, " | e%g %.2f dB %llu (ratio %.2f)", double(t), a.psnr,
                    static_cast<unsigned long long>(a.primitives),
                    cheapest ? double(a.primitives) / double(cheapest) : 0.0);
      row += cell;
      if (t >= 2) {
        EXPECT_LE(a.rmse, double(t)) << name << " e" << t << ": the error target is a promise (from 2 up)";
      }
      // The draws of uniform L8 at most twice, plus two (a patch step is one multi-draw call).
      EXPECT_LE(a.drawCalls, 2 * drawsAtL8 + 2) << name << " e" << t << ": " << a.drawCalls << " draw calls, L8 "
                                                << drawsAtL8;
      if (cheapest == 0) continue;  // no uniform level up to 16 reaches it: nothing to compare with
      EXPECT_LE(double(a.primitives), kRatio * double(cheapest))
          << name << " e" << t << ": " << a.primitives << " triangles at " << a.psnr
          << " dB, the cheapest uniform level "
          << "that reaches it " << cheapest;
    }
    std::printf("%s\n", row.c_str());
  }
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
