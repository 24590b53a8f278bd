// The edge-function rasterizer: fill rule, tiling, exactness.
#include <fdphong/reference/rasterizer.hpp>
#include <fdphong/reference/recovery.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace ref = fdphong::reference;

namespace {

ref::EdgeTriangle triangle(double x0, double y0, double x1, double y1, double x2, double y2) {
  return ref::EdgeTriangle::fromVertices({ref::GridPoint{ref::toGrid(x0), ref::toGrid(y0)},
                                          ref::GridPoint{ref::toGrid(x1), ref::toGrid(y1)},
                                          ref::GridPoint{ref::toGrid(x2), ref::toGrid(y2)}});
}

std::set<std::pair<int, int>> pixels(const ref::EdgeTriangle& t, const ref::RasterWindow& w) {
  std::set<std::pair<int, int>> s;
  for (const auto& p : ref::coveredPixels(t, w)) s.insert({p[0], p[1]});
  return s;
}

}  // namespace

TEST(EdgeFunction, ReversedEdgeIsExactlyOpposite) {
  const ref::GridPoint u{ref::toGrid(1.3), ref::toGrid(-7.25)}, v{ref::toGrid(1000.1), ref::toGrid(3.5)};
  EXPECT_EQ(ref::EdgeFunction::through(v, u), ref::EdgeFunction::through(u, v).negated());
  const ref::EdgeFunction e = ref::EdgeFunction::through(u, v);
  EXPECT_EQ(e.evaluate(u), 0);
  EXPECT_EQ(e.evaluate(v), 0);
  EXPECT_NE(e.ownsZero(), e.negated().ownsZero());
}

TEST(Rasterizer, TopLeftRuleOnPixelCentres) {
  // Legs along pixel centres x = 0.5 (left edge) and y = 0.5 (top edge), hypotenuse x + y = 5
  // through pixel centres too (a bottom-right edge): 1 + 2 + 3 + 4 = 10 pixels.
  const ref::RasterWindow w{16, 16, 4};
  const auto covered = pixels(triangle(0.5, 0.5, 4.5, 0.5, 0.5, 4.5), w);
  EXPECT_EQ(covered.size(), 10u);
  EXPECT_TRUE(covered.count({0, 0}));  // on the top and the left edge: owned
  EXPECT_TRUE(covered.count({3, 0}));
  EXPECT_FALSE(covered.count({4, 0}));  // a vertex on the right end: not owned
  EXPECT_FALSE(covered.count({2, 2}));  // on the hypotenuse: not owned
  // Winding does not matter.
  EXPECT_EQ(covered, pixels(triangle(0.5, 0.5, 0.5, 4.5, 4.5, 0.5), w));
  // The mirrored triangle (right and bottom legs) owns only the hypotenuse side.
  const auto mirrored = pixels(triangle(4.5, 4.5, 0.5, 4.5, 4.5, 0.5), w);
  // Centres with x + y >= 5 (its hypotenuse is a top-left edge) and x, y < 4.5 (right and bottom legs).
  EXPECT_EQ(mirrored.size(), 6u);
  for (const auto& p : mirrored) EXPECT_FALSE(covered.count(p));
  std::set<std::pair<int, int>> both = covered;
  both.insert(mirrored.begin(), mirrored.end());
  EXPECT_EQ(both.size(), 16u);  // together exactly the 4x4 block of centres in [0.5, 4.5)
  for (const auto& p : both) EXPECT_TRUE(p.first < 4 && p.second < 4);
}

TEST(Rasterizer, SharedDiagonalThroughCentresIsCoveredOnce) {
  const ref::RasterWindow w{12, 12, 4};
  for (auto corners : {std::array<double, 4>{0.5, 0.5, 8.5, 8.5}, std::array<double, 4>{0, 0, 10, 6}}) {
    const double x0 = corners[0], y0 = corners[1], x1 = corners[2], y1 = corners[3];
    const auto a = pixels(triangle(x0, y0, x1, y0, x1, y1), w);
    const auto b = pixels(triangle(x1, y1, x0, y1, x0, y0), w);
    for (const auto& p : a) EXPECT_FALSE(b.count(p));
    // Every pixel centre strictly inside the rectangle or on its top/left sides is covered once.
    for (int y = 0; y < 12; ++y) {
      for (int x = 0; x < 12; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        const bool inRect = cx >= x0 && cx < x1 && cy >= y0 && cy < y1;
        EXPECT_EQ(inRect, a.count({x, y}) + b.count({x, y}) == 1) << x << "," << y;
      }
    }
  }
}

TEST(Rasterizer, TileSizeDoesNotChangeCoverage) {
  const ref::EdgeTriangle t = triangle(-3.3, 2.1, 40.7, 9.9, 11.2, 37.05);
  const auto reference = pixels(t, ref::RasterWindow{48, 48, 1});
  EXPECT_GT(reference.size(), 300u);
  for (int tile : {2, 3, 4, 8, 16, 64}) {
    ref::RasterStats stats;
    std::set<std::pair<int, int>> s;
    ref::traverseTiles(
        t, ref::RasterWindow{48, 48, tile},
        [&](int x, int y) {
          s.insert({x, y});
        },
        &stats);
    EXPECT_EQ(s, reference) << tile;
    EXPECT_EQ(stats.pixelsCovered, reference.size());
    if (tile == 8) {
      EXPECT_GT(stats.tilesSkipped, 0u);
    }
  }
}

TEST(Rasterizer, DegenerateAndInsideOutTrianglesCoverNothing) {
  const ref::RasterWindow w{16, 16, 4};
  EXPECT_TRUE(triangle(1, 1, 5, 5, 9, 9).empty);
  const std::array<ref::GridPoint, 3> v = {ref::GridPoint{ref::toGrid(1), ref::toGrid(1)},
                                           ref::GridPoint{ref::toGrid(9), ref::toGrid(1)},
                                           ref::GridPoint{ref::toGrid(1), ref::toGrid(9)}};
  const int own = ref::doubleSignedArea(v) > 0 ? 1 : -1;
  EXPECT_FALSE(ref::coveredPixels(ref::EdgeTriangle::fromVerticesOriented(v, own), w).empty());
  EXPECT_TRUE(ref::coveredPixels(ref::EdgeTriangle::fromVerticesOriented(v, -own), w).empty());
}

TEST(Rasterizer, GridHoldsEveryFormatValue) {
  EXPECT_EQ(ref::fromGrid(ref::toGrid(65504.0)), 65504.0);
  EXPECT_EQ(ref::fromGrid(ref::toGrid(std::ldexp(1.0, -24))), std::ldexp(1.0, -24));  // smallest binary16
  EXPECT_EQ(ref::fromGrid(ref::toGrid(-32768.0 + std::ldexp(1.0, -16))), -32768.0 + std::ldexp(1.0, -16));
  EXPECT_EQ(ref::fromGrid(ref::toGrid(double(0.1f))), double(0.1f));
}
