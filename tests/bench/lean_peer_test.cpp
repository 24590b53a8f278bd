// The bench's lean peers (tools/bench/lean_peer.*) against fdphong's Phong and Gouraud modes with
// what the sweep's point lights do not exercise: every light kind the generator knows
// (directional, point, point with attenuation, constant-only attenuation, spot, attenuated spot),
// a two-sided textured object seen from both sides. EGL only: the peers load GL through libepoxy.
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "lean_peer.hpp"
#include "scene_view.hpp"

#include <fdphong/metrics.hpp>

#include <gtest/gtest.h>

namespace fdphong {
namespace {

constexpr int kWidth = 320, kHeight = 180;
const Vec3 kBackground{0.1f, 0.1f, 0.12f};

std::vector<Light> mixedLights() {
  std::vector<Light> lights(6);
  lights[0].type = LightType::Directional;
  lights[0].direction = {-0.3f, -1.0f, -0.2f};
  lights[0].colour = {0.9f, 0.9f, 0.8f};
  lights[0].intensity = 0.4f;
  lights[1].position = {2, 3, 3};  // point, no attenuation
  lights[1].intensity = 0.5f;
  lights[2].position = {-2, 2, 2};
  lights[2].colour = {0.6f, 0.8f, 1.0f};
  lights[2].intensity = 1.5f;
  lights[2].linearAttenuation = 0.1f;
  lights[2].quadraticAttenuation = 0.05f;
  lights[3].type = LightType::Spot;
  lights[3].position = {0, 4, 1};
  lights[3].direction = {0, -1, -0.2f};
  lights[3].spotInnerDegrees = 15;
  lights[3].spotOuterDegrees = 25;
  lights[3].intensity = 0.8f;
  lights[4].type = LightType::Spot;  // from below the floor, lighting its back face
  lights[4].position = {0.5f, -3, 0.5f};
  lights[4].direction = {0, 1, 0};
  lights[4].colour = {1.0f, 0.5f, 0.3f};
  lights[4].spotInnerDegrees = 20;
  lights[4].spotOuterDegrees = 35;
  lights[4].constantAttenuation = 0.5f;
  lights[4].linearAttenuation = 0.2f;
  lights[4].quadraticAttenuation = 0.02f;
  lights[4].intensity = 1.2f;
  lights[5].position = {3, 1, -2};  // constant attenuation only: folded into the colour
  lights[5].constantAttenuation = 2.0f;
  lights[5].intensity = 1.6f;
  return lights;
}

class LeanPeerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (testing::gl().backend != HeadlessBackend::Egl) GTEST_SKIP() << "the lean peers need EGL (libepoxy)";
    Result<io::Scene> loaded = io::loadScene("builtin:spheres");
    ASSERT_TRUE(loaded) << loaded.error();
    scene_ = std::move(loaded).value();
    Result<tools::GpuScene> gpu = tools::upload(testing::context(), scene_);
    ASSERT_TRUE(gpu) << gpu.error();
    gpu_ = std::move(gpu).value();
    Result<Texture> texture = Texture::create(testing::context(), testing::checkerTexture(16, 16, 4));
    ASSERT_TRUE(texture) << texture.error();
    texture_.emplace(std::move(texture).value());
    ASSERT_EQ(scene_.objects[0].name, "floor");  // open: its back face shows from below
    gpu_.materials[0].twoSided = true;
    gpu_.materials[0].baseColourTexture = texture_->id();
    Result<OffscreenTarget> target = OffscreenTarget::create(testing::context(), kWidth, kHeight);
    ASSERT_TRUE(target) << target.error();
    target_.emplace(std::move(target).value());
    Result<std::unique_ptr<bench::LeanPeer>> peer = bench::LeanPeer::create();
    ASSERT_TRUE(peer) << peer.error();
    peer_ = std::move(peer).value();
  }

  Camera camera(float elevation) const { return tools::orbitCamera(scene_, 30, elevation, 0, kWidth, kHeight); }

  Image library(ShadingMode mode, const Camera& camera, const std::vector<Light>& lights) {
    Config config;
    config.mode = mode;
    Result<Renderer> renderer = Renderer::create(testing::context(), config);
    EXPECT_TRUE(renderer) << renderer.error();
    if (!renderer) return {};
    renderer->setCamera(camera);
    EXPECT_TRUE(renderer->setLights(lights));
    target_->clear(kBackground, 0.0f);
    Stats stats;
    Status s = tools::drawScene(testing::context(), *renderer, gpu_, &stats);
    EXPECT_TRUE(s) << s.error();
    return target_->read();
  }

