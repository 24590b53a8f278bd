// Exact pipeline-statistics counts of one patch at every uniform level, for both patterns, and
// the lattice's non-degenerate triangles from transform feedback. Pipeline statistics are exact on
// Mesa's llvmpipe (docs/testing.md); primitives generated are exact on every implementation.
#include "gl_fixture.hpp"

#include <fdphong/image_io.hpp>

#include <cstring>

namespace fdphong::testing {
namespace {

// GL's triangle domain at inner = outer = L (concentric rings).
std::uint64_t nativePrimitives(int L) { return L % 2 == 0 ? 3ull * L * L / 2 : (3ull * L * L - 1) / 2; }
std::uint64_t nativeInvocations(int L) {
  std::uint64_t h = std::uint64_t(L / 2);
  return L % 2 == 0 ? 3 * h * (h + 1) + 1 : 3 * (h + 1) * (h + 1);
}

MeshData oneTriangle() {
  MeshData m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  m.normals = {{-0.3f, -0.3f, 1}, {0.3f, -0.3f, 1}, {0, 0.4f, 1}};
  m.texCoords = {{0, 0}, {1, 0}, {0.5f, 1}};
  m.indices = {0, 1, 2};
  return m;
}

class TessellationCounts : public ::testing::Test {
 protected:
  void SetUp() override {
    auto m = Mesh::create(context(), oneTriangle());
    ASSERT_TRUE(m) << m.error();
    mesh = std::make_unique<Mesh>(std::move(m).value());
    auto t = OffscreenTarget::create(context(), 64, 64);
    ASSERT_TRUE(t) << t.error();
    target = std::make_unique<OffscreenTarget>(std::move(t).value());
  }
  Config subdivision(int level, TessellationPattern pattern) {
    Config c;
    c.mode = ShadingMode::Subdivision;
    c.level = level;
    c.pattern = pattern;
    c.hTest = false;  // every edge at the level: this is about the tessellator, not the filter
    c.clusters = false;  // nor the cluster tier (the one triangle would be a plain cluster at level 1)
    return c;
  }
  Renderer makeRenderer(const Config& c) {
    auto r = Renderer::create(context(), c);
    EXPECT_TRUE(r) << r.error();
    r->setCamera(orbitCamera(0, 0, 4, 64, 64));
    EXPECT_TRUE(r->setLights(testLights(1)));
    return std::move(r).value();
  }
  std::unique_ptr<Mesh> mesh;
  std::unique_ptr<OffscreenTarget> target;
};

TEST_F(TessellationCounts, NativeTriangleDomainEveryLevel) {
  Renderer renderer = makeRenderer(subdivision(1, TessellationPattern::Native));
  bool llvmpipe = context().info().softwareRenderer;
  for (int L = 1; L <= context().info().maxTessGenLevel && L <= 64; ++L) {
    Config c = subdivision(L, TessellationPattern::Native);
    ASSERT_TRUE(renderer.setConfig(c));
    target->clear({0, 0, 0});
    ASSERT_TRUE(renderer.draw(*mesh));
    const Stats& s = renderer.stats();
    EXPECT_EQ(s.patches, 1u);
    EXPECT_EQ(s.primitivesGenerated, nativePrimitives(L)) << "level " << L;
    ASSERT_TRUE(s.invocationsMeasured) << "ARB_pipeline_statistics_query missing on " << context().info().renderer;
    if (llvmpipe)
      EXPECT_EQ(s.evaluationInvocations, nativeInvocations(L)) << "level " << L;
    else
      EXPECT_GE(s.evaluationInvocations, nativeInvocations(L)) << "level " << L;
    EXPECT_EQ(s.patchesSubdivided + s.patchesWhole, 1u);
  }
}

// Each draw measures into its own slot (statistics_queries.hpp) and nothing is read until stats():
// after many unread draws - more than the ring's slots, of different levels - stats() is the last
// draw's, not an older slot's, and reading it twice gives the same.
TEST_F(TessellationCounts, StatsAreTheLastDrawsAfterManyUnreadDraws) {
  Renderer renderer = makeRenderer(subdivision(1, TessellationPattern::Native));
  target->clear({0, 0, 0});
  for (int draws : {1, 3, 63, 64, 65, 150}) {
    int lastLevel = 0;
    for (int d = 0; d < draws; ++d) {
      lastLevel = 1 + (d * 7 + draws) % 16;
      ASSERT_TRUE(renderer.setConfig(subdivision(lastLevel, TessellationPattern::Native)));
      Status drawn = renderer.draw(*mesh);
      ASSERT_TRUE(drawn) << drawn.error() << " (draw " << d << " of " << draws << ")";
    }
    const Stats first = renderer.stats();
    EXPECT_EQ(first.primitivesGenerated, nativePrimitives(lastLevel)) << draws << " draws, last at level " << lastLevel;
    EXPECT_EQ(first.evaluationInvocations, nativeInvocations(lastLevel)) << draws << " draws";
    EXPECT_EQ(first.patchesSubdivided + first.patchesWhole, 1u);
    EXPECT_EQ(renderer.stats().primitivesGenerated, first.primitivesGenerated);
  }
}

TEST_F(TessellationCounts, KnownValuesOfTheTriangleDomain) {
  // The table of docs/paper-mapping.md, measured once by hand: guards the formulas above.
  const std::uint64_t primitives[] = {1, 6, 13, 24, 37, 54, 73, 96};
  const std::uint64_t invocations[] = {3, 7, 12, 19, 27, 37, 48, 61};
  for (int L = 1; L <= 8; ++L) {
    EXPECT_EQ(nativePrimitives(L), primitives[L - 1]);
    EXPECT_EQ(nativeInvocations(L), invocations[L - 1]);
  }
}

TEST_F(TessellationCounts, LatticeQuadDomainEveryLevel) {
  Renderer renderer = makeRenderer(subdivision(1, TessellationPattern::Lattice));
  bool llvmpipe = context().info().softwareRenderer;
  for (int L = 1; L <= context().info().maxTessGenLevel && L <= 64; ++L) {
    ASSERT_TRUE(renderer.setConfig(subdivision(L, TessellationPattern::Lattice)));
    target->clear({0, 0, 0});
    ASSERT_TRUE(renderer.draw(*mesh));
    const Stats& s = renderer.stats();
    std::uint64_t l = std::uint64_t(L);
    EXPECT_EQ(s.primitivesGenerated, 2 * l * l) << "level " << L;
    if (llvmpipe)
      EXPECT_EQ(s.evaluationInvocations, (l + 1) * (l + 1)) << "level " << L;
    else
      EXPECT_GE(s.evaluationInvocations, (l + 1) * (l + 1)) << "level " << L;
  }
}

bool same(const Vec4& a, const Vec4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST_F(TessellationCounts, LatticeHasExactlyLSquaredNonDegenerateTriangles) {
  Renderer renderer = makeRenderer(subdivision(1, TessellationPattern::Lattice));
  for (int L : {1, 2, 3, 4, 5, 8, 13, 16, 31, 32, 64}) {
    ASSERT_TRUE(renderer.setConfig(subdivision(L, TessellationPattern::Lattice)));
    target->bind();
    auto captured = renderer.capture(*mesh);
    ASSERT_TRUE(captured) << captured.error();
    ASSERT_EQ(captured->size(), std::size_t(6) * std::size_t(L) * std::size_t(L));
    std::size_t proper = 0;
    for (std::size_t i = 0; i < captured->size(); i += 3) {
      const Vec4 &a = (*captured)[i].clip, &b = (*captured)[i + 1].clip, &c = (*captured)[i + 2].clip;
      if (!same(a, b) && !same(b, c) && !same(a, c)) ++proper;
    }
    EXPECT_EQ(proper, std::size_t(L) * std::size_t(L)) << "level " << L;
  }
}

TEST_F(TessellationCounts, NativeCaptureMatchesStatistics) {
  Renderer renderer = makeRenderer(subdivision(7, TessellationPattern::Native));
  target->bind();
  auto captured = renderer.capture(*mesh);
  ASSERT_TRUE(captured) << captured.error();
  EXPECT_EQ(captured->size(), 3 * nativePrimitives(7));
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
