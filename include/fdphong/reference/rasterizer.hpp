// fdphong/reference/rasterizer.hpp: a half-plane edge-function rasterizer with tiled traversal
// (after McCormack & McNamara, "Tiled polygon traversal using half-plane edge functions", the
// paper's [14]) and the top-left fill rule.
//
// Coordinates. Pixel (x, y) of a window covers [x, x+1) x [y, y+1), y grows downwards, and is
// sampled at its centre (x + 1/2, y + 1/2). Vertex coordinates enter as values of one of the
// number formats of fdphong/reference/arithmetic.hpp (the subdivision and the setup round in that
// format, which is where the paper's anomaly comes from) and are placed exactly on the
// rasterizer's grid of 2^-32 pixel (GridCoord: every binary16, Q16.16 and Q24.8 value, and every
// binary32 value of magnitude >= 2^-9, is a grid point; smaller binary32 values round to it).
//
// Edge functions. E(p) = a*px + b*py + c over grid coordinates, with a, b, c exact 128-bit
// integers: for the directed edge u -> v,
//        a = u.y - v.y,   b = v.x - u.x,   c = u.x*v.y - u.y*v.x      (the paper's Fig. 4)
// so E(p) = (v - u) x (p - u) and the reversed edge has exactly (-a, -b, -c). The evaluation is
// exact (as in McCormack & McNamara's integer evaluators), so a pixel's decision never depends
// on the traversal path or on which triangle asks: two triangles whose shared edge has exactly
// opposite functions split that edge's pixels without gap or overlap.
//
// Fill rule. A pixel is inside when E > 0 for all three edges, or E == 0 on an edge that owns its
// pixels: with the triangle oriented so that its interior is positive, an edge owns its zero
// pixels when a > 0 (a left edge: E grows to the right) or a == 0 and b > 0 (a top edge: E grows
// downwards). Of two opposite edge functions exactly one owns the zero pixels.
//
// Tiled traversal. The window is cut into square tiles of tileSize pixels, aligned to the window.
// For each tile the bounding box touches, each edge is tested at the tile's pixel centre where it
// is largest (the corner chosen by the signs of a and b); the tile is skipped when that value
// excludes the pixel for some edge. The pixels of a surviving tile are stepped incrementally from
// the tile's first pixel centre (E += a per pixel, E += b per row, exact).
//
// Range: |coordinates| <= 2^23 pixels keeps every product and sum below 2^127.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace fdphong::reference {

__extension__ using Int128 = __int128;  // GCC/Clang; exact edge-function arithmetic

/// Bits of subpixel precision of the rasterizer grid.
inline constexpr int kGridFractionBits = 32;
/// Largest accepted coordinate magnitude, in pixels.
inline constexpr double kGridMaxCoordinate = 8388608.0;  // 2^23

using GridCoord = std::int64_t;  ///< a coordinate times 2^32

/// Rounds a pixel coordinate to the grid (nearest, ties to even); asserts the range.
GridCoord toGrid(double pixels);
/// The grid point back in pixels (exact for |value| < 2^21, otherwise the nearest double).
double fromGrid(GridCoord grid);

struct GridPoint {
  GridCoord x = 0;
  GridCoord y = 0;
};

/// The centre of pixel (x, y) on the grid.
GridPoint pixelCentre(int x, int y);

/// E(p) = a*px + b*py + c, exact. See the file comment.
struct EdgeFunction {
  Int128 a = 0;
  Int128 b = 0;
  Int128 c = 0;

  /// The directed edge from -> to: E(p) = (to - from) x (p - from).
  static EdgeFunction through(GridPoint from, GridPoint to);

  Int128 evaluate(GridPoint p) const { return a * Int128(p.x) + b * Int128(p.y) + c; }
  EdgeFunction negated() const { return EdgeFunction{-a, -b, -c}; }
  /// Top-left rule: does this edge own the pixels where it is exactly zero?
  bool ownsZero() const { return a > 0 || (a == 0 && b > 0); }
  /// Is a pixel with edge value `value` on the inside of this edge?
  bool accepts(Int128 value) const { return value > 0 || (value == 0 && ownsZero()); }

  friend bool operator==(const EdgeFunction& x, const EdgeFunction& y) {
    return x.a == y.a && x.b == y.b && x.c == y.c;
  }
};

/// An inclusive rectangle of pixels; empty when x0 > x1 or y0 > y1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
};

/// Three edge functions (interior positive) and the pixels that can hold the triangle.
struct EdgeTriangle {
  std::array<EdgeFunction, 3> edges;
  PixelRect bounds;  ///< conservative: every covered pixel lies inside
  bool empty = true;

