// The paper's rivals as modes (docs/paper-mapping.md): mixed shading, Phong on the triangles that
// may hold a highlight and Gouraud elsewhere (reference [11]), and quadratic interpolation of six
// samples per triangle (references [8][9]).
//
// - Both beat Gouraud by at least 3 dB PSNR against per-pixel Phong on coarse closed meshes with
//   sharp highlights (the benchmark's scenes and meshes of the test's own), at shininess 64-256.
// - Mixed mode is exactly Phong where it shades per pixel and exactly Gouraud where it does not:
//   with a highlight threshold of 0 every triangle is Phong's, with no specular colour every one is
//   Gouraud's, and the images match those modes' (the same lighting function in the same stage).
// - Quadratic interpolation is continuous across shared edges: on close-ups where triangles are
//   about a hundred pixels wide, the largest step between two neighbouring pixels is within a unit
//   of per-pixel Phong's own (a form that disagreed along an edge steps there by 20-80/255).
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "scene_on_gpu.hpp"

#include <fdphong/metrics.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace fdphong::testing {
namespace {

constexpr int kSize = 256;

struct Case {
  std::string name;
  io::Scene scene;
};

std::vector<Case> coarseSharp() {
  std::vector<Case> out;
  for (const char* name : {"sphere", "spheres", "torus"}) {
    auto scene = io::builtinScene(name);
    EXPECT_TRUE(scene) << scene.error();
    if (scene) out.push_back({std::string("builtin:") + name, std::move(scene).value()});
  }
  out.push_back({"uv sphere 10 x 5", singleObjectScene("uv", io::makeUvSphere(10, 5))});
  out.push_back({"torus 14 x 7", singleObjectScene("torus", io::makeTorus(14, 7))});
  out.push_back({"icosphere 1", singleObjectScene("ico", io::makeIcosphere(1))});
  return out;
}

// The largest difference (any channel, 1/255) between two covered pixels side by side or one above
// the other: a discontinuity of the shading shows as a step this large somewhere along it.
int largestStep(const Image& im) {
  int most = 0;
  auto at = [&](int x, int y) { return &im.pixels[(std::size_t(y) * std::size_t(im.width) + std::size_t(x)) * 4]; };
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = at(x, y);
      if (p[3] == 0) continue;
      for (auto [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
        if (x + dx >= im.width || y + dy >= im.height) continue;
        const std::uint8_t* q = at(x + dx, y + dy);
        if (q[3] == 0) continue;
        for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(int(p[c]) - int(q[c])));
      }
    }
  return most;
}

TEST(Rivals, BothBeatGouraudOnCoarseSharpHighlights) {
  auto target = OffscreenTarget::create(context(), kSize, kSize);
  ASSERT_TRUE(target);
  for (Case& k : coarseSharp())
    for (float shininess : {64.0f, 128.0f, 256.0f}) {
      for (auto& o : k.scene.objects) o.material.shininess = shininess;
      auto s = uploadScene(k.scene, kSize, kSize);
      ASSERT_TRUE(s) << k.name;
      const std::vector<Light> lights = lightsFor(*s, 2);
      const Image reference = renderScene(*s, phongConfig(), *target, lights).image;
      auto psnr = [&](const Config& c) {
        const Frame f = renderScene(*s, c, *target, lights);
        EXPECT_TRUE(f.status) << f.status.error();
        return compareImages(reference, f.image).psnr;
      };
      const double gouraud = psnr(gouraudConfig()), mixed = psnr(mixedConfig()), quadratic = psnr(quadraticConfig());
      std::printf("%s shininess %g: Gouraud %.2f dB, mixed %.2f dB, quadratic %.2f dB\n", k.name.c_str(),
                  double(shininess), gouraud, mixed, quadratic);
      EXPECT_GE(mixed, gouraud + 3.0) << k.name << " shininess " << shininess;
      EXPECT_GE(quadratic, gouraud + 3.0) << k.name << " shininess " << shininess;
    }
}

class MixedMode : public OffscreenTest {
 protected:
  MixedMode() : OffscreenTest(kSize, kSize) {}
  void SetUp() override {
    OffscreenTest::SetUp();
    auto m = Mesh::create(context(), io::makeUvSphere(96, 48));  // 9 216 triangles, about 75 clusters
    ASSERT_TRUE(m) << m.error();
    sphere = std::make_unique<Mesh>(std::move(m).value());
    view.camera = orbitCamera(20, 15, 3.2f, kSize, kSize);
    view.lights = testLights(2);
    view.material.specular = {1, 1, 1};
    view.material.shininess = 96;
  }
  Frame render(const Config& c) const { return renderFrame(c, view, *sphere, *target, {0.1f, 0.1f, 0.12f}); }

