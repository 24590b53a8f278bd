// Golden images of every mode on builtin scenes and a real glTF, on each headless backend.
//
// Thresholds (GoldenTolerance): the goldens are llvmpipe images. The same Mesa build renders them
// bit for bit (so on this project's machines the comparison is exact in practice); another CPU
// (llvmpipe picks 4/8/16-wide SIMD at run time) or LLVM version rounds shader arithmetic
// differently by up to 2-3/255, and can flip the coverage of pixels whose centres lie on an edge.
// So: a pixel matches within 3/255 per channel, and at most 0.3% of pixels may exceed that
// (piglit's per-channel tolerance plus Filament's failing-pixel budget).
#include "gl_fixture.hpp"
#include "golden.hpp"

#include <cmath>
#include <fstream>

namespace fdphong::testing {
namespace {

constexpr int kWidth = 160, kHeight = 120;
const GoldenTolerance kTolerance{3, 0.003, 256};

struct SceneOnGpu {
  io::Scene scene;
  std::vector<Mesh> meshes;
  std::vector<Texture> textures;
  Camera camera;
};

std::unique_ptr<SceneOnGpu> load(const std::string& source) {
  auto scene = io::loadScene(source);
  EXPECT_TRUE(scene) << scene.error();
  if (!scene) return nullptr;
  auto s = std::make_unique<SceneOnGpu>();
  s->scene = std::move(scene).value();
  for (auto& image : s->scene.textures) {
    auto t = Texture::create(context(), image);
    EXPECT_TRUE(t) << t.error();
    s->textures.push_back(std::move(t).value());
  }
  for (auto& o : s->scene.objects) {
    auto m = Mesh::create(context(), o.mesh);
    EXPECT_TRUE(m) << m.error();
    s->meshes.push_back(std::move(m).value());
  }
  // Frame the bounds: look at the centre from azimuth 30, elevation 25.
  Vec3 lo = s->scene.boundsMin, hi = s->scene.boundsMax;
  Vec3 centre = (lo + hi) * 0.5f;
  float radius = std::max(length(hi - lo) * 0.5f, 1e-3f);
  float distance = radius / std::sin(0.5f * 40.0f * 3.14159265f / 180.0f) * 0.85f;
  const float az = 30 * 3.14159265f / 180, el = 25 * 3.14159265f / 180;
  Vec3 eye = centre + Vec3{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)} * distance;
  s->camera.view = lookAt(eye, centre, {0, 1, 0});
  s->camera.projection = perspective(40.0f * 3.14159265f / 180.0f, float(kWidth) / kHeight, distance * 0.05f, distance * 3);
  s->camera.viewportWidth = kWidth;
  s->camera.viewportHeight = kHeight;
  return s;
}

std::vector<Light> lightsFor(const SceneOnGpu& s) {
  std::vector<Light> lights = testLights(3);
  Vec3 centre = (s.scene.boundsMin + s.scene.boundsMax) * 0.5f;
  float radius = std::max(length(s.scene.boundsMax - s.scene.boundsMin) * 0.5f, 1e-3f);
  for (auto& l : lights) l.position = centre + l.position * radius;
  return lights;
}

Image renderScene(SceneOnGpu& s, const Config& config, OffscreenTarget& target) {
  auto r = Renderer::create(context(), config);
  EXPECT_TRUE(r) << r.error();
  if (!r) return Image();
  r->setCamera(s.camera);
  EXPECT_TRUE(r->setLights(lightsFor(s)));
  target.clear({0.1f, 0.1f, 0.12f});
  for (std::size_t i = 0; i < s.meshes.size(); ++i) {
    Material m = s.scene.objects[i].material;
    int t = s.scene.objects[i].textureIndex;
    if (t >= 0) m.baseColourTexture = s.textures[std::size_t(t)].id();
    EXPECT_TRUE(r->setMaterial(m));
    Status drawn = r->draw(s.meshes[i], s.scene.objects[i].transform);
    EXPECT_TRUE(drawn) << drawn.error();
  }
  return target.read();
}

struct ModeCase {
  const char* name;
  Config config;
};

std::vector<ModeCase> modes() {
  std::vector<ModeCase> out;
  Config c;
  c.mode = ShadingMode::Phong;
  out.push_back({"phong", c});
  c.mode = ShadingMode::Gouraud;
  out.push_back({"gouraud", c});
  c = Config{};
  c.level = 4;
  c.hTest = false;
  c.clip = false;
  out.push_back({"subdiv-4-unfiltered", c});  // every patch at level 4, culling only
  c.cullBackFaces = false;
  out.push_back({"subdiv-4-nocull", c});
  c = Config{};
  c.level = 4;
  out.push_back({"subdiv-4-filtered", c});    // H-test, culling, clipping
  c.pattern = TessellationPattern::Lattice;
  out.push_back({"subdiv-4-lattice", c});
  c = Config{};
  c.adaptive = true;
  c.errorTarget = 2;
  out.push_back({"subdiv-adaptive-2", c});
  c = Config{};
  c.level = 4;
  c.conventional = true;
  out.push_back({"subdiv-4-conventional", c});
  return out;
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, EveryMode) {
  std::string source = GetParam();
  std::string name = source.rfind("builtin:", 0) == 0 ? source.substr(8) : "boxtextured";
  if (source.find('/') != std::string::npos) {
    std::ifstream probe(source);
    ASSERT_TRUE(probe.good()) << source << " is missing: install Debian's assimp-testmodels (./scripts/deps does)";
  }
  auto scene = load(source);
  ASSERT_TRUE(scene);
  auto target = OffscreenTarget::create(context(), kWidth, kHeight);
  ASSERT_TRUE(target);
  for (const ModeCase& m : modes()) {
    Image image = renderScene(*scene, m.config, *target);
    EXPECT_TRUE(matchesGolden(name + "-" + m.name, image, kTolerance)) << source << " " << m.name;
  }
  EXPECT_EQ(context().debugErrorCount(), 0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden,
                         ::testing::Values("builtin:sphere", "builtin:spheres", "builtin:torus",
                                           "/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return std::string(param.index == 3 ? "BoxTextured" : param.param.substr(8));
                         });

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
