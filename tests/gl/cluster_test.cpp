// The cluster tier (Config::clusters, src/shading/clusters.hpp): clusters are a partition of the
// mesh's triangles; per draw each is culled, plain (the Gouraud path) or patch (the tessellation
// path). Checked on meshes where plain and patch clusters meet: exact cluster and patch counts,
// 0 crack pixels under the parity detector (the plain path moves odd-parity vertices as the
// evaluation stage does, so any disagreement on a shared vertex shows) at every level and in
// adaptive mode, and the image of the path without the tier within 0.1 dB of PSNR.
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "golden.hpp"

#include "shading/clusters.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/io.hpp>
#include <fdphong/metrics.hpp>

#include <algorithm>
#include <array>
#include <set>

namespace fdphong::testing {
namespace {

constexpr int kSize = 256;
constexpr int kOffset = 3;  // parity offset in pixels; the crack test erodes the coverage by kOffset + 1

// A triangle as the set of its rotations' smallest form (winding kept).
std::array<std::uint32_t, 3> canonical(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

TEST(ClusterBuild, ClustersPartitionTheTrianglesWithTheirWinding) {
  for (const MeshData& mesh : {io::makeIcosphere(3), io::makeTorus(48, 24), io::makeUvSphere(48, 24)}) {
    std::vector<std::uint32_t> reordered;
    shading::ClusterSet set = shading::buildClusters(mesh, reordered);
    ASSERT_EQ(reordered.size(), mesh.indices.size());
    std::multiset<std::array<std::uint32_t, 3>> before, after;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
      before.insert(canonical(mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]));
      after.insert(canonical(reordered[t], reordered[t + 1], reordered[t + 2]));
    }
    EXPECT_EQ(before, after) << "the same triangles, each with its winding";
    std::uint32_t next = 0;
    for (const shading::Cluster& c : set.clusters) {
      EXPECT_EQ(c.firstIndex, next) << "clusters are contiguous ranges, in order";
      next = c.firstIndex + c.indexCount;
      EXPECT_LE(c.indexCount / 3, shading::kClusterTriangles);
      EXPECT_LE(c.vertexCount, shading::kClusterVertices);
      std::set<std::uint32_t> own(set.vertices.begin() + c.firstVertex,
                                  set.vertices.begin() + c.firstVertex + c.vertexCount);
      for (std::uint32_t i = c.firstIndex; i < c.firstIndex + c.indexCount; ++i) {
        EXPECT_TRUE(own.count(reordered[i])) << "a cluster lists every vertex of its triangles";
        float d = length(mesh.positions[reordered[i]] - c.centre);
        EXPECT_LE(d, c.radius * 1.0001f) << "the bounding sphere holds every vertex";
        Vec3 n = normalize(mesh.normals[reordered[i]]);
        EXPECT_LE(std::acos(std::clamp(dot(n, c.normals.axis), -1.0f, 1.0f)), c.normals.angle + 1e-4f)
            << "the normal cone holds every shading normal";
        EXPECT_LE(std::acos(std::clamp(dot(n, c.own.axis), -1.0f, 1.0f)), c.own.angle + 1e-4f)
            << "the cone of the vertex normals alone holds every shading normal";
      }
    }
    EXPECT_EQ(next, mesh.indices.size());
    EXPECT_GE(set.clusters.size(), mesh.indices.size() / 3 / shading::kClusterTriangles);
  }
}

class ClusterTier : public OffscreenTest {
 protected:
  ClusterTier() : OffscreenTest(kSize, kSize) {}
  void SetUp() override {
    OffscreenTest::SetUp();
    // Two closed curved meshes and a flat floor: at uniform levels 8 and 16 every visible cluster
    // of the spheres needs more than level 1 for its diffuse term; the floor under a directional
    // light (view(), kFloor) needs none, and only its clusters around the highlight are patches.
    // And a faceted sphere, whose every edge is a crease (creases.hpp): where a plain cluster meets
    // a patch cluster at a crease, only the crease flags keep the patch side at level 1.
    for (MeshData data : {io::makeIcosphere(3), io::makeUvSphere(48, 24), io::makePlane(48, 3.0f),
                          facetedMesh(io::makeIcosphere(3))}) {
      auto m = Mesh::create(context(), data);
      ASSERT_TRUE(m) << m.error();
      triangles.push_back(data.indices.size() / 3);
      meshes.push_back(std::make_unique<Mesh>(std::move(m).value()));
    }
  }
  static constexpr std::size_t kFloor = 2;
  // Two lights and a sharp highlight: some clusters hold a highlight, most cannot. The floor is lit
  // by one directional light whose mirror image the eye sees near the floor's centre.
  View view(std::size_t mesh = 0) const {
    View v{orbitCamera(30, 25, 3.2f, kSize, kSize), testLights(2), Material{}};
    v.material.shininess = 128;
    if (mesh == kFloor) {
      Light sun;
      sun.type = LightType::Directional;
      const float az = 30 * 3.14159265f / 180, el = 25 * 3.14159265f / 180;
      sun.direction = {std::cos(el) * std::sin(az), -std::sin(el), std::cos(el) * std::cos(az)};
      v.lights = {sun};
    }
    return v;
  }
  Frame draw(std::size_t mesh, Config c, bool clusters, bool parity = false) {
    c.clusters = clusters;
    if (parity) c.extraDefines.push_back("FDPHONG_PARITY_OFFSET " + std::to_string(kOffset));
    return renderFrame(c, view(mesh), *meshes[mesh], *target, {0, 0, 0});
  }
  static std::vector<NamedConfig> configs() {
    std::vector<NamedConfig> out;
    for (int level : {2, 3, 4, 8, 16}) out.push_back({"L" + std::to_string(level), subdivisionConfig(level)});
    // (At target 1 every cluster of these meshes needs level 2 by its diffuse bound: nothing plain.)
    for (float target : {2.0f, 4.0f, 8.0f})
      out.push_back({"adaptive e" + std::to_string(int(target)), adaptiveConfig(target)});
    return out;
  }
  std::vector<std::unique_ptr<Mesh>> meshes;
  std::vector<std::size_t> triangles;
};

// The CPU's bounds and the control stage mostly agree that a plain cluster's boundary edges are at
// level 1 anyway; the test build FDPHONG_TEST_MIN_EDGE_LEVEL 2 makes the control stage ask for level
// 2 on every edge, so only the plain flags keep the shared edges watertight (without them: cracks,
// scripts/mutants plain-edges-not-kept).
TEST_F(ClusterTier, PlainAndPatchClustersMeetWithoutCracks) {
  std::vector<NamedConfig> all = configs();
  for (const NamedConfig& c : configs()) {
    NamedConfig forced = c;
    forced.name += " (every other edge at level 2 or more)";
    forced.config.extraDefines = {"FDPHONG_TEST_MIN_EDGE_LEVEL 2"};
    all.push_back(forced);
  }
  for (const NamedConfig& c : all) {
    int meeting = 0;  // meshes on which plain and patch clusters meet in this configuration
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const Image coverage = draw(m, subdivisionConfig(1), false).image;
      Frame f = draw(m, c.config, true, true);
      ASSERT_TRUE(f.status) << f.status.error();
      meeting += f.stats.clustersPlain > 0 && f.stats.clustersPatch > 0;
      long cracks = crackPixels(coverage, f.image, kOffset + 1);
      if (cracks)
        (void)writePng(outputDirectory() + "/cluster-crack-" + std::to_string(m) + "-" + c.name + ".png", f.image);
      EXPECT_EQ(cracks, 0) << "mesh " << m << " " << c.name << ": crack pixels where plain and patch clusters meet";
    }
    EXPECT_GT(meeting, 0) << c.name << ": the test needs a mesh with plain clusters beside patch clusters";
  }
}

