// Watertightness, after Khronos dEQP's common-edge test: a test build of the evaluation stage
// moves every generated vertex whose position bits have odd parity FDPHONG_PARITY_OFFSET pixels
// to the right. Two patches that disagree by a single bit on a shared vertex then open a visible
// crack, which shows the background through a closed mesh (back faces are culled). With recovery:
// 0 crack pixels at every level; without it (naive forward differences, the paper's Fig. 3
// anomaly) the detector must find cracks.
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "shading/creases.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <array>
#include <map>
#include <set>
#include <string>

namespace fdphong::testing {
namespace {

constexpr int kSize = 200;
constexpr int kOffset = 3;  // pixels; the crack test erodes the coverage by kOffset + 1

struct Closed {
  const char* name;
  MeshData mesh;
  float elevation;  // degrees; the torus is seen from high above so that the background through its
      // hole is a wide disc: a thin sliver of background behind a fold would move with
      // the parity offset itself and read as a crack.
};

std::vector<Closed> closedMeshes() {
  return {{"icosphere", io::makeIcosphere(1), 20},  // welded
          {"torus", io::makeTorus(16, 8), 70},  // unwelded seams (same positions, other indices)
          {"uvsphere", io::makeUvSphere(12, 6), 20},  // unwelded seam and poles
          {"faceted icosphere", facetedMesh(io::makeIcosphere(1)), 20},  // every edge a crease
          {"capped cylinder", cappedCylinder(12), 35},  // creased rims
          {"octant-creased sphere", octantCreasedSphere(16, 8), 20}};  // four creases at a vertex
}

class Watertight : public OffscreenTest {
 protected:
  Watertight() : OffscreenTest(kSize, kSize) {}
  Image draw(const Mesh& mesh, Config c, bool parity, float elevation) {
    if (parity) c.extraDefines = {"FDPHONG_PARITY_OFFSET " + std::to_string(kOffset)};
    const View view{orbitCamera(30, elevation, 3.0f, kSize, kSize), testLights(2), Material{}};
    return renderFrame(c, view, mesh, *target, {0, 0, 0}).image;
  }
  static Config uniform(int level, TessellationPattern pattern, bool recovery) {
    Config c = subdivisionConfig(level, pattern);
    c.recovery = recovery;
    c.hTest = false;
    return c;
  }
  // A closed mesh on the GPU with its coverage: the level-1 render without the parity offset,
  // inside which no render of the mesh may show the background.
  struct Uploaded {
    Closed closed;
    Mesh mesh;
    Image coverage;
  };
  std::vector<Uploaded> uploaded() {
    std::vector<Uploaded> out;
    for (Closed& closed : closedMeshes()) {
      auto mesh = Mesh::create(context(), closed.mesh);
      EXPECT_TRUE(mesh) << closed.name << ": " << mesh.error();
      if (!mesh) continue;
      Image coverage = draw(*mesh, uniform(1, TessellationPattern::Native, true), false, closed.elevation);
      out.push_back({std::move(closed), std::move(mesh).value(), std::move(coverage)});
    }
    return out;
  }
  // `c` with every odd-parity vertex moved (the dEQP-style crack detector).
  Image drawShifted(const Uploaded& m, const Config& c) { return draw(m.mesh, c, true, m.closed.elevation); }
};

constexpr TessellationPattern kPatterns[] = {TessellationPattern::Native, TessellationPattern::Lattice};

// Every crease of the creased closed meshes is found from both of its ends, in every triangle on
// either side, and no other edge is (the control stage's test, subdivision.tesc); the octant-creased
// sphere's vertices with four creases get copies, so the crack checks below cover that path.
TEST(Creases, EachCreaseIsSeenFromBothEndsAndNoOtherEdgeIs) {
  for (const Closed& closed : closedMeshes()) {
    shading::CreaseSplit split;
    const bool creased = shading::splitAtCreases(closed.mesh, split);
    const bool expected = std::string(closed.name).find("crease") != std::string::npos ||
                          std::string(closed.name) == "faceted icosphere" ||
                          std::string(closed.name) == "capped cylinder";
    ASSERT_EQ(creased, expected) << closed.name;
    if (!creased) continue;
    const MeshData& m = split.mesh;
    // Each edge's normal pairs by its positions (as in creases.cpp, by the bits).
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::set<std::array<float, 6>>> pairs;
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
      for (int k = 0; k < 3; ++k) {
        std::uint32_t a = m.indices[t + std::size_t(k)], b = m.indices[t + std::size_t((k + 1) % 3)];
        if (split.key[a] > split.key[b]) std::swap(a, b);
        const Vec3 &na = m.normals[a], &nb = m.normals[b];
        pairs[{split.key[a], split.key[b]}].insert({na.x, na.y, na.z, nb.x, nb.y, nb.z});
      }
    std::size_t creases = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = m.indices[t + std::size_t(k)], b = m.indices[t + std::size_t((k + 1) % 3)];
        const bool crease = pairs[{std::min(split.key[a], split.key[b]), std::max(split.key[a], split.key[b])}].size() > 1;
        const shading::CreaseEntry* atA = shading::creaseToward(split.entries[a], split.key[b]);
        const shading::CreaseEntry* atB = shading::creaseToward(split.entries[b], split.key[a]);
        EXPECT_EQ(atA != nullptr, crease) << closed.name << ", triangle " << t / 3;
        EXPECT_EQ(atB != nullptr, crease) << closed.name << ", triangle " << t / 3;
        creases += crease;
      }
    EXPECT_GT(creases, 0u) << closed.name;
    if (std::string(closed.name) == "octant-creased sphere") {
      EXPECT_GT(m.positions.size(), closed.mesh.positions.size()) << "vertices with four creases get copies";
    }
  }
}

TEST_F(Watertight, RecoveryIsCrackFreeAtEveryLevel) {
  for (const Uploaded& m : uploaded()) {
    const Closed& closed = m.closed;
    for (auto pattern : kPatterns) {
      long total = 0;
      for (int level = 1; level <= 64; ++level) {
        Image image = drawShifted(m, uniform(level, pattern, true));
        long cracks = crackPixels(m.coverage, image, kOffset + 1);
        total += cracks;
        if (cracks) {
          (void)writePng(outputDirectory() + "/crack-" + closed.name + "-" + patternName(pattern) + "-" +
                             std::to_string(level) + ".png",
                         image);
          ADD_FAILURE() << closed.name << " " << patternName(pattern) << " level " << level << ": " << cracks
                        << " crack pixels with recovery (picture in " << outputDirectory() << ")";
        }
      }
      EXPECT_EQ(total, 0) << closed.name << " " << patternName(pattern);
    }
    // The default filters (H-test on): per-edge levels 1 or L on the native pattern; the lattice
    // must ignore the H-test, since it cannot take different levels per edge.
    for (auto pattern : kPatterns)
      for (int level : {2, 5, 8, 16, 33}) {
        Config c = uniform(level, pattern, true);
        c.hTest = true;
        Image image = drawShifted(m, c);
        EXPECT_EQ(crackPixels(m.coverage, image, kOffset + 1), 0)
            << closed.name << " " << patternName(pattern) << " level " << level << " with the H-test";
      }
    // Adaptive levels: per-edge levels that differ from patch to patch.
    for (float errorTarget : {0.5f, 2.0f, 8.0f}) {
      Image image = drawShifted(m, adaptiveConfig(errorTarget));
      EXPECT_EQ(crackPixels(m.coverage, image, kOffset + 1), 0) << closed.name << " adaptive, target " << errorTarget;
    }
  }
}

// Two objects of one closed sphere, split along a ring of its edges, each with its own vertices
// (as a file's two objects have them) and its own material: a shiny one, whose patches ask the
// ring for the uniform level, and a matte one, whose patches ask for less. The two draws meet
// without a crack only because io::markSharedEdges marks the ring (MeshData::seams) and both keep
// it at level 1; the same meshes unmarked must crack, or the test could not see it.
MeshData half(const MeshData& whole, bool upper) {
  MeshData out;
  std::vector<std::uint32_t> remap(whole.positions.size(), ~0u);
  for (std::size_t t = 0; t + 2 < whole.indices.size(); t += 3) {
    float y = 0;
    for (int c = 0; c < 3; ++c) y += whole.positions[whole.indices[t + std::size_t(c)]].y;
    if ((y > 0.1f) != upper) continue;
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = whole.indices[t + std::size_t(c)];
      if (remap[v] == ~0u) {
        remap[v] = std::uint32_t(out.positions.size());
        out.positions.push_back(whole.positions[v]);
        out.normals.push_back(whole.normals[v]);
      }
      out.indices.push_back(remap[v]);
    }
  }
  return out;
}