  Image lean(bool perPixel, const Camera& camera, const std::vector<Light>& lights, Stats& stats) {
    target_->clear(kBackground, 0.0f);
    Status s = peer_->draw(gpu_, camera, lights, 0, perPixel, stats);
    EXPECT_TRUE(s) << s.error();
    return target_->read();
  }

  io::Scene scene_;
  tools::GpuScene gpu_;
  std::optional<Texture> texture_;
  std::optional<OffscreenTarget> target_;
  std::unique_ptr<bench::LeanPeer> peer_;
};

// The same lighting formula, light packing and vertex placement in independent code: the images
// differ by float rounding only, at most one 8-bit step per channel (alpha included, so coverage is
// identical) and in few pixels. Above from the side the lights shine on, below from the back of the
// two-sided floor (lit by the spot below it only after the flip towards the eye).
TEST_F(LeanPeerTest, MatchesTheLibraryWithEveryLightKindTextureAndTwoSidedMaterial) {
  const std::vector<Light> lights = mixedLights();
  for (float elevation : {30.0f, -25.0f})
    for (bool perPixel : {true, false}) {
      SCOPED_TRACE((perPixel ? "phong, elevation " : "gouraud, elevation ") + std::to_string(elevation));
      Camera c = camera(elevation);
      Image reference = library(perPixel ? ShadingMode::Phong : ShadingMode::Gouraud, c, lights);
      Stats stats;
      Image image = lean(perPixel, c, lights, stats);
      ImageComparison e = compareImages(reference, image);
      EXPECT_GT(e.coveredPixels, kWidth * kHeight / 8);  // the scene covers 17-25% of the frame
      EXPECT_LE(maxChannelDifference(reference, image), 1);
      EXPECT_LE(pixelsOverTolerance(reference, image, 0), e.coveredPixels / 100);
      EXPECT_EQ(stats.drawCalls, gpu_.meshes.size());
      EXPECT_EQ(stats.patches, gpu_.triangles);
      EXPECT_GT(stats.primitivesGenerated, 0u);
    }
}

// The comparison above would not notice a light the peer drops unless every light shows: each
// one, removed from the library's render, changes some pixel by more than 8/255 in one of the views.
TEST_F(LeanPeerTest, EveryLightOfTheMixedSetShows) {
  const std::vector<Light> lights = mixedLights();
  for (std::size_t i = 0; i < lights.size(); ++i) {
    std::vector<Light> without = lights;
    without.erase(without.begin() + long(i));
    int largest = 0;
    for (float elevation : {30.0f, -25.0f}) {
      Camera c = camera(elevation);
      largest = std::max(largest, maxChannelDifference(library(ShadingMode::Phong, c, lights),
                                                       library(ShadingMode::Phong, c, without)));
    }
    EXPECT_GT(largest, 8) << "light " << i;
  }
}

// The light set is compile-time: the count of each kind is a constant of the generated source.
TEST(LeanShaders, TheLightSetIsCompiledIn) {
  bench::lean::LightSet set = bench::lean::packLights(mixedLights(), Mat4::identity());
  // directional, point (the constant-only one included), attenuated point, spot, attenuated spot
  const int expected[bench::lean::kLightKinds] = {1, 2, 1, 1, 1};
  for (int k = 0; k < bench::lean::kLightKinds; ++k) EXPECT_EQ(set.groups[std::size_t(k)].count, expected[k]) << k;
  bench::lean::Sources s = bench::lean::generateSources(set, {true, false, false});
  EXPECT_NE(s.fragment.find("const int N_POINT = 2;"), std::string::npos) << s.fragment;
  EXPECT_NE(s.fragment.find("const int N_SPOT_ATTENUATED = 1;"), std::string::npos);
  EXPECT_EQ(s.vertex.find("uPoint"), std::string::npos);  // per-pixel: no lighting in the vertex stage
  bench::lean::Sources g = bench::lean::generateSources(set, {false, false, false});
  EXPECT_NE(g.vertex.find("const int N_DIRECTIONAL = 1;"), std::string::npos);
  EXPECT_NE(g.fragment.find("vColour"), std::string::npos);  // untextured: one interpolated colour
  // constant-only attenuation 2 folds into the colour: intensity 1.6 / 2
  EXPECT_FLOAT_EQ(set.groups[std::size_t(bench::lean::LightKind::Point)].colour[3], 0.8f);
}

}  // namespace
}  // namespace fdphong

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
