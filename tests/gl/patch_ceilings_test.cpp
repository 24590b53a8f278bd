// The CPU's patch ceilings (shading/patch_levels.hpp), which size adaptive subdivision's patch
// draws under Mesa's 65536 tessellated vertices per run, against the levels the GPU really gave
// every patch (capture()): a ceiling below a patch's level would let a draw wrap the driver's
// 16-bit indices and drop triangles. Meshes nobody tuned for (the corpus generators and a real
// models from Debian's assimp test models, one with creases), 1920x1080 as the corpus runs them, 8 lights, every
// error target of the corpus (adaptive levels have the native pattern only).
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "scene_on_gpu.hpp"

#include "shading/clusters.hpp"
#include "shading/creases.hpp"
#include "shading/frame_block.hpp"
#include "shading/patch_levels.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <array>
#include <map>

namespace fdphong::testing {
namespace {

constexpr int kWidth = 1920, kHeight = 1080;

// `meshes` and those of Debian's assimp test models (scripts/deps installs them) that are there.
std::vector<std::string> withModels(std::vector<std::string> meshes, std::initializer_list<const char*> models) {
  for (const char* model : models) {
    if (std::filesystem::exists(model))
      meshes.emplace_back(model);
    else
      std::printf("NOTE: %s is missing (Debian's assimp-testmodels, which scripts/deps installs): left out\n", model);
  }
  return meshes;
}

// The levels the tessellator used for each captured patch (by its corners' vertex ids): outer 0-2 and
// inner, the highest over its generated vertices.
using PatchLevels = std::map<std::array<std::uint32_t, 3>, std::array<float, 4>>;
PatchLevels patchLevels(const std::vector<Renderer::CapturedVertex>& captured) {
  PatchLevels out;
  for (const Renderer::CapturedVertex& v : captured) {
    std::array<float, 4>& kept =
        out[{std::uint32_t(v.corners[0]), std::uint32_t(v.corners[1]), std::uint32_t(v.corners[2])}];
    const float levels[4] = {v.outerLevels[0], v.outerLevels[1], v.outerLevels[2], v.innerLevel};
    for (int i = 0; i < 4; ++i) kept[std::size_t(i)] = std::max(kept[std::size_t(i)], levels[i]);
  }
  return out;
}
float highest(const std::array<float, 4>& levels) { return *std::max_element(levels.begin(), levels.end()); }

// Captures every object of `s` under `config` and `lights`: each(o, object, its patches' levels, the
// mesh split at its creases as Mesh::create uploads it (the captured vertex ids are its), whether it
// has creases).
template <class Each>
void captureEachObject(SceneOnGpu& s, const Config& config, const std::vector<Light>& lights, Each&& each) {
  auto r = Renderer::create(context(), config);
  ASSERT_TRUE(r) << r.error();
  r->setCamera(s.camera);
  ASSERT_TRUE(r->setLights(lights));
  for (std::size_t o = 0; o < s.meshes.size(); ++o) {
    const io::SceneObject& object = s.scene.objects[o];
    ASSERT_TRUE(r->setMaterial(object.material));
    auto captured = r->capture(s.meshes[o], object.transform);
    ASSERT_TRUE(captured) << captured.error();
    shading::CreaseSplit split;
    const bool creased = shading::splitAtCreases(object.mesh, split);
    each(o, object, patchLevels(*captured), split, creased);
  }
}

TEST(PatchCeilings, NoPatchGetsALevelAboveItsCeiling) {
  auto target = OffscreenTarget::create(context(), kWidth, kHeight);
  ASSERT_TRUE(target);
  target->clear({0.1f, 0.1f, 0.12f});  // binds it: capture() needs a complete framebuffer
  // spider.obj has creases (hard edges between its parts' faces), whose levels also come from the
  // other side's normals.
  const std::vector<std::string> meshes =
      withModels({"builtin:blob:1", "builtin:blob:2", "builtin:jittered-torus:1", "builtin:slivers:1",
                  "builtin:terrain:1"},
                 {"/usr/share/assimp/models/OBJ/WusonOBJ.obj", "/usr/share/assimp/models/OBJ/spider.obj"});
  long patches = 0, sampledTighter = 0, atCeiling = 0, aboveCpu = 0, belowCpu = 0, creasedMeshes = 0;
  float mostAbove = 0;
  for (const std::string& name : meshes) {
    auto s = loadSceneOnGpu(name, kWidth, kHeight);
    ASSERT_TRUE(s) << name;
    const std::vector<Light> lights = lightsFor(*s, 8);
    // Without back-face culling too (or a two-sided material): then the GPU subdivides back-facing
    // patches, and their ceilings must not be 1.
    for (bool cull : {true, false}) {
      for (float errorTarget : {0.5f, 1.0f, 2.0f, 4.0f, 8.0f, 16.0f}) {
        if (!cull && errorTarget != 2.0f) continue;
        Config config = adaptiveConfig(errorTarget);
        config.cullBackFaces = cull;
        captureEachObject(*s, config, lights, [&](std::size_t, const io::SceneObject& object,
                                                  const PatchLevels& levels, const shading::CreaseSplit& split,
                                                  bool creased) {
          // Creases' levels also come from the other side's normals (creases.hpp).
          creasedMeshes += creased && cull && errorTarget == 0.5f;
          const MeshData& uploaded = creased ? split.mesh : object.mesh;
          shading::MeshGeometry geometry{uploaded.positions, uploaded.normals, {}, split.key, split.entries};
          for (const auto& [corners, level] : levels)
            for (std::uint32_t c : corners) geometry.indices.push_back(c);
          shading::FrameBlock block;
          shading::packFrame(block, {s->camera, object.material, lights, config, context().info().maxTessGenLevel},
                             object.transform);
          const shading::PatchCeilings ceilings(geometry, block, config.maxLevel,
                                                config.cullBackFaces && !object.material.twoSided);
          std::uint32_t t = 0;
          for (const auto& [corners, parts] : levels) {
            const float level = highest(parts);
            const int screen = ceilings.screenCeiling(t), sampled = ceilings.sampledCeiling(t);
            ++t;
            ++patches;
            sampledTighter += sampled < screen;
            atCeiling += int(level) == std::min(screen, sampled);
            const float cpu = ceilings.sampledLevel(t - 1);
            aboveCpu += level > cpu;
            belowCpu += level < cpu;
            mostAbove = std::max(mostAbove, level - cpu);
            ASSERT_LE(level, float(screen))
                << name << " e" << errorTarget << (cull ? "" : " unculled") << ": patch " << corners[0] << ","
                << corners[1] << "," << corners[2] << " above its screen ceiling";
            ASSERT_LE(level, float(sampled))
                << name << " e" << errorTarget << (cull ? "" : " unculled") << ": patch " << corners[0] << ","
                << corners[1] << "," << corners[2] << " above its sampled ceiling";
          }
        });
      }
    }
  }
  std::printf(
      "%ld subdivided patches: %ld with a sampled ceiling below the screen's, %ld at their ceiling; GPU level "
      "above the CPU's on %ld (by %g at most), below on %ld; %ld meshes with creases\n",
      patches, sampledTighter, atCeiling, aboveCpu, double(mostAbove), belowCpu, creasedMeshes);
  EXPECT_GT(patches, 10000) << "the sweep must subdivide patches";
  if (std::filesystem::exists("/usr/share/assimp/models/OBJ/spider.obj")) {
    EXPECT_GT(creasedMeshes, 0) << "the sweep must hold creases";
  }
  EXPECT_GT(sampledTighter, patches / 4) << "the samples must tighten the ceilings, or the draws stay many";
}

// The cluster tier's level bound of a patch cluster (classifyClusters' `levels`) sizes its draws
// where the per-patch ceilings are not asked: no patch of the cluster may get a level above it. With
// creases a patch cluster's edges also take the other side's level, so its bound holds the partners'
// normals (Cluster::normals), while its plain test reads its own (Cluster::own). capture() draws
// without the tier (no plain flags), so its levels are at least those of the tier's draw.
TEST(PatchCeilings, NoPatchOfAPatchClusterGetsALevelAboveItsBound) {
  auto target = OffscreenTarget::create(context(), kWidth, kHeight);
  ASSERT_TRUE(target);
  target->clear({0.1f, 0.1f, 0.12f});
  const std::vector<std::string> meshes =
      withModels({"builtin:blob:1", "builtin:jittered-torus:1"},
                 {"/usr/share/assimp/models/OBJ/spider.obj", "/usr/share/assimp/models/OBJ/regr01.obj"});
  long checked = 0, creased = 0;
  for (const std::string& name : meshes) {
    auto s = loadSceneOnGpu(name, kWidth, kHeight);
    ASSERT_TRUE(s) << name;
    const std::vector<Light> lights = lightsFor(*s, 8);
    for (float errorTarget : {0.5f, 2.0f, 8.0f}) {
      const Config config = adaptiveConfig(errorTarget);
      captureEachObject(*s, config, lights, [&](std::size_t o, const io::SceneObject& object,
                                                const PatchLevels& levels, const shading::CreaseSplit& split,
                                                bool hasCreases) {
        // The clusters as Mesh::create builds them, and this draw's bounds.
        creased += hasCreases && errorTarget == 2.0f;
        std::vector<std::uint32_t> indices;
        const shading::ClusterSet set = shading::buildClusters(object.mesh, indices, hasCreases ? &split : nullptr);
        ASSERT_FALSE(set.clusters.empty()) << name;
        shading::FrameBlock block;
        shading::packFrame(block, {s->camera, object.material, lights, config, context().info().maxTessGenLevel},
                           object.transform);
        std::vector<shading::ClusterKind> kinds;
        std::vector<std::uint8_t> bounds;
        shading::classifyClusters(set, {config, object.material, s->camera, object.transform, block}, kinds, &bounds,
                                  config.maxLevel);
        // Each captured patch's triangle in the uploaded index buffer, and its cluster.
        std::map<std::array<std::uint32_t, 3>, std::size_t> clusterOf;
        for (std::size_t c = 0; c < set.clusters.size(); ++c) {
          const std::uint32_t first = set.clusters[c].firstIndex, end = first + set.clusters[c].indexCount;
          for (std::uint32_t i = first; i < end; i += 3) clusterOf[{indices[i], indices[i + 1], indices[i + 2]}] = c;
        }
        for (const auto& [corners, parts] : levels) {
          const auto found = clusterOf.find(corners);
          ASSERT_NE(found, clusterOf.end()) << name << ": a captured patch that is no triangle of the clusters";
          if (kinds[found->second] != shading::ClusterKind::Patch) continue;
          ++checked;
          EXPECT_LE(highest(parts), float(bounds[found->second]))
              << name << " e" << errorTarget << ": patch " << corners[0] << "," << corners[1] << "," << corners[2]
              << " above its cluster's bound (object " << o << (hasCreases ? ", with creases" : "") << ", cluster "
              << found->second << (set.clusters[found->second].partners ? " with partners" : "") << "): outer "
              << parts[0] << ", " << parts[1] << ", " << parts[2] << ", inner " << parts[3];
        }
      });
    }
  }
  std::printf("%ld patches of patch clusters checked, %ld meshes with creases\n", checked, creased);
  EXPECT_GT(checked, 1000);
  if (std::filesystem::exists("/usr/share/assimp/models/OBJ/spider.obj")) {
    EXPECT_GT(creased, 0) << "the sweep must hold creases";
  }
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