  std::unique_ptr<Mesh> sphere;
  View view;
};

TEST_F(MixedMode, IsPhongWherePerPixelAndGouraudElsewhere) {
  for (bool clusters : {true, false}) {
    Config mixed = mixedConfig();
    mixed.clusters = clusters;
    const Frame normal = render(mixed);
    ASSERT_TRUE(normal.status) << normal.status.error();
    const std::uint64_t triangles = normal.stats.trianglesPerPixel + normal.stats.trianglesPerVertex;
    // Some triangles of the front half may hold a highlight, most cannot.
    EXPECT_GT(normal.stats.trianglesPerPixel, 0u) << "clusters " << clusters;
    EXPECT_GT(normal.stats.trianglesPerVertex, normal.stats.trianglesPerPixel) << "clusters " << clusters;
    EXPECT_LE(triangles, 9216u);
    if (clusters) {
      EXPECT_GT(normal.stats.clustersPlain, 0u);
      EXPECT_GT(normal.stats.clustersPatch, 0u);
    }
    if (!clusters) {
      EXPECT_EQ(normal.stats.clustersPlain + normal.stats.clustersPatch, 0u);
    }

    Config everywhere = mixed;
    everywhere.hTestThreshold = 0;  // every triangle may hold a highlight: all per pixel
    const Frame phongLike = render(everywhere);
    EXPECT_EQ(phongLike.stats.trianglesPerVertex, 0u);
    EXPECT_GT(phongLike.stats.trianglesPerPixel, 0u);
    const Frame phong = render(phongConfig());
    EXPECT_TRUE(sameImage(phongLike.image, phong.image))
        << pixelsOverTolerance(phongLike.image, phong.image, 0) << " pixels differ from Phong's";
    EXPECT_FALSE(sameImage(normal.image, phong.image));
  }
  View matte = view;
  matte.material.specular = {0, 0, 0};  // no highlight anywhere: every triangle is Gouraud's
  for (bool clusters : {true, false}) {
    Config mixed = mixedConfig();
    mixed.clusters = clusters;
    const Frame f = renderFrame(mixed, matte, *sphere, *target, {0.1f, 0.1f, 0.12f});
    const Frame gouraud = renderFrame(gouraudConfig(), matte, *sphere, *target, {0.1f, 0.1f, 0.12f});
    EXPECT_EQ(f.stats.trianglesPerPixel, 0u);
    EXPECT_TRUE(sameImage(f.image, gouraud.image))
        << pixelsOverTolerance(f.image, gouraud.image, 0) << " pixels differ from Gouraud's";
  }
  EXPECT_EQ(context().debugErrorCount(), 0);
}

TEST_F(MixedMode, QuadraticIsContinuousAcrossEdges) {
  // Close up on a coarse sphere: a few triangles of about a hundred pixels fill the view (no
  // silhouette), so that inside a triangle neighbouring pixels differ by the shading's slope, a
  // unit or two, and a disagreement along an edge stands out as a step.
  auto coarse = Mesh::create(context(), io::makeUvSphere(12, 6));
  ASSERT_TRUE(coarse) << coarse.error();
  view.material.shininess = 16;
  for (float azimuth : {0.0f, 20.0f, 40.0f, 60.0f}) {
    view.camera = orbitCamera(azimuth, 20, 1.6f, kSize, kSize);
    auto draw = [&](const Config& c) { return renderFrame(c, view, *coarse, *target, {0.1f, 0.1f, 0.12f}).image; };
    const Image phongImage = draw(phongConfig());
    ASSERT_EQ(coveredPixels(phongImage), long(kSize) * kSize) << "the close-up must show no background";
    const int phong = largestStep(phongImage), gouraud = largestStep(draw(gouraudConfig()));
    const int quadratic = largestStep(draw(quadraticConfig())), mixed = largestStep(draw(mixedConfig()));
    std::printf("azimuth %g: largest step Phong %d, Gouraud %d, quadratic %d, mixed %d (1/255)\n", double(azimuth),
                phong, gouraud, quadratic, mixed);
    // Measured: quadratic 4-5 against Phong's 4-5 (the highlight's slope); midpoints that depend
    // on which triangle samples them (a normal of 0.8 na + nb) step by 21-80 along the edges.
    // Mixed mode is printed only: its seams are as small as the H-test's threshold allows (the
    // Gouraud side has no specular term above it), plus Gouraud's diffuse error along the edge.
    EXPECT_LE(quadratic, phong + 1) << "azimuth " << azimuth << ": quadratic shading steps along an edge";
  }
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
