// The level knob means what it says (docs/paper-mapping.md, "H-test and the diffuse term"): with
// every default on (native pattern, H-test, clusters), uniform subdivision's PSNR against per-pixel
// Phong rises strictly with the level 1, 2, 4, 8, 16 on the benchmark's scenes and on coarse closed
// meshes of the test's own; level 8 is at least 10 dB over Gouraud where a sharp highlight needs it;
// and the H-test stays within 1 dB of subdividing every patch while generating fewer triangles.
//
// 256x256, two point lights, shininess 128 (the setting at a smaller size). Where the path
// without the H-test is already above 60 dB (RMSE under 0.26/255: the images differ from Phong only
// by one unit of rounding here and there, measured max errors 1-4/255 on `dense`) a dB says nothing
// visible, so there the H-test must stay above 60 dB instead of within 1 dB.
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "scene_on_gpu.hpp"

#include <fdphong/metrics.hpp>

#include <cstdio>

namespace fdphong::testing {
namespace {

constexpr int kSize = 256;
constexpr double kInvisible = 60.0;  // dB: above it, differences are single-unit rounding

struct Case {
  std::string name;
  io::Scene scene;
  bool sharp;  // a coarse mesh whose highlights Gouraud misses (the +10 dB at level 8)
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* name : {"sphere", "spheres", "torus", "dense"}) {
    auto scene = io::builtinScene(name);
    EXPECT_TRUE(scene) << scene.error();
    if (scene) out.push_back({std::string("builtin:") + name, std::move(scene).value(), std::string(name) != "dense"});
  }
  // Coarse closed meshes the code was not tuned on.
  out.push_back({"uv sphere 10 x 5", singleObjectScene("uv", io::makeUvSphere(10, 5)), true});
  out.push_back({"torus 14 x 7", singleObjectScene("torus", io::makeTorus(14, 7)), true});
  out.push_back({"icosphere 1", singleObjectScene("ico", io::makeIcosphere(1)), true});
  return out;
}

struct Measured {
  double psnr;
  std::uint64_t primitives;
};

Measured measure(SceneOnGpu& s, const Config& c, const Image& reference, OffscreenTarget& target) {
  const Frame f = renderScene(s, c, target, lightsFor(s, 2));
  EXPECT_TRUE(f.status) << f.status.error();
  return {compareImages(reference, f.image).psnr, f.stats.primitivesGenerated};
}

TEST(QualityLevels, AHigherLevelGivesABetterPictureWithEveryDefaultOn) {
  auto target = OffscreenTarget::create(context(), kSize, kSize);
  ASSERT_TRUE(target);
  for (Case& k : cases()) {
    for (auto& o : k.scene.objects) o.material.shininess = 128;
    auto s = uploadScene(k.scene, kSize, kSize);
    ASSERT_TRUE(s) << k.name;
    const Image reference = renderScene(*s, phongConfig(), *target, lightsFor(*s, 2)).image;
    const double gouraud = measure(*s, gouraudConfig(), reference, *target).psnr;
    double previous = 0;
    std::string row = k.name + ": Gouraud " + std::to_string(gouraud);
    for (int level : {1, 2, 4, 8, 16}) {
      Config noHTest = subdivisionConfig(level);
      noHTest.hTest = false;
      const Measured with = measure(*s, subdivisionConfig(level), reference, *target);
      const Measured without = measure(*s, noHTest, reference, *target);
      char cell[96];
      std::snprintf(cell, sizeof cell, " | L%d %.2f dB / %llu tri (no H-test %.2f / %llu)", level, with.psnr,
                    static_cast<unsigned long long>(with.primitives), without.psnr,
                    static_cast<unsigned long long>(without.primitives));
      row += cell;
      EXPECT_GT(with.psnr, previous) << k.name << " L" << level << ": PSNR must rise with the level";
      previous = with.psnr;
      if (without.psnr < kInvisible) {
        EXPECT_GE(with.psnr, without.psnr - 1.0) << k.name << " L" << level << ": the H-test costs over 1 dB";
      } else {
        EXPECT_GE(with.psnr, kInvisible) << k.name << " L" << level
                                         << ": visible error where the path without it has none";
      }
      if (level > 1) {
        EXPECT_LT(with.primitives, without.primitives) << k.name << " L" << level << ": the H-test saves nothing";
      }
      if (level == 8 && k.sharp) {
        EXPECT_GE(with.psnr, gouraud + 10.0) << k.name << ": level 8 must be 10 dB over Gouraud";
      }
    }
    std::printf("%s\n", row.c_str());
  }
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
