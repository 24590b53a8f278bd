// The adaptive error target is a promise: the RMSE against per-pixel Phong over the pixels both
// images cover (the shading error; ImageComparison::shadingRmse) stays at or under
// Config::errorTarget on every scene of the benchmark and on real models no one here made (assimp's
// OBJ and glTF samples), at two small sizes, for 1, 8 and 16 lights and shininess 16, 64 and 256,
// at targets 2, 4, 8 and 16. docs/benchmarks.md ("The error target is a promise") has the full
// table, the 99th percentile and the maximum error against the target.
//
// Target 1 is measured and printed but not promised: two 8-bit images rounded independently differ
// by an RMSE of about 0.41 even where the shading agrees exactly, and two of these views have a
// floor above 1 that does not move with the target (ClearCoatTest's coplanar layers z-fight: 1.9 at
// 192x108 for every target; builtin:spheres under 8 lights at shininess 16: an RMSE of 1.3-1.8
// from target 1 to 4), so the worst case at 1 is about 2x (docs/benchmarks.md).
// The frame's silhouette may move by a pixel (coverage differences are counted, not shaded, and
// bounded here by 0.5% of the covered pixels).
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "scene_on_gpu.hpp"

#include <fdphong/metrics.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace fdphong::testing {
namespace {

const char* const kModels[] = {
    "builtin:sphere",
    "builtin:spheres",
    "builtin:torus",
    "builtin:dense",
    "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
    "/usr/share/assimp/models/glTF2/ClearCoat-glTF/ClearCoatTest.gltf",
    "/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
    "/usr/share/assimp/models/OBJ/spider.obj",
    "/usr/share/assimp/models/OBJ/WusonOBJ.obj",
    // Not box.obj: under one light its faces' narrow highlight stays at 1.5-2.2x target 2 (a known
    // break of the promise, docs/benchmarks.md "Where the promise breaks"); the CLI test holds it
    // and malformed2.obj to the target under the corpus's 8 lights.
};

struct Lighting {
  int lights;
  float shininess;
};

TEST(ErrorTarget, TheShadingErrorStaysUnderTheTargetOverTheSweep) {
  double worst = 0, worstAtOne = 0;
  std::string worstCase, worstCaseAtOne;
  int runs = 0;
  for (const char* model : kModels) {
    if (std::string(model).find('/') != std::string::npos) {
      ASSERT_TRUE(std::ifstream(model).good()) << model << " is missing: install Debian's assimp-testmodels";
    }
    for (auto [width, height] : {std::pair{192, 108}, std::pair{384, 216}}) {
      auto target = OffscreenTarget::create(context(), width, height);
      ASSERT_TRUE(target);
      auto loaded = io::loadScene(model);
      ASSERT_TRUE(loaded) << loaded.error();
      for (Lighting lighting :
           {Lighting{8, 64}, Lighting{1, 64}, Lighting{16, 64}, Lighting{8, 16}, Lighting{8, 256}}) {
        io::Scene scene = *loaded;
        for (auto& o : scene.objects) o.material.shininess = lighting.shininess;
        auto s = uploadScene(std::move(scene), width, height);
        ASSERT_TRUE(s) << model;
        const std::vector<Light> lights = lightsFor(*s, lighting.lights);
        const Image reference = renderScene(*s, phongConfig(), *target, lights).image;
        for (float errorTarget : {1.0f, 2.0f, 4.0f, 8.0f, 16.0f}) {
          const bool promised = errorTarget >= 2.0f;
          const Frame f = renderScene(*s, adaptiveConfig(errorTarget), *target, lights);
          ASSERT_TRUE(f.status) << f.status.error();
          const ImageComparison c = compareImages(reference, f.image);
          char name[256];
          std::snprintf(name, sizeof name, "%s %dx%d, %d lights, shininess %g, target %g", model, width, height,
                        lighting.lights, double(lighting.shininess), double(errorTarget));
          if (promised) {
            EXPECT_LE(c.shadingRmse, errorTarget) << name << ": shading RMSE " << c.shadingRmse;
          }
          EXPECT_LE(c.coverageDifferences, c.coveredPixels / 200) << name << ": the silhouette moved";
          double& w = promised ? worst : worstAtOne;
          if (c.shadingRmse / errorTarget > w) {
            w = c.shadingRmse / errorTarget;
            (promised ? worstCase : worstCaseAtOne) = name;
          }
          ++runs;
          if (getenv("FDPHONG_PRINT_RATIOS"))
            std::printf("ratio %.3f max %d %s\n", c.shadingRmse / errorTarget, c.maxError, name);
        }
      }
    }
  }
  std::printf("%d runs; largest shading RMSE / target %.2f (%s); at target 1 (not promised) %.2f (%s)\n", runs, worst,
              worstCase.c_str(), worstAtOne, worstCaseAtOne.c_str());
  EXPECT_EQ(runs, 9 * 2 * 5 * 5);
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
