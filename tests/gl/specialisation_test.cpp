// Specialised programs (Config::specialise): what a draw fixes - the light set's shape, the
// reflection model, two-sidedness, texture, sRGB output - is compiled in. Checked over the light
// sets of light_sets.hpp (0, 1, 8, 16 lights, mixed types and attenuation) and the three looks a
// material can have:
// - every specialised variant renders the general program's image bit for bit, with the same patch
//   counts (the arithmetic is the same, in the same order; only the branches it does not need are
//   gone), in every mode;
// - goldens of every light set, textured and not;
// - only the shape of the light set selects a program: moving, recolouring, dimming or reordering
//   lights compiles nothing, a new shape compiles once, and the cache stays bounded.
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "golden.hpp"
#include "light_sets.hpp"

#include <fdphong/io.hpp>
#include <fdphong/metrics.hpp>

namespace fdphong::testing {
namespace {

constexpr int kWidth = 128, kHeight = 96;

// What a material can fix of a variant: texture or not, and the other values of the flags.
struct Look {
  std::string name;
  bool textured, twoSided, blinn, srgb;
};
const Look kLooks[] = {{"plain", false, false, false, false},
                       {"textured", true, false, false, false},
                       {"two-sided-blinn-srgb", true, true, true, true}};

std::vector<NamedConfig> modes() {
  Config lattice = subdivisionConfig(4, TessellationPattern::Lattice);
  return {{"phong", phongConfig()},           {"gouraud", gouraudConfig()},
          {"subdiv-4", subdivisionConfig(4)}, {"subdiv-adaptive-2", adaptiveConfig(2)},
          {"subdiv-4-lattice", lattice},      {"subdiv-4-conventional", conventionalConfig(4)},
          {"mixed", mixedConfig()},           {"quadratic", quadraticConfig()}};
}

class Specialisation : public OffscreenTest {
 protected:
  Specialisation() : OffscreenTest(kWidth, kHeight) {}
  void SetUp() override {
    OffscreenTest::SetUp();
    auto m = Mesh::create(context(), io::makeUvSphere(16, 8));
    ASSERT_TRUE(m) << m.error();
    sphere = std::make_unique<Mesh>(std::move(m).value());
    auto t = Texture::create(context(), checkerTexture(32, 16, 4));
    ASSERT_TRUE(t) << t.error();
    texture = std::make_unique<Texture>(std::move(t).value());
  }

  View viewOf(const std::vector<Light>& lights, const Look& look) const {
    View v;
    v.camera = orbitCamera(20, 15, 3.2f, kWidth, kHeight);
    v.lights = lights;
    v.material.diffuse = {0.8f, 0.75f, 0.7f};
    v.material.specular = {1, 1, 1};
    v.material.shininess = 96;
    v.material.twoSided = look.twoSided;
    if (look.textured) v.material.baseColourTexture = texture->id();
    return v;
  }

  Frame frame(Config config, const Look& look, const std::vector<Light>& lights, bool specialise) {
    config.specialise = specialise;
    config.reflection = look.blinn ? ReflectionModel::BlinnPhong : ReflectionModel::Phong;
    config.srgbOutput = look.srgb;
    return renderFrame(config, viewOf(lights, look), *sphere, *target, {0.1f, 0.1f, 0.12f});
  }

