// Auto mode (ShadingMode::Auto) on meshes nobody tuned for, 1920x1080, 8 lights, the default
// error target and cost model: the kinds it chooses per cluster and what their boundaries do.
//   - every boundary between the kinds is watertight: 0 crack pixels against per-pixel Phong's
//     coverage (a silhouette flip is no crack, ImageComparison::silhouetteFlips);
//   - each of Gouraud, per-pixel Phong and subdivision is chosen somewhere, and at least one mesh
//     has all three meeting (so the boundaries above are really crossed: regr01.obj read as one
//     smoothing group);
//   - the counts add up (clusters_gouraud + clusters_phong + clusters_subdiv = the drawn clusters);
//   - a dense mesh whose Gouraud shading already meets the target is drawn by Gouraud alone: no
//     patch, no more triangles than the Gouraud mode, and its image.
#include "drawing.hpp"
#include "gl_fixture.hpp"

#include "shading/auto_mode.hpp"
#include "scene_on_gpu.hpp"

#include <fdphong/metrics.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fdphong::testing {
namespace {

constexpr int kWidth = 1920, kHeight = 1080;

Config autoConfig() {
  Config c;
  c.mode = ShadingMode::Auto;
  return c;
}

TEST(AutoMode, KindsMeetWatertightOnTheCorpus) {
  auto target = OffscreenTarget::create(context(), kWidth, kHeight);
  ASSERT_TRUE(target);
  std::vector<std::string> meshes = {"builtin:slivers:1", "builtin:blob:1", "builtin:jittered-torus:2",
                                     "builtin:dense-blob:1"};
  // regr01.obj has neither normals nor smoothing groups: flat, as the format defines it, it is
  // Gouraud's almost everywhere. Read as one smoothing group (its normals averaged round every
  // corner of the house) it is the corpus's mesh where all three kinds meet.
  const std::string models = "/usr/share/assimp/models/OBJ/";
  const std::string spider = models + "spider.obj", wuson = models + "WusonOBJ.obj", regr01 = models + "regr01.obj";
  const std::string smoothed = " read as one smoothing group";
  for (const std::string& model : {spider, wuson, regr01, regr01 + smoothed}) {
    const std::string file = model.substr(0, model.find(' '));
    if (std::filesystem::exists(file))
      meshes.push_back(model);
    else
      std::printf("NOTE: %s is missing (Debian's assimp-testmodels, which scripts/deps installs): left out\n",
                  file.c_str());
  }
  const auto load = [&](const std::string& name) -> std::unique_ptr<SceneOnGpu> {
    if (name != regr01 + smoothed) return loadSceneOnGpu(name, kWidth, kHeight);
    std::ifstream file(regr01, std::ios::binary);
    std::stringstream text;
    text << "s 1\n" << file.rdbuf();
    const std::string obj = text.str();
    auto scene = io::loadObjFromMemory(obj.data(), obj.size(), regr01);
    EXPECT_TRUE(scene) << name << ": " << scene.error();
    return scene ? uploadScene(std::move(scene).value(), kWidth, kHeight) : nullptr;
  };
  std::uint64_t gouraud = 0, phong = 0, subdiv = 0;
  int allThree = 0;
  for (const std::string& name : meshes) {
    auto s = load(name);
    ASSERT_TRUE(s) << name;
    const std::vector<Light> lights = lightsFor(*s, 8);
    const Frame reference = renderScene(*s, phongConfig(), *target, lights);
    const Frame a = renderScene(*s, autoConfig(), *target, lights);
    ASSERT_TRUE(a.status) << name << ": " << a.status.error();
    const ImageComparison e = compareImages(reference.image, a.image);
    const Stats& st = a.stats;
    std::printf(
        "%s: auto %.2f dB, max error %d, %ld crack pixels, %ld silhouette flips; clusters %llu Gouraud, %llu "
        "per pixel, %llu subdivided, %llu culled\n",
        name.c_str(), e.psnr, e.maxError, e.crackPixels, e.silhouetteFlips,
        static_cast<unsigned long long>(st.clustersGouraud), static_cast<unsigned long long>(st.clustersPhong),
        static_cast<unsigned long long>(st.clustersSubdiv), static_cast<unsigned long long>(st.clustersCulled));
    EXPECT_EQ(e.crackPixels, 0) << name << ": a hole where per-pixel Phong covers";
    // Auto's promise: the target, as RMSE over the covered pixels (it aims each cluster at 0.7x).
    EXPECT_LE(e.rmse, double(autoConfig().errorTarget)) << name;
    if (name.find("spider.obj") != std::string::npos) {
      // Textured: the estimate bounds what any texel can make of the lighting's error, so the frame
      // stays within the aim (taking every texel as white, it saturates and estimates 0 on the
      // brightest clusters: 44.2 dB, RMSE 1.57).
      EXPECT_LE(e.rmse, shading::kAutoAim * double(autoConfig().errorTarget)) << name;
    }
    EXPECT_EQ(st.clustersGouraud, st.clustersPlain) << name;
    EXPECT_EQ(st.clustersPhong + st.clustersSubdiv, st.clustersPatch) << name;
    EXPECT_GT(st.clustersGouraud + st.clustersPhong + st.clustersSubdiv, 0u) << name << ": nothing drawn";
    gouraud += st.clustersGouraud;
    phong += st.clustersPhong;
    subdiv += st.clustersSubdiv;
    allThree += st.clustersGouraud > 0 && st.clustersPhong > 0 && st.clustersSubdiv > 0;
    if (name == "builtin:dense-blob:1") {
      // Gouraud is 54.9 dB here (docs/benchmarks.md): nothing to subdivide or light per pixel.
      const Frame g = renderScene(*s, gouraudConfig(), *target, lights);
      EXPECT_EQ(st.clustersPhong + st.clustersSubdiv, 0u);
      // Clusters culled on the CPU are not submitted; every submitted triangle is a base triangle.
      EXPECT_LT(st.primitivesGenerated, g.stats.primitivesGenerated);
      EXPECT_EQ(st.patches, 0u) << "no patch drawn";
      EXPECT_EQ(compareImages(g.image, a.image).maxError, 0) << "Gouraud's image";
    }
  }
  EXPECT_GT(gouraud, 0u);
  EXPECT_GT(phong, 0u);
  EXPECT_GT(subdiv, 0u);
  EXPECT_GE(allThree, 1) << "no mesh had Gouraud, per-pixel and subdivided clusters meeting";
}

// With frames (Renderer::beginFrame) the target is the frame's: 2CylinderEngine's 115 objects are
// within it as Gouraud (53.7 dB) although some of their clusters are over it on their own. Drawn
// without frames each draw meets the target alone and some clusters go per pixel; from the second
// frame on, every cluster is Gouraud and the image is Gouraud's.
TEST(AutoMode, AFrameOfManyObjectsSharesItsTarget) {
  const std::string model = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  ASSERT_TRUE(std::filesystem::exists(model)) << model << ": Debian's assimp-testmodels, which scripts/deps installs";
  auto target = OffscreenTarget::create(context(), kWidth, kHeight);
  ASSERT_TRUE(target);
  auto s = loadSceneOnGpu(model, kWidth, kHeight);
  ASSERT_TRUE(s);
  const std::vector<Light> lights = lightsFor(*s, 8);
  const Frame reference = renderScene(*s, phongConfig(), *target, lights);
  const Frame gouraud = renderScene(*s, gouraudConfig(), *target, lights);
  const Frame alone = renderScene(*s, autoConfig(), *target, lights);  // no frames: each draw alone
  EXPECT_GT(alone.stats.clustersPhong + alone.stats.clustersSubdiv, 0u) << "each draw alone upgrades some clusters";

  auto r = Renderer::create(context(), autoConfig());
  ASSERT_TRUE(r) << r.error();
  r->setCamera(s->camera);
  ASSERT_TRUE(r->setLights(lights));
  for (int frame = 0; frame < 3; ++frame) {
    r->beginFrame();
    target->clear({0.1f, 0.1f, 0.12f});
    Stats sum;
    for (std::size_t i = 0; i < s->meshes.size(); ++i) {
      ASSERT_TRUE(r->setMaterial(s->scene.objects[i].material));
      ASSERT_TRUE(r->draw(s->meshes[i], s->scene.objects[i].transform));
      sum += r->stats();
    }
    if (frame == 0) {
      EXPECT_EQ(sum.clustersPhong, alone.stats.clustersPhong) << "the first frame has no frame before it";
      continue;
    }
    EXPECT_EQ(sum.clustersPhong + sum.clustersSubdiv, 0u) << "frame " << frame;
    EXPECT_GT(sum.clustersGouraud, 0u);
    const Image image = target->read();
    const ImageComparison e = compareImages(reference.image, image);
    EXPECT_LE(e.rmse, double(autoConfig().errorTarget));
    EXPECT_EQ(compareImages(gouraud.image, image).maxError, 0) << "Gouraud's image, frame " << frame;
  }
}

// Config::tintByPath shows auto mode's choice: every covered pixel is the untinted colour mixed 45%
// towards the tint of one of the three paths, and a path's tint shows only where the statistics
// say clusters went that way. The geometry is the untinted frame's, so coverage is identical;
// 8-bit rounding of both images leaves the recovered tint within 1.8/255 per channel.
TEST(AutoMode, TintShowsEachClustersPath) {
  auto target = OffscreenTarget::create(context(), kWidth, kHeight);
  ASSERT_TRUE(target);
  const float tints[3][3] = {
      {0.1f, 0.85f, 0.2f}, {0.15f, 0.35f, 1.0f}, {1.0f, 0.2f, 0.1f}};  // Gouraud, Phong, subdivision
  long seen[3] = {0, 0, 0};
  for (const char* name : {"builtin:dense-blob:1", "builtin:blob:1", "builtin:slivers:1"}) {
    auto s = loadSceneOnGpu(name, kWidth, kHeight);
    ASSERT_TRUE(s) << name;
    const std::vector<Light> lights = lightsFor(*s, 8);
    const Frame plain = renderScene(*s, autoConfig(), *target, lights);
    Config tinted = autoConfig();
    tinted.tintByPath = true;
    const Frame t = renderScene(*s, tinted, *target, lights);
    ASSERT_TRUE(plain.status && t.status) << name;
    long count[3] = {0, 0, 0}, unknown = 0, coverage = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const std::uint8_t* u = plain.image.at(x, y);
        const std::uint8_t* v = t.image.at(x, y);
        coverage += (u[3] > 0) != (v[3] > 0);
        if (u[3] == 0) continue;
        int kind = -1;
        for (int k = 0; k < 3 && kind < 0; ++k) {
          bool match = true;
          for (int c = 0; c < 3; ++c) {
            const double recovered = (double(v[c]) - 0.55 * double(u[c])) / 0.45 / 255.0;
            match = match && std::abs(recovered - double(tints[k][c])) <= 3.0 / 255.0;
          }
          if (match) kind = k;
        }
        if (kind < 0)
          ++unknown;
        else
          ++count[kind];
      }
    std::printf("%s tinted: %ld Gouraud, %ld per-pixel, %ld subdivided pixels; clusters %llu / %llu / %llu\n", name,
                count[0], count[1], count[2], static_cast<unsigned long long>(t.stats.clustersGouraud),
                static_cast<unsigned long long>(t.stats.clustersPhong),
                static_cast<unsigned long long>(t.stats.clustersSubdiv));
    EXPECT_EQ(coverage, 0) << name << ": the tint must not move a pixel's coverage";
    EXPECT_EQ(unknown, 0) << name << ": covered pixels not tinted by any path";
    EXPECT_EQ(count[0] > 0, t.stats.clustersGouraud > 0) << name;
    EXPECT_EQ(count[1] > 0, t.stats.clustersPhong > 0) << name;
    EXPECT_EQ(count[2] > 0, t.stats.clustersSubdiv > 0) << name;
    for (int k = 0; k < 3; ++k) seen[k] += count[k];
  }
  EXPECT_GT(seen[0], 0);
  EXPECT_GT(seen[1], 0);
  EXPECT_GT(seen[2], 0);
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
