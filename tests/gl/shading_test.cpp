// The three modes against each other on a scene with a sharp highlight (coarse 16x8 UV sphere,
// shininess 128): the orderings and bounds the shading issue states.
#include "gl_fixture.hpp"
#include "golden.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <cstdlib>

namespace fdphong::testing {
namespace {

constexpr int kSize = 192;

class Shading : public ::testing::Test {
 protected:
  void SetUp() override {
    auto scene = io::builtinScene("sphere");
    ASSERT_TRUE(scene) << scene.error();
    material = scene->objects[0].material;
    auto m = Mesh::create(context(), scene->objects[0].mesh);
    ASSERT_TRUE(m) << m.error();
    mesh = std::make_unique<Mesh>(std::move(m).value());
    auto t = OffscreenTarget::create(context(), kSize, kSize);
    ASSERT_TRUE(t) << t.error();
    target = std::make_unique<OffscreenTarget>(std::move(t).value());
  }
  Image shade(Config c) {
    auto r = Renderer::create(context(), c);
    EXPECT_TRUE(r) << r.error();
    if (!r) return Image();
    r->setCamera(orbitCamera(20, 15, 3.2f, kSize, kSize));
    EXPECT_TRUE(r->setLights(testLights(2)));
    EXPECT_TRUE(r->setMaterial(material));
    Image image = render(*r, *mesh, *target);
    lastStats = r->stats();
    return image;
  }
  // Uniform subdivision with every patch at the level: these tests are about the evaluation
  // stage; the H-test has tests of its own (filter_test.cpp).
  static Config mode(ShadingMode m, int level = 1) {
    Config c;
    c.mode = m;
    c.level = level;
    c.hTest = false;
    return c;
  }
  Material material;
  Stats lastStats;
  std::unique_ptr<Mesh> mesh;
  std::unique_ptr<OffscreenTarget> target;
};

TEST_F(Shading, SubdivisionAtLevelOneIsGouraud) {
  Image gouraud = shade(mode(ShadingMode::Gouraud));
  for (auto pattern : {TessellationPattern::Native, TessellationPattern::Lattice}) {
    Config c = mode(ShadingMode::Subdivision, 1);
    c.pattern = pattern;
    Image sub = shade(c);
    // 1/255: both light the same three corners with the same function; only the interpolation
    // hardware path differs.
    EXPECT_LE(maxChannelDifference(gouraud, sub), 1) << patternName(pattern);
  }
}

TEST_F(Shading, ErrorFallsStrictlyWithLevelAndBeatsGouraud) {
  Image phong = shade(mode(ShadingMode::Phong));
  double gouraud = compareImages(phong, shade(mode(ShadingMode::Gouraud))).psnr;
  for (auto pattern : {TessellationPattern::Native, TessellationPattern::Lattice}) {
    double previous = 0;
    double at8 = 0;
    for (int level : {1, 2, 4, 8, 16}) {
      Config c = mode(ShadingMode::Subdivision, level);
      c.pattern = pattern;
      ImageComparison e = compareImages(phong, shade(c));
      std::printf("%s level %2d: PSNR %.2f dB (Gouraud %.2f)\n", patternName(pattern), level, e.psnr, gouraud);
      EXPECT_GT(e.psnr, previous) << patternName(pattern) << " level " << level;
      EXPECT_EQ(e.crackPixels, 0) << patternName(pattern) << " level " << level;
      previous = e.psnr;
      if (level == 8) at8 = e.psnr;
    }
    EXPECT_GE(at8, gouraud + 10.0) << patternName(pattern);
  }
}

TEST_F(Shading, ForwardDifferenceAgreesWithConventional) {
  for (int level : {2, 5, 8, 16}) {
    Config fd = mode(ShadingMode::Subdivision, level);
    Config conventional = fd;
    conventional.conventional = true;
    Image a = shade(fd), b = shade(conventional);
    // Compare where both cover (a silhouette pixel may flip with the last bit of a position).
    long compared = 0, over = 0, coverageFlips = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const std::uint8_t *p = a.at(x, y), *q = b.at(x, y);
        if ((p[3] != 0) != (q[3] != 0)) ++coverageFlips;
        if (p[3] == 0 || q[3] == 0) continue;
        ++compared;
        for (int ch = 0; ch < 3; ++ch)
          if (std::abs(int(p[ch]) - int(q[ch])) > 1) {
            ++over;
            break;
          }
      }
    EXPECT_GT(compared, 5000);
    EXPECT_EQ(over, 0) << "level " << level << ": pixels differing by more than 1/255";
    EXPECT_LE(coverageFlips, 4) << "level " << level;
  }
}

TEST_F(Shading, GoldenImagesOfEachMode) {
  // Thresholds: the goldens are llvmpipe images; the same llvmpipe is bit-exact. Another CPU
  // (SIMD width) or LLVM version rounds shader arithmetic differently by up to 2-3/255, and may
  // flip the coverage of pixels whose centres lie on an edge: at most 0.2% of pixels beyond 3/255.
  GoldenTolerance t{3, 0.002};  // exact on the recorded renderer; elsewhere hard limit 24 away from silhouettes
  EXPECT_TRUE(matchesGolden("shading-sphere-phong", shade(mode(ShadingMode::Phong)), t));
  EXPECT_TRUE(matchesGolden("shading-sphere-gouraud", shade(mode(ShadingMode::Gouraud)), t));
  EXPECT_TRUE(matchesGolden("shading-sphere-subdiv-native-4", shade(mode(ShadingMode::Subdivision, 4)), t));
  Config lattice = mode(ShadingMode::Subdivision, 4);
  lattice.pattern = TessellationPattern::Lattice;
  EXPECT_TRUE(matchesGolden("shading-sphere-subdiv-lattice-4", shade(lattice), t));
}

TEST_F(Shading, BackFacingPatchesOfASphereAreCulledOncePerPatch) {
  Image phong = shade(mode(ShadingMode::Phong));
  Image sub = shade(mode(ShadingMode::Subdivision, 4));
  ASSERT_TRUE(lastStats.patchCountsMeasured);
  EXPECT_EQ(lastStats.patches, mesh->triangleCount());
  EXPECT_GT(lastStats.patchesCulledBackFace, lastStats.patches * 45 / 100);
  EXPECT_EQ(lastStats.patchesCulledBackFace + lastStats.patchesCulledFrustum + lastStats.patchesWhole +
                lastStats.patchesSubdivided,
            lastStats.patches);
  EXPECT_EQ(lastStats.primitivesGenerated, 24 * lastStats.patchesSubdivided);  // level 4: 24 each
  EXPECT_EQ(compareImages(phong, sub).crackPixels, 0);
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