  std::unique_ptr<Mesh> sphere;
  std::unique_ptr<Texture> texture;
};

TEST_F(Specialisation, EveryVariantRendersTheGeneralProgramsImage) {
  for (const NamedLights& set : testLightSets())
    for (const Look& look : kLooks)
      for (const NamedConfig& m : modes()) {
        const Frame general = frame(m.config, look, set.lights, false);
        const Frame special = frame(m.config, look, set.lights, true);
        ASSERT_TRUE(general.status && special.status) << set.name << " " << look.name << " " << m.name;
        EXPECT_GT(coveredPixels(special.image), 2000) << set.name << " " << look.name << " " << m.name;
        EXPECT_TRUE(sameImage(general.image, special.image))
            << set.name << " lights, " << look.name << ", " << m.name << ": "
            << pixelsOverTolerance(general.image, special.image, 0) << " pixels differ";
        EXPECT_EQ(patchCounts(general.stats), patchCounts(special.stats))
            << set.name << " " << look.name << " " << m.name;
      }
  EXPECT_EQ(context().debugErrorCount(), 0);
}

// The light sets tell their images apart (a variant that dropped or duplicated a light, or took
// one type for another, renders another image), and each set has its goldens.
TEST_F(Specialisation, GoldensOfEveryLightSet) {
  // Thresholds: golden.hpp's (exact on the recorded renderer).
  const GoldenTolerance tolerance{3, 0.003, 24};
  const std::vector<NamedConfig> all = modes();
  const std::vector<NamedConfig> golden = {all[0], all[1], all[2]};
  for (const Look& look : {kLooks[0], kLooks[1]})
    for (const NamedConfig& m : golden) {
      std::vector<Image> images;
      for (const NamedLights& set : testLightSets()) {
        Frame f = frame(m.config, look, set.lights, true);
        ASSERT_TRUE(f.status) << f.status.error();
        EXPECT_TRUE(matchesGolden("lights-" + set.name + "-" + look.name + "-" + m.name, f.image, tolerance));
        for (const Image& other : images) EXPECT_FALSE(sameImage(other, f.image)) << set.name << " " << m.name;
        images.push_back(f.image);
      }
    }
}

TEST_F(Specialisation, OnlyTheShapeOfTheLightSetSelectsAProgram) {
  for (ShadingMode mode : {ShadingMode::Phong, ShadingMode::Gouraud, ShadingMode::Subdivision, ShadingMode::Mixed,
                           ShadingMode::Quadratic}) {
    Config c;
    c.mode = mode;
    auto r = Renderer::create(context(), c);
    ASSERT_TRUE(r) << r.error();
    View v = viewOf(oneOfEachShape(), kLooks[1]);
    applyView(*r, v);
    Frame first = drawFrame(*r, *sphere, *target, {0, 0, 0});
    ASSERT_TRUE(first.status) << first.status.error();
    // Renderer::create, setLights and setMaterial each built their variant; the draw reports them.
    EXPECT_GE(first.stats.programsBuilt, 1u) << modeName(mode);
    EXPECT_GT(first.stats.programBuildMilliseconds, 0.0);
    // A light drag, a colour or intensity change, new attenuation values, a reordering: uniforms.
    for (int frame = 0; frame < 10; ++frame) {
      std::vector<Light> moved = oneOfEachShape();
      for (Light& l : moved) {
        l.position = l.position + Vec3{0.1f * float(frame), -0.05f * float(frame), 0};
        l.colour = {1.0f, 0.5f + 0.05f * float(frame), 0.2f};
        l.intensity = 0.5f + 0.1f * float(frame);
        if (l.linearAttenuation != 0) l.linearAttenuation = 0.1f + 0.01f * float(frame);
      }
      if (frame % 2) std::swap(moved[0], moved[4]);
      ASSERT_TRUE(r->setLights(moved));
      Material m = v.material;
      m.diffuse = {0.1f * float(frame), 0.5f, 0.5f};
      m.shininess = 10.0f + float(frame);
      ASSERT_TRUE(r->setMaterial(m));
      Frame f = drawFrame(*r, *sphere, *target, {0, 0, 0});
      ASSERT_TRUE(f.status);
      EXPECT_EQ(f.stats.programsBuilt, 0u) << modeName(mode) << " frame " << frame;
      EXPECT_EQ(f.stats.programBuildMilliseconds, 0.0);
    }
    const std::size_t programs = r->programCount();
    // A new shape (a point light made a spot) compiles the mode's programs once - one; two for
    // subdivision with the cluster tier (the patch program and the plain clusters' Gouraud one);
    // for mixed mode its two passes, and with the cluster tier Phong and Gouraud for its whole
    // clusters too. Going back compiles nothing.
    const std::uint64_t perShape = mode == ShadingMode::Mixed         ? (c.clusters ? 4 : 2)
                                   : mode == ShadingMode::Subdivision ? (c.clusters ? 2 : 1)
                                                                      : 1;
    std::vector<Light> other = oneOfEachShape();
    other[1].type = LightType::Spot;
    ASSERT_TRUE(r->setLights(other));
    EXPECT_EQ(drawFrame(*r, *sphere, *target, {0, 0, 0}).stats.programsBuilt, perShape) << modeName(mode);
    ASSERT_TRUE(r->setLights(oneOfEachShape()));
    EXPECT_EQ(drawFrame(*r, *sphere, *target, {0, 0, 0}).stats.programsBuilt, 0u) << modeName(mode);
    EXPECT_EQ(r->programCount(), programs + perShape);
  }
}

TEST_F(Specialisation, TheProgramCacheIsBounded) {
  auto r = Renderer::create(context(), phongConfig());
  ASSERT_TRUE(r) << r.error();
  applyView(*r, viewOf({}, kLooks[0]));
  int shapes = 0;
  // 80 light sets of different shapes: `points` point lights and `spots` spot lights.
  for (int points = 0; points <= kMaxLights && shapes < 80; ++points)
    for (int spots = 0; points + spots <= kMaxLights && shapes < 80; ++spots, ++shapes) {
      std::vector<Light> lights = testLights(points);
      for (int s = 0; s < spots; ++s) lights.push_back(oneOfEachShape()[3]);
      ASSERT_TRUE(r->setLights(lights));
      Frame f = drawFrame(*r, *sphere, *target, {0, 0, 0});
      ASSERT_TRUE(f.status) << f.status.error();
      EXPECT_GT(coveredPixels(f.image), 2000);
      EXPECT_LE(r->programCount(), 64u);
    }
  EXPECT_EQ(r->programCount(), 64u) << "80 shapes: the cache is full, the least recently used went first";
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