TEST_F(ClusterTier, CountsAddUp) {
  for (std::size_t m = 0; m < meshes.size(); ++m)
    for (const NamedConfig& c : configs()) {
      Frame on = draw(m, c.config, true);
      Frame off = draw(m, c.config, false);
      ASSERT_TRUE(on.status && off.status);
      const Stats& s = on.stats;
      if (m != kFloor) {
        EXPECT_GT(s.clustersCulled, 0u) << "a closed mesh turns some clusters away from the eye";
      }
      EXPECT_LE(s.patches, off.stats.patches);
      EXPECT_EQ(off.stats.clustersCulled + off.stats.clustersPlain + off.stats.clustersPatch, 0u);
      // Every patch that reaches the control stage is counted once; plain clusters never reach it.
      EXPECT_EQ(s.patchesCulledBackFace + s.patchesCulledFrustum + s.patchesWhole + s.patchesSubdivided, s.patches);
    }
  // Uniform level 1: every cluster that is not culled is plain, nothing enters the patch path.
  Frame one = draw(0, subdivisionConfig(1), true);
  EXPECT_EQ(one.stats.clustersPatch, 0u);
  EXPECT_EQ(one.stats.patches, 0u);
  EXPECT_GT(one.stats.clustersPlain, 0u);
}

TEST_F(ClusterTier, NoQualityLostAgainstThePathWithoutTheTier) {
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Image reference = draw(m, phongConfig(), false).image;
    for (const NamedConfig& c : configs()) {
      const Frame on = draw(m, c.config, true), off = draw(m, c.config, false);
      const ImageComparison a = compareImages(reference, on.image), b = compareImages(reference, off.image);
      // 0.1 dB: the bound; the tier only removes work the bounds prove invisible.
      EXPECT_GE(a.psnr, b.psnr - 0.1) << "mesh " << m << " " << c.name << ": " << a.psnr << " dB with the tier, "
                                      << b.psnr << " dB without";
      EXPECT_EQ(coveredPixels(on.image), coveredPixels(off.image)) << "mesh " << m << " " << c.name;
    }
  }
}

