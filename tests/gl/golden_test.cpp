// Golden images of every mode on builtin scenes, a curved textured sphere with a sharp highlight
// and a real glTF, on each headless backend.
//
// Thresholds (golden.hpp): on the renderer recorded in tests/golden/RENDERER the comparison is
// exact (the same Mesa build renders the goldens bit for bit: max difference 0 on all of them, both
// backends). On another renderer - another CPU (llvmpipe picks 4/8/16-wide SIMD at run time) or
// LLVM version rounds shader arithmetic differently by up to 2-3/255 and can flip the coverage of
// pixels whose centres lie on an edge - a pixel matches within 3/255 per channel, at most 0.3% of
// pixels may exceed that, and none away from a silhouette by more than 24/255 (piglit's
// per-channel tolerance, Filament's failing-pixel budget).
//
// Back-face culling cannot show in an image of a closed mesh (the depth test hides back faces
// either way), so it is checked by the patch statistics instead (CullingShowsInStatistics).
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "golden.hpp"
#include "scene_on_gpu.hpp"

#include <fdphong/metrics.hpp>

#include <cmath>
#include <fstream>

namespace fdphong::testing {
namespace {

constexpr int kWidth = 160, kHeight = 120;
const GoldenTolerance kTolerance{3, 0.003, 24};
const char* const kTexturedSphere = "procedural:textured-sphere";

io::Scene texturedSphere() {
  io::Scene scene;
  io::SceneObject o;
  o.name = "textured sphere";
  o.mesh = io::makeUvSphere(16, 8);
  o.material.diffuse = {0.9f, 0.9f, 0.9f};
  o.material.specular = {1, 1, 1};
  o.material.shininess = 128;
  o.textureIndex = 0;
  scene.objects.push_back(o);
  scene.textures.push_back(checkerTexture(64, 32, 8));
  scene.computeBounds();
  return scene;
}

std::unique_ptr<SceneOnGpu> load(const std::string& source) {
  if (source == kTexturedSphere) return uploadScene(texturedSphere(), kWidth, kHeight);
  return loadSceneOnGpu(source, kWidth, kHeight);
}

Frame renderScene(SceneOnGpu& s, const Config& config, OffscreenTarget& target) {
  return renderScene(s, config, target, lightsFor(s));
}

// Every patch at `level`, back-face culling only (no H-test, no clipping).
Config unfiltered(int level) {
  Config c = subdivisionConfig(level);
  c.hTest = false;
  c.clip = false;
  return c;
}

// Mixed mode deciding every triangle in its geometry stage. (With the cluster tier, clusters of
// triangles this small on screen are shaded per pixel whole: Phong's image at this size.)
Config mixedPerTriangle() {
  Config c = mixedConfig();
  c.clusters = false;
  return c;
}

std::vector<NamedConfig> modes() {
  return {{"phong", phongConfig()},
          {"gouraud", gouraudConfig()},
          {"subdiv-4-unfiltered", unfiltered(4)},
          {"subdiv-4-filtered", subdivisionConfig(4)},  // H-test, culling, clipping
          {"subdiv-4-lattice", subdivisionConfig(4, TessellationPattern::Lattice)},
          {"subdiv-adaptive-2", adaptiveConfig(2)},
          {"subdiv-4-conventional", conventionalConfig(4)},
          {"mixed-per-triangle", mixedPerTriangle()},
          {"quadratic", quadraticConfig()}};
}

class Golden : public ::testing::TestWithParam<std::string> {};

std::string goldenName(const std::string& source) {
  if (source == kTexturedSphere) return "textured-sphere";
  return source.rfind("builtin:", 0) == 0 ? source.substr(8) : "boxtextured";
}

TEST_P(Golden, EveryMode) {
  std::string source = GetParam();
  std::string name = goldenName(source);
  if (source.find('/') != std::string::npos) {
    std::ifstream probe(source);
    ASSERT_TRUE(probe.good()) << source << " is missing: install Debian's assimp-testmodels (./scripts/deps does)";
  }
  auto scene = load(source);
  ASSERT_TRUE(scene);
  auto target = OffscreenTarget::create(context(), kWidth, kHeight);
  ASSERT_TRUE(target);
  std::vector<Image> images;
  for (const NamedConfig& m : modes()) {
    images.push_back(renderScene(*scene, m.config, *target).image);
    EXPECT_TRUE(matchesGolden(name + "-" + m.name, images.back(), kTolerance)) << source << " " << m.name;
  }
  // The goldens tell the modes apart: no two modes of one scene render the same image, so a golden
  // swapped for another mode's (or a mode that silently renders as another) fails.
  const std::vector<NamedConfig> all = modes();
  // One pair is exempt: forward differences and the conventional TES at the same level compute
  // the same vertices up to float rounding (within 1/255, shading_test.cpp), and on some scenes
  // (builtin:spheres) the rounding happens to agree in every pixel.
  // And on BoxTextured every visible face may hold a highlight (flat faces under point lights), so
  // mixed mode shades all of them per pixel: Phong's image, as it must be (rivals_test.cpp checks
  // mixed against Phong and Gouraud exactly).
  auto exempt = [&](std::size_t a, std::size_t b) {
    return (all[a].name == "subdiv-4-unfiltered" && all[b].name == "subdiv-4-conventional") ||
           (name == "boxtextured" && all[a].name == "phong" && all[b].name == "mixed-per-triangle");
  };
  for (std::size_t a = 0; a < images.size(); ++a)
    for (std::size_t b = a + 1; b < images.size(); ++b) {
      if (exempt(a, b)) continue;
      EXPECT_GT(pixelsOverTolerance(images[a], images[b], 0), 0)
          << name << ": " << all[a].name << " and " << all[b].name << " render identical images";
    }
  EXPECT_EQ(context().debugErrorCount(), 0);
}

// Back-face culling per patch: a closed mesh's image is the same with and without it (the depth
// test hides back faces), so the statistics must show it: patches culled as back faces, fewer
// primitives generated, and the same image.
TEST_P(Golden, CullingShowsInStatistics) {
  std::string source = GetParam();
  if (source.find('/') != std::string::npos && !std::ifstream(source).good()) GTEST_FAIL() << source << " is missing";
  auto scene = load(source);
  ASSERT_TRUE(scene);
  auto target = OffscreenTarget::create(context(), kWidth, kHeight);
  ASSERT_TRUE(target);
  Config c = unfiltered(4);
  const Frame culledFrame = renderScene(*scene, c, *target);
  c.cullBackFaces = false;
  const Frame unculledFrame = renderScene(*scene, c, *target);
  const Stats& culled = culledFrame.stats;
  const Stats& unculled = unculledFrame.stats;
  ASSERT_TRUE(culled.patchCountsMeasured && unculled.patchCountsMeasured);
  EXPECT_GT(culled.patchesCulledBackFace, culled.patches / 5) << "a closed mesh shows at least a fifth of its back";
  EXPECT_EQ(unculled.patchesCulledBackFace, 0u);
  EXPECT_LT(culled.primitivesGenerated, unculled.primitivesGenerated);
  EXPECT_EQ(culled.primitivesGenerated, (culled.patches - culled.patchesCulledBackFace) * 24)
      << "level 4, native pattern: 24 primitives per patch that is drawn";
  EXPECT_EQ(pixelsOverTolerance(culledFrame.image, unculledFrame.image, 0), 0)
      << "culling changed a closed mesh's image";
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden,
                         ::testing::Values("builtin:sphere", "builtin:spheres", "builtin:torus", kTexturedSphere,
                                           "/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string n = goldenName(param.param);
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
