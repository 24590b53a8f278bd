// No-context tests of the core: shader assembly and log mapping, metrics, math.
#include "gl/program.hpp"
#include "shading/frame_block.hpp"
#include "shading/program_cache.hpp"

#include <fdphong/math.hpp>
#include <fdphong/metrics.hpp>

#include <gtest/gtest.h>

namespace fdphong {
namespace {

gl::ProgramDescription one(const std::string& path) {
  gl::ProgramDescription d;
  d.name = "test";
  d.stages = {{GL_FRAGMENT_SHADER, path}};
  d.defines = {"FDPHONG_X 3"};
  return d;
}

TEST(ShaderAssembly, VersionDefinesAndLineDirectives) {
  gl::ShaderSources s;
  s.addFile("a.frag", "// a\n#include \"inc/b.glsl\"\nvoid main() {}\n");
  s.addFile("inc/b.glsl", "float b() { return 1.0; }\n#include \"c.glsl\"\n");
  s.addFile("inc/c.glsl", "#include \"../inc/b.glsl\"\nfloat c() { return 2.0; }\n");
  auto d = one("a.frag");
  auto out = gl::assembleStage(s, d, d.stages[0]);
  ASSERT_TRUE(out) << out.error();
  EXPECT_EQ(out->text.rfind("#version 400 core\n#define FDPHONG_X 3\n#line 1 0\n", 0), 0u) << out->text;
  ASSERT_EQ(out->files.size(), 3u);
  EXPECT_EQ(out->files[1], "inc/b.glsl");
  EXPECT_EQ(out->files[2], "inc/c.glsl");
  // b is included once although c includes it again; after each include the parent's line resumes.
  EXPECT_NE(out->text.find("#line 3 0\nvoid main"), std::string::npos) << out->text;
  EXPECT_EQ(out->text.find("float b()"), out->text.rfind("float b()"));
}

TEST(ShaderAssembly, RefusesVersionLinesAndCycles) {
  gl::ShaderSources s;
  s.addFile("v.frag", "#version 330\nvoid main() {}\n");
  auto d = one("v.frag");
  auto out = gl::assembleStage(s, d, d.stages[0]);
  ASSERT_FALSE(out);
  EXPECT_NE(out.error().find("shaders/v.frag:1"), std::string::npos) << out.error();
  s.addFile("bad.frag", "#include nothing\n");
  d = one("bad.frag");
  out = gl::assembleStage(s, d, d.stages[0]);
  ASSERT_FALSE(out);
  EXPECT_NE(out.error().find("malformed #include"), std::string::npos);
}

TEST(ShaderAssembly, EmbeddedShadersAreAllThere) {
  gl::ShaderSources s;
  for (const char* f : {"phong.vert", "phong.frag", "gouraud.vert", "colour.frag", "subdivision.vert",
                        "subdivision.tesc", "subdivision.tese", "conventional.vert", "conventional.tesc",
                        "conventional.tese", "include/lighting.glsl", "include/frame.glsl"})
    EXPECT_TRUE(s.read(f)) << f;
  EXPECT_FALSE(s.read("nope.glsl"));
}

TEST(ShaderLog, MesaAndNvidiaFormatsMapToFiles) {
  std::vector<std::string> files = {"phong.frag", "include/lighting.glsl"};
  EXPECT_EQ(gl::mapLog("0:12(5): error: `x' undeclared", files), "shaders/phong.frag:12:5: error: `x' undeclared");
  EXPECT_EQ(gl::mapLog("1:3(1): warning: w\n0:7(2): error: e", files),
            "shaders/include/lighting.glsl:3:1: warning: w\nshaders/phong.frag:7:2: error: e");
  EXPECT_EQ(gl::mapLog("1(40) : error C1008: undefined", files),
            "shaders/include/lighting.glsl:40 : error C1008: undefined");
  EXPECT_EQ(gl::mapLog("ERROR: 0:9: 'x' : undeclared", files), "ERROR: shaders/phong.frag:9: 'x' : undeclared");
  EXPECT_EQ(gl::mapLog("7:1(1): error: unknown source", files), "7:1(1): error: unknown source");
}

Image solid(int w, int h, std::uint8_t v, std::uint8_t a = 255) {
  Image i(w, h);
  for (std::size_t k = 0; k < i.pixels.size(); k += 4)
    i.pixels[k] = i.pixels[k + 1] = i.pixels[k + 2] = v, i.pixels[k + 3] = a;
  return i;
}

// Pixel (x, y) of `image` grey `v` (its alpha as it was).
void paint(Image& image, int x, int y, int v) {
  for (int c = 0; c < 3; ++c) image.at(x, y)[c] = std::uint8_t(v);
}

TEST(Metrics, IdenticalImagesGive999) {
  Image a = solid(8, 8, 100);
  ImageComparison c = compareImages(a, a);
  EXPECT_EQ(c.psnr, 999.0);
  EXPECT_EQ(c.rmse, 0.0);
  EXPECT_EQ(c.coveredPixels, 64);
}

TEST(Metrics, PsnrRmseAndCountsOverCoveredPixelsOnly) {
  Image ref = solid(10, 10, 100);
  for (int x = 0; x < 10; ++x) ref.at(x, 0)[3] = 0;  // first row is background
  Image test = ref;
  test.at(5, 5)[0] = 110;  // one channel off by 10
  test.at(6, 6)[1] = 103;  // one off by 3
  test.at(3, 0)[0] = 0;  // background: ignored
  ImageComparison c = compareImages(ref, test);
  EXPECT_EQ(c.coveredPixels, 90);
  EXPECT_EQ(c.maxError, 10);
  EXPECT_EQ(c.pixelsOver2, 2);
  EXPECT_EQ(c.pixelsOver8, 1);
  double mse = (100.0 + 9.0) / (3 * 90);
  EXPECT_NEAR(c.rmse, std::sqrt(mse), 1e-12);
  EXPECT_NEAR(c.psnr, 10 * std::log10(255.0 * 255.0 / mse), 1e-9);
}

TEST(Metrics, ShadingRmseLeavesOutPixelsCoveredInOneImageOnly) {
  Image ref = solid(10, 10, 100);
  Image test = ref;
  test.at(2, 2)[1] = 104;  // shading: off by 4 in one channel
  test.at(7, 7)[3] = 0;  // silhouette moved: background in the test
  test.at(7, 7)[0] = test.at(7, 7)[1] = 0;  // (its colour counts in rmse, not in shadingRmse)
  ref.at(0, 9)[3] = 0;  // and covered in the test only
  ImageComparison c = compareImages(ref, test);
  EXPECT_EQ(c.coveredPixels, 99);
  EXPECT_EQ(c.coverageDifferences, 2);
  EXPECT_NEAR(c.shadingRmse, std::sqrt(16.0 / (3 * 98)), 1e-12);
  EXPECT_GT(c.rmse, c.shadingRmse);
  EXPECT_EQ(c.maxError, 100);
}

TEST(Metrics, P99IsThePercentileOfThePixelsLargestChannelError) {
  Image ref = solid(10, 10, 100);  // 100 covered pixels
  Image test = ref;
  test.at(0, 0)[0] = 150;  // the largest error: 1 pixel in 100, within the top percent
  test.at(1, 0)[2] = 110;  // the second largest: the 99th percentile
  test.at(2, 0)[1] = 105;
  ImageComparison c = compareImages(ref, test);
  EXPECT_EQ(c.maxError, 50);
  EXPECT_EQ(c.p99Error, 10);
  EXPECT_EQ(compareImages(ref, ref).p99Error, 0);
}

TEST(Metrics, CracksAreHolesNotSilhouettes) {
  Image ref = solid(12, 12, 200);
  for (int y = 0; y < 12; ++y) ref.at(0, y)[3] = 0;
  Image test = ref;
  test.at(1, 5)[3] = 0;  // next to the reference's own border: silhouette, not a crack
  test.at(6, 6)[3] = 0;  // interior hole: a crack
  test.at(7, 6)[3] = 0;
  EXPECT_EQ(crackPixels(ref, test), 2);
}

// A silhouette flip is a pixel that took the colour from across an edge of the reference; a shading
// error, however large, that no neighbour explains, and an error in a smooth gradient, are not.
TEST(Metrics, SilhouetteFlipsAreToldFromShadingErrors) {
  // Left half: an object of 200 (covered), right half background; a second object of 60 below.
  Image ref = solid(16, 16, 200);
  for (int y = 0; y < 16; ++y)
    for (int x = 8; x < 16; ++x) ref.at(x, y)[3] = 0, paint(ref, x, y, 0);
  for (int y = 12; y < 16; ++y)
    for (int x = 0; x < 8; ++x) paint(ref, x, y, 60);
  Image test = ref;
  test.at(7, 3)[3] = 0;  // the silhouette moved left by a pixel: background where the object was
  paint(test, 7, 3, 0);
  paint(test, 4, 11, 61);  // the object boundary moved up: 60's colour, within 2
  paint(test, 3, 5, 140);  // a shading error of 60 in the object's interior
  ImageComparison c = compareImages(ref, test);
  EXPECT_EQ(c.silhouetteFlips, 2);
  EXPECT_EQ(c.maxError, 200);  // every pixel counts in maxError
  EXPECT_EQ(c.maxShadingError, 60);  // the flips do not count in maxShadingError
  EXPECT_EQ(c.crackPixels, 0);

  // A steep but smooth gradient (12 per pixel): a pixel one step off has its neighbour's colour,
  // but the reference steps alike on both sides of it, so that is a shading error, not a flip.
  Image ramp(16, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 16; ++x) {
      std::uint8_t* p = ramp.at(x, y);
      p[0] = p[1] = p[2] = std::uint8_t(20 + 12 * x);
      p[3] = 255;
    }
  Image shifted = ramp;
  for (int k = 0; k < 3; ++k) shifted.at(6, 2)[k] = ramp.at(7, 2)[k];
  ImageComparison g = compareImages(ramp, shifted);
  EXPECT_EQ(g.silhouetteFlips, 0);
  EXPECT_EQ(g.maxShadingError, 12);
}

// What a flip leaves: its residual, the test's difference from the colour across the step, counts
// in maxShadingError; a feature of the reference one pixel wide that the test misses is a flip; a
// colour no neighbour has is a shading error at its full size.
TEST(Metrics, FlipsCountTheirResidualAndOnePixelFeatures) {
  // Object A (100) left, object B (200) right of x = 8; a dark dot of 20 inside B at (12, 4).
  Image ref = solid(16, 8, 200);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) paint(ref, x, y, 100);
  paint(ref, 12, 4, 20);
  Image test = ref;
  paint(test, 7, 2, 190);  // the edge moved left, B shaded 10 darker
  paint(test, 12, 4, 200);  // the dot missed: B's colour
  paint(test, 3, 5, 255);  // a sparkle in A that no neighbour has
  ImageComparison c = compareImages(ref, test);
  EXPECT_EQ(c.silhouetteFlips, 2);
  EXPECT_EQ(c.maxError, 180);
  EXPECT_EQ(c.maxShadingError, 155);  // the sparkle; the moved edge's residual is 10, the dot's 0
  paint(test, 3, 5, 100);
  c = compareImages(ref, test);
  EXPECT_EQ(c.silhouetteFlips, 2);
  EXPECT_EQ(c.maxShadingError, 10);
  // A residual not under half the pixel's own error is a shading error: 150 at (7, 2) is 50 from A
  // and 50 from B.
  paint(test, 7, 2, 150);
  c = compareImages(ref, test);
  EXPECT_EQ(c.silhouetteFlips, 1);
  EXPECT_EQ(c.maxShadingError, 50);
}

// A feature one pixel wide whose end moved: the test carries the reference's line one pixel further
// along it (the line's own shading steep along it, so no colour-step rule sees a moved edge). That is
// a flip; a line of the test's own that the reference has nowhere near is a shading error.
TEST(Metrics, AOnePixelLineEndingAPixelFurtherIsAFlip) {
  // White (255) with a line one pixel high at y = 4 from x = 8 on, darkening by 24 a pixel.
  Image ref = solid(20, 9, 255);
  for (int x = 8; x < 20; ++x)
    paint(ref, x, 4, 228 - 24 * (x - 8) / 2);
  Image test = ref;
  paint(test, 7, 4, 226);  // the line begins a pixel earlier
  ImageComparison c = compareImages(ref, test);
  EXPECT_EQ(c.silhouetteFlips, 1);
  EXPECT_EQ(c.maxShadingError, 0);  // 226 is the line's 228 less its own step of 12 along it
  // The same colour on a line the reference does not have: a shading error at its full size.
  Image other = ref;
  paint(other, 3, 2, 226);
  c = compareImages(ref, other);
  EXPECT_EQ(c.silhouetteFlips, 0);
  EXPECT_EQ(c.maxShadingError, 29);
}

// Two edges that nearly coincide (a wall standing on a ledge's edge): the strip of a third surface
// between them is narrower than a pixel, and one image's sample at the step sees it where the other's
// sees a side. That is a flip, either way round; the residual is the side's error there. A third
// colour where the images disagree next to it, or away from any step, is a shading error.
TEST(Metrics, AStripNarrowerThanAPixelBetweenTwoSurfacesIsAFlip) {
  // Surface A (105) left of x = 8, surface B (42) from x = 8 on.
  Image ref = solid(16, 8, 42);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) paint(ref, x, y, 105);
  paint(ref, 7, 3, 104);  // A shaded a unit darker at the step
  Image test = ref;
  paint(test, 7, 3, 255);  // the white strip behind the step seen
  ImageComparison c = compareImages(ref, test);
  EXPECT_EQ(c.silhouetteFlips, 1);
  EXPECT_EQ(c.maxError, 151);
  EXPECT_EQ(c.maxShadingError, 1);  // A's 105 in the test beside it against the reference's 104
  // The mirror: the reference sees the strip, the test A's colour.
  c = compareImages(test, ref);
  EXPECT_EQ(c.silhouetteFlips, 1);
  EXPECT_EQ(c.maxShadingError, 1);
  // Where the images disagree beside it by more than a quarter of its jump, it is shading.
  Image shaded = test;
  paint(shaded, 8, 3, 90);
  for (auto [x, y] : {std::pair{6, 3}, std::pair{7, 2}, std::pair{7, 4}, std::pair{6, 2}, std::pair{6, 4}})
    paint(shaded, x, y, 150);
  c = compareImages(ref, shaded);
  EXPECT_EQ(c.maxShadingError, 151);
  // Away from a step (inside A), a white dot is a shading error at its full size.
  Image dot = ref;
  paint(dot, 3, 3, 255);
  c = compareImages(ref, dot);
  EXPECT_EQ(c.silhouetteFlips, 0);
  EXPECT_EQ(c.maxShadingError, 150);
}