// One mesh drawn half plain, half patch, against goldens: a UV sphere of 96 x 48 segments (9216
// triangles, about 80 clusters) under two lights placed so that about half of the visible clusters
// can hold a highlight. Each of plain and patch is at least a third of the clusters drawn, the image
// matches its golden (exact on the recording renderer; elsewhere the golden tests' tolerance), and
// it is the image of the path without the tier within 1/255 per channel (a plain cluster is Gouraud
// in the vertex stage, the same cluster as level-1 patches is Gouraud in the evaluation stage), and
// under the parity detector it has 0 crack pixels.
TEST_F(ClusterTier, HalfPlainHalfPatchMatchesItsGoldens) {
  auto mesh = Mesh::create(context(), io::makeUvSphere(96, 48));
  ASSERT_TRUE(mesh) << mesh.error();
  View v = view();
  v.lights = testLights(3);
  v.lights[0].position = {2.5f, 3.0f, 3.0f};
  v.lights[1].position = {-3.0f, -1.0f, 2.5f};
  v.lights[2].position = {1.0f, -3.0f, 1.0f};
  v.material.shininess = 24;
  Config one = subdivisionConfig(1);
  one.clusters = false;
  const Image coverage = renderFrame(one, v, *mesh, *target, {0, 0, 0}).image;
  for (const NamedConfig& c :
       {NamedConfig{"L4", subdivisionConfig(4)}, NamedConfig{"adaptive-e1", adaptiveConfig(1)}}) {
    Config on = c.config, off = c.config;
    on.clusters = true;
    off.clusters = false;
    const Frame a = renderFrame(on, v, *mesh, *target, {0, 0, 0});
    const Frame b = renderFrame(off, v, *mesh, *target, {0, 0, 0});
    ASSERT_TRUE(a.status && b.status) << c.name;
    const std::uint64_t drawn = std::uint64_t(a.stats.clustersPlain) + a.stats.clustersPatch;
    EXPECT_GE(3 * std::uint64_t(a.stats.clustersPlain), drawn)
        << c.name << ": at least a third of the clusters drawn plain";
    EXPECT_GE(3 * std::uint64_t(a.stats.clustersPatch), drawn) << c.name << ": at least a third of them patches";
    // The golden tests' thresholds (golden_test.cpp): exact on the recording renderer.
    EXPECT_TRUE(matchesGolden("clusters-half-plain-" + c.name, a.image, GoldenTolerance{3, 0.003, 24})) << c.name;
    EXPECT_EQ(pixelsOverTolerance(a.image, b.image, 1), 0)
        << c.name << ": the tier changed the image by more than 1/255";
    EXPECT_GT(pixelsOverTolerance(a.image, renderFrame(gouraudConfig(), v, *mesh, *target, {0, 0, 0}).image, 8), 100)
        << c.name << ": the patch half is subdivided (not Gouraud's image)";
    Config parity = on;
    parity.extraDefines.push_back("FDPHONG_PARITY_OFFSET " + std::to_string(kOffset));
    EXPECT_EQ(crackPixels(coverage, renderFrame(parity, v, *mesh, *target, {0, 0, 0}).image, kOffset + 1), 0) << c.name;
  }
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