  /// Standard setup from three grid points: edges v1->v2, v2->v0, v0->v1, negated all three when
  /// the triangle is oriented negatively, so that any winding rasterizes. Degenerate: empty.
  static EdgeTriangle fromVertices(const std::array<GridPoint, 3>& v);
  /// Setup that keeps a prescribed orientation: `orientation` > 0 keeps the edges as
  /// fromVertices builds them before reorientation, < 0 negates them. A triangle whose own
  /// orientation disagrees (a sub-triangle turned inside out by rounding) covers no pixel.
  static EdgeTriangle fromVerticesOriented(const std::array<GridPoint, 3>& v, int orientation);
  /// Given edges (for example the recovery's derived ones) with bounds in pixels (min/max x, y
  /// of the triangle, conservative is fine).
  static EdgeTriangle fromEdges(const std::array<EdgeFunction, 3>& edges, double minX, double minY, double maxX,
                                double maxY);
};

/// 2 * signed area of (v0, v1, v2) on the grid, in grid units squared: E_{v0->v1}(v2).
Int128 doubleSignedArea(const std::array<GridPoint, 3>& v);

struct RasterWindow {
  int width = 64;
  int height = 64;
  int tileSize = 8;
};

/// Counts of the traversal's work (for tests and the stress report).
struct RasterStats {
  std::uint64_t triangles = 0;
  std::uint64_t tilesVisited = 0;
  std::uint64_t tilesSkipped = 0;
  std::uint64_t pixelsTested = 0;
  std::uint64_t pixelsCovered = 0;
};

/// Per-pixel hit counts of a window (the stress test's instrument).
struct CoverageGrid {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> hits;  ///< how many triangles covered the pixel
  std::vector<std::int32_t> lastId;  ///< id of the last triangle that covered it, -1 if none

  CoverageGrid() = default;
  CoverageGrid(int w, int h)
      : width(w), height(h), hits(std::size_t(w) * std::size_t(h), 0), lastId(std::size_t(w) * std::size_t(h), -1) {}
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
};

/// Tiled traversal of one triangle: calls visit(x, y) for every covered pixel of the window.
/// (Template so tests can collect pixels; the coverage helpers below use it.)
template <class Visit>
void traverseTiles(const EdgeTriangle& triangle, const RasterWindow& window, Visit&& visit,
                   RasterStats* stats = nullptr);

/// Adds one hit (and the id) to every pixel of `coverage` that `triangle` covers.
void rasterizeInto(const EdgeTriangle& triangle, const RasterWindow& window, CoverageGrid& coverage, std::int32_t id,
                   RasterStats* stats = nullptr);

/// The covered pixels as (x, y) pairs in traversal order.
std::vector<std::array<int, 2>> coveredPixels(const EdgeTriangle& triangle, const RasterWindow& window);

// ---- template definition -------------------------------------------------------------------

template <class Visit>
void traverseTiles(const EdgeTriangle& triangle, const RasterWindow& window, Visit&& visit, RasterStats* stats) {
  if (stats) stats->triangles += 1;
  if (triangle.empty) return;
  PixelRect r = triangle.bounds;
  if (r.x0 < 0) r.x0 = 0;
  if (r.y0 < 0) r.y0 = 0;
  if (r.x1 > window.width - 1) r.x1 = window.width - 1;
  if (r.y1 > window.height - 1) r.y1 = window.height - 1;
  if (r.empty()) return;
  const int t = window.tileSize;
  const Int128 onePixel = Int128(1) << kGridFractionBits;
  for (int ty = (r.y0 / t) * t; ty <= r.y1; ty += t) {
    for (int tx = (r.x0 / t) * t; tx <= r.x1; tx += t) {
      if (stats) stats->tilesVisited += 1;
      // Tile rejection at each edge's most positive pixel centre of the tile.
      bool skip = false;
      for (const EdgeFunction& e : triangle.edges) {
        const int cx = e.a > 0 ? tx + t - 1 : tx;
        const int cy = e.b > 0 ? ty + t - 1 : ty;
        if (!e.accepts(e.evaluate(pixelCentre(cx, cy)))) {
          skip = true;
          break;
        }
      }
      if (skip) {
        if (stats) stats->tilesSkipped += 1;
        continue;
      }
      const int x0 = tx > r.x0 ? tx : r.x0, x1 = tx + t - 1 < r.x1 ? tx + t - 1 : r.x1;
      const int y0 = ty > r.y0 ? ty : r.y0, y1 = ty + t - 1 < r.y1 ? ty + t - 1 : r.y1;
      std::array<Int128, 3> rowStart{};
      for (std::size_t k = 0; k < 3; ++k) rowStart[k] = triangle.edges[k].evaluate(pixelCentre(x0, y0));
      for (int y = y0; y <= y1; ++y) {
        std::array<Int128, 3> value = rowStart;
        for (int x = x0; x <= x1; ++x) {
          if (stats) stats->pixelsTested += 1;
          if (triangle.edges[0].accepts(value[0]) && triangle.edges[1].accepts(value[1]) &&
              triangle.edges[2].accepts(value[2])) {
            if (stats) stats->pixelsCovered += 1;
            visit(x, y);
          }
          for (std::size_t k = 0; k < 3; ++k) value[k] += triangle.edges[k].a * onePixel;
        }
        for (std::size_t k = 0; k < 3; ++k) rowStart[k] += triangle.edges[k].b * onePixel;
      }
    }
  }
}

}  // namespace fdphong::reference
