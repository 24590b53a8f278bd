// Auto mode (ShadingMode::Auto) on meshes nobody tuned for, 1920x1080, 8 lights, the default
// error target and cost model: the kinds it chooses per cluster and what their boundaries do.
//   - every boundary between the kinds is watertight: 0 crack pixels against per-pixel Phong's
//     coverage (a silhouette flip is no crack, ImageComparison::silhouetteFlips);
//   - each of Gouraud, per-pixel Phong and subdivision is chosen somewhere, and at least one mesh
//     has all three meeting (so the boundaries above are really crossed);
//   - the counts add up (clusters_gouraud + clusters_phong + clusters_subdiv = the drawn clusters);
//   - a dense mesh whose Gouraud shading already meets the target is drawn by Gouraud alone: no
//     patch, no more triangles than the Gouraud mode, and its image.
#include "drawing.hpp"
#include "gl_fixture.hpp"

#include "shading/auto_mode.hpp"
#include "scene_on_gpu.hpp"

#include <fdphong/metrics.hpp>

#include <cstdio>
#include <filesystem>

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
  for (const char* model : {"/usr/share/assimp/models/OBJ/spider.obj", "/usr/share/assimp/models/OBJ/WusonOBJ.obj",
                            "/usr/share/assimp/models/OBJ/regr01.obj"}) {
    if (std::filesystem::exists(model))
      meshes.emplace_back(model);
    else
      std::printf("NOTE: %s is missing (Debian's assimp-testmodels, which scripts/deps installs): left out\n", model);
  }
  std::uint64_t gouraud = 0, phong = 0, subdiv = 0;
  int allThree = 0;
  for (const std::string& name : meshes) {
    auto s = loadSceneOnGpu(name, kWidth, kHeight);
    ASSERT_TRUE(s) << name;
    const std::vector<Light> lights = lightsFor(*s, 8);
    const Frame reference = renderScene(*s, phongConfig(), *target, lights);
    const Frame a = renderScene(*s, autoConfig(), *target, lights);
    ASSERT_TRUE(a.status) << name << ": " << a.status.error();
    const ImageComparison e = compareImages(reference.image, a.image);
    const Stats& st = a.stats;
    std::printf("%s: auto %.2f dB, max error %d, %ld crack pixels, %ld silhouette flips; clusters %llu Gouraud, %llu "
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

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