TEST(Math, InverseAndProjection) {
  Mat4 m = translation({1, 2, 3}) * scaling({2, 4, 8});
  Mat4 i = inverse(m) * m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(i(r, c), r == c ? 1.0f : 0.0f, 1e-6f);
  Mat4 p = perspective(1.0f, 1.0f, 1.0f, 10.0f);
  Vec4 nearPoint = p * Vec4{0, 0, -1, 1}, farPoint = p * Vec4{0, 0, -10, 1};
  EXPECT_NEAR(nearPoint.z / nearPoint.w, -1.0f, 1e-6f);
  EXPECT_NEAR(farPoint.z / farPoint.w, 1.0f, 1e-5f);
}

// The specialisation defines: the flags of the draw, the count, and one X(index, type, attenuates)
// per light in the order the lights are packed (grouped by shape, stable), so the block and the
// program agree light for light, and light sets of the same shapes in another order share a program.
TEST(Specialisation, LightSetDefinesFollowThePackingOrder) {
  Light directional, point, attenuated, spot;
  directional.type = LightType::Directional;
  attenuated.quadraticAttenuation = 0.2f;
  spot.type = LightType::Spot;
  point.constantAttenuation = 2.0f;  // a constant only: folded into the colour, not "attenuates"
  Config config;
  config.reflection = ReflectionModel::BlinnPhong;
  Material material;
  material.baseColourTexture = 7;
  const std::vector<Light> lights = {spot, attenuated, directional, point};
  const std::vector<std::string> d = shading::specialisationDefines(config, material, lights);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0], "FDPHONG_FLAGS 12");  // texture 4 + Blinn 8
  EXPECT_EQ(d[1], "FDPHONG_LIGHT_COUNT 4");
  EXPECT_EQ(d[2], "FDPHONG_LIGHT_SET(X) X(0, 0, false) X(1, 1, false) X(2, 1, true) X(3, 2, false)");
  EXPECT_EQ(shading::packingOrder(lights), (std::vector<std::size_t>{2, 3, 1, 0}));
  EXPECT_EQ(shading::specialisationDefines(config, material, {point, directional, spot, attenuated}), d);
  // The block holds the lights in that order, the constant attenuation folded into the colour.
  Camera camera;
  shading::FrameBlock block;
  shading::packFrame(block, {camera, material, lights, config, 64}, Mat4::identity());
  EXPECT_EQ(block.lights[0].position[3], float(shading::kLightDirectional));
  EXPECT_EQ(block.lights[1].colour[0], 0.5f);
  EXPECT_EQ(block.lights[1].attenuation[0], 1.0f);
  EXPECT_EQ(block.lights[2].attenuation[2], 0.2f);
  EXPECT_EQ(block.lights[3].position[3], float(shading::kLightSpot));
  EXPECT_EQ(block.counts[2], 12);
  // More than kMaxLights: the defines and the block both stop at kMaxLights.
  const std::vector<Light> many(20, point);
  EXPECT_EQ(shading::specialisationDefines(config, material, many)[1], "FDPHONG_LIGHT_COUNT 16");
}

}  // namespace
}  // namespace fdphong
