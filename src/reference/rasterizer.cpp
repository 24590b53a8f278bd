// Edge-function rasterizer. See fdphong/reference/rasterizer.hpp.
#include <fdphong/reference/rasterizer.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace fdphong::reference {

GridCoord toGrid(double pixels) {
  assert(std::isfinite(pixels) && std::fabs(pixels) <= kGridMaxCoordinate);
  return GridCoord(std::nearbyint(std::ldexp(pixels, kGridFractionBits)));
}

double fromGrid(GridCoord grid) { return std::ldexp(double(grid), -kGridFractionBits); }

GridPoint pixelCentre(int x, int y) {
  const GridCoord half = GridCoord(1) << (kGridFractionBits - 1);
  const GridCoord one = GridCoord(1) << kGridFractionBits;
  return {GridCoord(x) * one + half, GridCoord(y) * one + half};  // multiply: x may be negative
}

EdgeFunction EdgeFunction::through(GridPoint from, GridPoint to) {
  EdgeFunction e;
  e.a = Int128(from.y) - Int128(to.y);
  e.b = Int128(to.x) - Int128(from.x);
  e.c = Int128(from.x) * Int128(to.y) - Int128(from.y) * Int128(to.x);
  return e;
}

Int128 doubleSignedArea(const std::array<GridPoint, 3>& v) { return EdgeFunction::through(v[0], v[1]).evaluate(v[2]); }

namespace {

PixelRect boundsFromPixels(double minX, double minY, double maxX, double maxY) {
  // Pixel x is a candidate when its centre x + 1/2 lies in [minX, maxX].
  auto clampInt = [](double v) { return int(std::clamp(v, -kGridMaxCoordinate - 2, kGridMaxCoordinate + 2)); };
  PixelRect r;
  r.x0 = clampInt(std::floor(minX - 0.5));
  r.y0 = clampInt(std::floor(minY - 0.5));
  r.x1 = clampInt(std::ceil(maxX - 0.5));
  r.y1 = clampInt(std::ceil(maxY - 0.5));
  return r;
}

EdgeTriangle setup(const std::array<GridPoint, 3>& v, int orientation) {
  EdgeTriangle t;
  t.edges = {EdgeFunction::through(v[1], v[2]), EdgeFunction::through(v[2], v[0]), EdgeFunction::through(v[0], v[1])};
  const Int128 area = doubleSignedArea(v);
  if (area == 0) return t;  // degenerate: no pixels
  const int own = area > 0 ? 1 : -1;
  if (orientation == 0) orientation = own;  // free setup: orient by the triangle itself
  if (orientation != own) return t;  // turned inside out: its half-planes do not intersect
  if (orientation < 0) {
    for (auto& e : t.edges) e = e.negated();
  }
  GridCoord minX = std::min({v[0].x, v[1].x, v[2].x}), maxX = std::max({v[0].x, v[1].x, v[2].x});
  GridCoord minY = std::min({v[0].y, v[1].y, v[2].y}), maxY = std::max({v[0].y, v[1].y, v[2].y});
  t.bounds = boundsFromPixels(fromGrid(minX), fromGrid(minY), fromGrid(maxX), fromGrid(maxY));
  t.empty = false;
  return t;
}

}  // namespace

EdgeTriangle EdgeTriangle::fromVertices(const std::array<GridPoint, 3>& v) { return setup(v, 0); }

EdgeTriangle EdgeTriangle::fromVerticesOriented(const std::array<GridPoint, 3>& v, int orientation) {
  return setup(v, orientation > 0 ? 1 : -1);
}

EdgeTriangle EdgeTriangle::fromEdges(const std::array<EdgeFunction, 3>& edges, double minX, double minY, double maxX,
                                     double maxY) {
  EdgeTriangle t;
  t.edges = edges;
  t.bounds = boundsFromPixels(minX, minY, maxX, maxY);
  t.empty = false;
  return t;
}

void rasterizeInto(const EdgeTriangle& triangle, const RasterWindow& window, CoverageGrid& coverage, std::int32_t id,
                   RasterStats* stats) {
  traverseTiles(
      triangle, window,
      [&](int x, int y) {
        const std::size_t i = coverage.index(x, y);
        if (coverage.hits[i] < 0xffff) coverage.hits[i] = std::uint16_t(coverage.hits[i] + 1);
        coverage.lastId[i] = id;
      },
      stats);
}

std::vector<std::array<int, 2>> coveredPixels(const EdgeTriangle& triangle, const RasterWindow& window) {
  std::vector<std::array<int, 2>> pixels;
  traverseTiles(triangle, window, [&](int x, int y) { pixels.push_back({x, y}); });
  return pixels;
}

}  // namespace fdphong::reference