TEST_F(Watertight, ObjectsThatShareEdgesMeetWithoutACrack) {
  io::Scene scene;
  const MeshData sphere = io::makeIcosphere(2);
  for (bool upper : {true, false}) {
    io::SceneObject o;
    o.mesh = half(sphere, upper);
    o.material.specular = upper ? Vec3{1, 1, 1} : Vec3{0, 0, 0};
    o.material.shininess = 64;
    o.material.diffuse = upper ? Vec3{0.8f, 0.8f, 0.8f} : Vec3{0.3f, 0.5f, 0.9f};
    scene.objects.push_back(std::move(o));
  }
  io::markSharedEdges(scene);
  ASSERT_FALSE(scene.objects[0].mesh.seams.empty());
  ASSERT_FALSE(scene.objects[1].mesh.seams.empty());
  struct Pair {
    std::vector<Mesh> meshes;
  } marked, unmarked;
  for (const io::SceneObject& o : scene.objects) {
    MeshData plain = o.mesh;
    plain.seams.clear();
    auto a = Mesh::create(context(), o.mesh);
    auto b = Mesh::create(context(), plain);
    ASSERT_TRUE(a && b);
    marked.meshes.push_back(std::move(a).value());
    unmarked.meshes.push_back(std::move(b).value());
  }
  const Camera camera = orbitCamera(30, 10, 3.0f, kSize, kSize);  // the ring crosses the view
  const auto draw = [&](const Pair& pair, Config c, bool parity) {
    if (parity) c.extraDefines = {"FDPHONG_PARITY_OFFSET " + std::to_string(kOffset)};
    auto renderer = Renderer::create(context(), c);
    EXPECT_TRUE(renderer) << renderer.error();
    if (!renderer) return Image();
    renderer->setCamera(camera);
    EXPECT_TRUE(renderer->setLights(testLights(2)));
    target->clear({0, 0, 0}, 0.0f);
    for (std::size_t i = 0; i < pair.meshes.size(); ++i) {
      EXPECT_TRUE(renderer->setMaterial(scene.objects[i].material));
      Status s = renderer->draw(pair.meshes[i]);
      EXPECT_TRUE(s) << s.error();
    }
    return target->read();
  };
  const Image coverage = draw(marked, uniform(1, TessellationPattern::Native, true), false);
  std::vector<NamedConfig> configs;
  for (int level : {2, 5, 8, 16, 33, 64}) {
    Config c = uniform(level, TessellationPattern::Native, true);
    c.hTest = true;
    configs.push_back({"L" + std::to_string(level) + " with the H-test", c});
  }
  for (float errorTarget : {0.5f, 2.0f, 8.0f})
    configs.push_back({"adaptive e" + std::to_string(int(errorTarget * 10)) + "/10", adaptiveConfig(errorTarget)});
  int unmarkedCracked = 0;
  std::string counts;
  for (const NamedConfig& c : configs) {
    EXPECT_EQ(crackPixels(coverage, draw(marked, c.config, true), kOffset + 1), 0) << c.name;
    const long cracks = crackPixels(coverage, draw(unmarked, c.config, true), kOffset + 1);
    counts += " " + c.name + ": " + std::to_string(cracks);
    unmarkedCracked += cracks > 0;
  }
  std::printf("two objects, seams unmarked: crack pixels%s\n", counts.c_str());
  // Unmarked, the two materials' levels differ on the ring at most settings (seen: 8 of 9 crack).
  EXPECT_GE(unmarkedCracked, 5) << counts;
}

TEST_F(Watertight, NaiveForwardDifferencesCrackAndTheDetectorSeesIt) {
  for (const Uploaded& m : uploaded()) {
    const Closed& closed = m.closed;
    for (auto pattern : kPatterns) {
      int cracked = 0;
      std::string counts;
      const int levels[] = {2, 3, 5, 8, 16, 33, 64};
      for (int level : levels) {
        Image image = drawShifted(m, uniform(level, pattern, false));
        long cracks = crackPixels(m.coverage, image, kOffset + 1);
        counts += " L" + std::to_string(level) + ":" + std::to_string(cracks);
        if (cracks > 0) ++cracked;
        if (level == 8)
          (void)writePng(outputDirectory() + "/naive-" + closed.name + "-" + patternName(pattern) + "-8.png", image);
      }
      std::printf("no recovery, %s %s: crack pixels%s\n", closed.name, patternName(pattern), counts.c_str());
      // Without recovery neighbours compute shared vertices from different corners: at least most
      // levels must show cracks (a level can be lucky when the bits happen to agree).
      EXPECT_GE(cracked, 5) << closed.name << " " << patternName(pattern) << ":" << counts;
    }
  }
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
