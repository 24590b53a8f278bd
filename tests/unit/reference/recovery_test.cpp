// The recovery scheme (§II, Fig. 7) against the naive forward difference.
#include <fdphong/reference/recovery.hpp>
#include <fdphong/reference/stress.hpp>
#include <fdphong/reference/subdivision.hpp>

#include <gtest/gtest.h>

#include <map>

namespace ref = fdphong::reference;
using ref::Arithmetic;

namespace {

ref::ScreenTriangle sample() { return ref::ScreenTriangle{{{{1.3, 2.7}, {30.9, 7.15}, {12.4, 29.6}}}}; }

/// Key of an edge function up to sign, and the sign.
std::pair<std::array<long long, 3>, int> lineKey(const ref::EdgeFunction& e) {
  const bool positive = e.a > 0 || (e.a == 0 && e.b > 0);
  const ref::EdgeFunction p = positive ? e : e.negated();
  // Fold the 128-bit values to 64 bits for a map key (collisions would only weaken the test).
  auto fold = [](ref::Int128 v) { return (long long)(v ^ (v >> 64)); };
  return {{fold(p.a), fold(p.b), fold(p.c)}, positive ? 1 : -1};
}

}  // namespace

TEST(Recovery, HalvingEqualsForwardDifferences) {
  const auto grid = ref::toGridPoints(ref::roundToFormat(sample(), Arithmetic::Fixed24_8));
  for (int level = 1; level <= 64; level *= 2) {
    const auto a = ref::deriveRecoveryEdges(grid, level);
    const auto b = ref::deriveRecoveryEdgesByHalving(grid, level);
    ASSERT_EQ(a.orientation, b.orientation);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_TRUE(a.constants[k] == b.constants[k]) << level << " family " << k;
  }
}

TEST(Recovery, Figure7AtLevel2) {
  // In the paper's unscaled form the level-2 constants are C/2 on the parent's lines and
  // C/2 + DC2 = C/2 - A2/4 on the new middle lines; here they are kept times L^2 = 4.
  const auto grid = ref::toGridPoints(sample());
  const auto e = ref::deriveRecoveryEdges(grid, 2);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(e.constants[k][0], 4 * e.parentEdges[k].c / 2);
    EXPECT_EQ(e.constants[k][1], 4 * e.parentEdges[k].c / 2 - e.doubleArea);
  }
}

TEST(Recovery, EveryLineIsZeroOnItsLatticePoints) {
  // L * F(k, m) at L * P(i, j) (integer grid coordinates) is exactly zero on the line.
  const auto grid = ref::toGridPoints(ref::roundToFormat(sample(), Arithmetic::Float16));
  const int L = 12;
  const auto e = ref::deriveRecoveryEdges(grid, L);
  for (int i = 0; i <= L; ++i) {
    for (int j = 0; j <= i; ++j) {
      const ref::Int128 x = ref::Int128(L) * grid[0].x + ref::Int128(i) * (grid[1].x - grid[0].x) +
                            ref::Int128(j) * (grid[2].x - grid[1].x);
      const ref::Int128 y = ref::Int128(L) * grid[0].y + ref::Int128(i) * (grid[1].y - grid[0].y) +
                            ref::Int128(j) * (grid[2].y - grid[1].y);
      auto scaled = [&](ref::EdgeFamily family, int m) {
        const ref::EdgeFunction f = e.line(family, m);
        return f.a * x + f.b * y + ref::Int128(L) * f.c;
      };
      EXPECT_TRUE(scaled(ref::EdgeFamily::AB, j) == 0) << i << "," << j;
      EXPECT_TRUE(scaled(ref::EdgeFamily::BC, L - i) == 0) << i << "," << j;
      EXPECT_TRUE(scaled(ref::EdgeFamily::CA, i - j) == 0) << i << "," << j;
    }
  }
}

TEST(Recovery, InteriorEdgesAreUsedWithBothSignsExactly) {
  const auto grid = ref::toGridPoints(sample());
  for (int L : {2, 3, 8}) {
    const auto subs = ref::recoveredSubTriangleEdges(ref::deriveRecoveryEdges(grid, L));
    ASSERT_EQ(subs.size(), std::size_t(L * L));
    std::map<std::array<long long, 3>, std::array<int, 2>> uses;  // [negative, positive]
    for (const auto& t : subs) {
      for (const auto& edge : t) {
        const auto [key, sign] = lineKey(edge);
        uses[key][sign > 0 ? 1 : 0] += 1;
      }
    }
    // 3L lines; the L segments of each interior line are shared: L uses with each sign.
    int boundary = 0, interior = 0;
    for (const auto& [key, count] : uses) {
      const int total = count[0] + count[1];
      if (count[0] == 0 || count[1] == 0) {
        ++boundary;
        EXPECT_EQ(total, L);  // a parent edge: L segments, one sign
      } else {
        ++interior;
        EXPECT_EQ(count[0], count[1]);
      }
    }
    EXPECT_EQ(boundary, 3);
    EXPECT_EQ(interior, 3 * (L - 1));
  }
}

