// Config::lightPerPixel: a frame's own triangles lit per pixel, the reference that tells where a
// frame's edges fell (coverage) from its shading error. It must draw exactly the frame's triangles
// (the same primitives generated, the same pixels covered) with per-pixel Phong's colours (within
// rounding of Phong's image wherever both show the same surface), in every mode.
#include "drawing.hpp"
#include "gl_fixture.hpp"

#include <fdphong/metrics.hpp>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace fdphong::testing {
namespace {

// The largest channel difference over the pixels that `a`, `b` and their 8 neighbours all cover
// (away from any silhouette, where a moved edge shows another surface), and the pixels covered in
// exactly one of them.
struct Agreement {
  int interiorMax = 0;
  long coverageDiffers = 0;
};
Agreement agreement(const Image& a, const Image& b) {
  Agreement out;
  auto both = [&](int x, int y) { return a.at(x, y)[3] != 0 && b.at(x, y)[3] != 0; };
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      out.coverageDiffers += (a.at(x, y)[3] != 0) != (b.at(x, y)[3] != 0);
      if (x == 0 || y == 0 || x + 1 == a.width || y + 1 == a.height) continue;
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior = interior && both(x + dx, y + dy);
      if (!interior) continue;
      for (int c = 0; c < 3; ++c) out.interiorMax = std::max(out.interiorMax, std::abs(a.at(x, y)[c] - b.at(x, y)[c]));
    }
  return out;
}

TEST(LightPerPixel, DrawsTheFramesTrianglesWithPhongsShading) {
  auto target = OffscreenTarget::create(context(), 256, 256);
  ASSERT_TRUE(target);
  const std::pair<const char*, Config> modes[] = {
      {"gouraud", gouraudConfig()},          {"L1", subdivisionConfig(1)},
      {"L5", subdivisionConfig(5)},          {"L16", subdivisionConfig(16)},
      {"lattice L6", subdivisionConfig(6, TessellationPattern::Lattice)},
      {"conventional L8", conventionalConfig(8)}, {"adaptive e2", adaptiveConfig(2)},
      {"mixed", mixedConfig()},              {"quadratic", quadraticConfig()},
      {"auto", [] {
         Config c;
         c.mode = ShadingMode::Auto;
         return c;
       }()}};
  for (const char* name : {"blob:1", "jittered-torus:1", "sphere"}) {
    SCOPED_TRACE(name);
    auto mesh = builtinMesh(name);
    ASSERT_TRUE(mesh) << mesh.error();
    View view{orbitCamera(30, 20, 3.2f, 256, 256), testLights(8), Material{}};
    view.material.shininess = 64;
    const Frame phong = renderFrame(phongConfig(), view, *mesh, *target, {0, 0, 0});
    for (const auto& [what, config] : modes) {
      SCOPED_TRACE(what);
      Config perPixel = config;
      perPixel.lightPerPixel = true;
      const Frame frame = renderFrame(config, view, *mesh, *target, {0, 0, 0});
      const Frame lit = renderFrame(perPixel, view, *mesh, *target, {0, 0, 0});
      EXPECT_EQ(lit.stats.primitivesGenerated, frame.stats.primitivesGenerated);
      EXPECT_EQ(agreement(frame.image, lit.image).coverageDiffers, 0) << "the frame's own triangles";
      // Per-pixel lighting of an attribute affine over each base triangle, interpolated over other
      // triangles of the same plane: Phong's colours up to float rounding (one unit).
      const Agreement withPhong = agreement(phong.image, lit.image);
      EXPECT_LE(withPhong.interiorMax, 1) << "Phong's shading";
      // ... not the frame's: where the frame lights vertices a level apart or more, it is not.
      const int frameError = agreement(phong.image, frame.image).interiorMax;
      EXPECT_LE(withPhong.interiorMax, frameError);
      if (std::string(what) == "gouraud" || std::string(what) == "L1") {
        EXPECT_GT(frameError, 8);
      }
    }
  }
}

// Silhouette flips told by the frame's triangles: a pixel that shows another surface because an
// edge fell otherwise is a flip with the residual of the frame against its triangles lit per pixel;
// a frame whose every pixel is Phong's but one shaded wrong keeps that error at its full size.
TEST(LightPerPixel, FlipsAreWhereTheFramesTrianglesLitPerPixelAgreeWithIt) {
  auto target = OffscreenTarget::create(context(), 192, 192);
  ASSERT_TRUE(target);
  auto mesh = builtinMesh("blob:2");
  ASSERT_TRUE(mesh) << mesh.error();
  View view{orbitCamera(30, 20, 3.2f, 192, 192), testLights(8), Material{}};
  view.material.shininess = 64;
  const Frame phong = renderFrame(phongConfig(), view, *mesh, *target, {0, 0, 0});
  Config config = subdivisionConfig(16);
  const Frame frame = renderFrame(config, view, *mesh, *target, {0, 0, 0});
  config.lightPerPixel = true;
  const Frame lit = renderFrame(config, view, *mesh, *target, {0, 0, 0});
  const ImageComparison told = compareImages(phong.image, frame.image, lit.image);
  const ImageComparison byColour = compareImages(phong.image, frame.image);
  EXPECT_EQ(told.maxError, byColour.maxError);
  EXPECT_EQ(told.psnr, byColour.psnr);
  EXPECT_EQ(told.crackPixels, 0);
  // The frame against itself lit per pixel: all its pixels are flips or shading, none both.
  EXPECT_LE(told.maxShadingError, byColour.maxError);
  // A pixel where the frame is wrong and its triangles lit per pixel are Phong's: a shading error.
  Image wrong = frame.image;
  int wx = -1, wy = -1;
  for (int y = 96; y < 192 && wx < 0; ++y)
    for (int x = 96; x < 192 && wx < 0; ++x)
      if (phong.image.at(x, y)[3] && lit.image.at(x, y)[3] && phong.image.at(x, y)[0] < 100) wx = x, wy = y;
  ASSERT_GE(wx, 0);
  for (int c = 0; c < 3; ++c) wrong.at(wx, wy)[c] = std::uint8_t(phong.image.at(wx, wy)[c] + 150);
  EXPECT_GE(compareImages(phong.image, wrong, lit.image).maxShadingError, 149);
  // Where the lit triangles show another surface than Phong (a flip) and the frame agrees with them.
  Image flipped = frame.image, flippedLit = lit.image;
  for (int c = 0; c < 3; ++c) {
    flippedLit.at(wx, wy)[c] = std::uint8_t(phong.image.at(wx, wy)[c] + 150);
    flipped.at(wx, wy)[c] = std::uint8_t(phong.image.at(wx, wy)[c] + 148);
  }
  const ImageComparison f = compareImages(phong.image, flipped, flippedLit);
  EXPECT_EQ(f.silhouetteFlips, told.silhouetteFlips + 1);
  EXPECT_EQ(f.maxShadingError, std::max(told.maxShadingError, 2));
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