TEST(Recovery, NoLostNoDoubleForEveryLevelAndArithmetic) {
  const ref::RasterWindow w{32, 32, 4};
  const std::vector<ref::ScreenTriangle> pair = {ref::ScreenTriangle{{{{-2.2, 3.1}, {20.05, -4.4}, {30.3, 28.8}}}},
                                                 ref::ScreenTriangle{{{{30.3, 28.8}, {1.7, 33.3}, {-2.2, 3.1}}}}};
  for (Arithmetic a : ref::kAllArithmetics) {
    std::vector<ref::ScreenTriangle> parents;
    for (const auto& p : pair) parents.push_back(ref::roundToFormat(p, a));
    for (int L = 1; L <= 64; ++L) {
      const auto c = ref::rasterizeSubdivided(parents, L, a, ref::StressScheme::Recovery, w);
      EXPECT_GT(c.inside, 500u);
      EXPECT_EQ(c.lost, 0u) << ref::arithmeticName(a) << " L=" << L;
      EXPECT_EQ(c.doubleHits, 0u) << ref::arithmeticName(a) << " L=" << L;
      EXPECT_EQ(c.spill, 0u) << ref::arithmeticName(a) << " L=" << L;
    }
  }
}

TEST(Recovery, LevelOneIsTheParent) {
  const ref::RasterWindow w{32, 32, 8};
  const auto parent = ref::roundToFormat(sample(), Arithmetic::Float32);
  const auto subs = ref::recoveredSubTriangles(parent, 1);
  ASSERT_EQ(subs.size(), 1u);
  EXPECT_EQ(ref::coveredPixels(subs[0], w),
            ref::coveredPixels(ref::EdgeTriangle::fromVertices(ref::toGridPoints(parent)), w));
}

TEST(NaiveForwardDifference, SharedVerticesDisagreeInFloat) {
  // U(i, j)'s third vertex (W + dy) + dx and D(i, j)'s second (W + dx) + dy are the same
  // lattice point reached along two paths: in binary16 they differ (the paper's A and A').
  const auto parent = ref::roundToFormat(sample(), Arithmetic::Float16);
  const int L = 7;
  const auto subs = ref::naiveForwardDifferenceSubTriangles(parent, L, Arithmetic::Float16);
  ASSERT_EQ(subs.size(), std::size_t(L * L));
  const auto lattice = ref::latticeTriangles(L);
  int mismatches = 0;
  for (std::size_t t = 0; t + 1 < subs.size(); ++t) {
    if (lattice[t + 1][1] == lattice[t][2] && lattice[t + 1][0] == lattice[t][0]) {  // U(i,j) then D(i,j)
      mismatches += subs[t].v[2] != subs[t + 1].v[1];
    }
  }
  EXPECT_GT(mismatches, 0);
  // In fixed point every path gives the same lattice point.
  const auto fixedParent = ref::roundToFormat(sample(), Arithmetic::Fixed16_16);
  const auto fixed = ref::naiveForwardDifferenceSubTriangles(fixedParent, L, Arithmetic::Fixed16_16);
  for (std::size_t t = 0; t + 1 < fixed.size(); ++t) {
    if (lattice[t + 1][1] == lattice[t][2] && lattice[t + 1][0] == lattice[t][0]) {
      EXPECT_EQ(fixed[t].v[2], fixed[t + 1].v[1]);
    }
  }
}

TEST(NaiveForwardDifference, ShowsTheAnomaly) {
  const ref::RasterWindow w{32, 32, 4};
  const std::vector<ref::ScreenTriangle> pair = {ref::ScreenTriangle{{{{-2.2, 3.1}, {20.05, -4.4}, {30.3, 28.8}}}},
                                                 ref::ScreenTriangle{{{{30.3, 28.8}, {1.7, 33.3}, {-2.2, 3.1}}}}};
  std::uint64_t lost = 0, doubles = 0;
  for (int L = 1; L <= 64; ++L) {
    std::vector<ref::ScreenTriangle> parents;
    for (const auto& p : pair) parents.push_back(ref::roundToFormat(p, Arithmetic::Float16));
    const auto c = ref::rasterizeSubdivided(parents, L, Arithmetic::Float16, ref::StressScheme::Naive, w);
    lost += c.lost;
    doubles += c.doubleHits;
  }
  EXPECT_GT(lost, 0u);
  EXPECT_GT(doubles, 0u);
}
