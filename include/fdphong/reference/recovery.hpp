// fdphong/reference/recovery.hpp: forward-difference sub-triangles for the rasterizer, the naive
// way (vertices by accumulation, rounded in a number format) and with the paper's recovery scheme
// (§II, Figs. 6-7: the sub-triangles' edge functions derived from the parent's).
//
// Naive (the anomaly). A forward-difference unit with constant memory keeps two difference
// vectors and two accumulators; it cannot buffer a whole row of vertices, so it emits each
// sub-triangle from the row walker W = P(i, j):
//        U(i, j) = W, W + dy, (W + dy) + dx          D(i, j) = W, (W + dx) + dy, W + dx
// and then advances W += dx (and the row start by dy). Every addition rounds in the chosen
// Arithmetic, so a lattice point reached along two paths gets two coordinates (the paper's A
// and A', Fig. 5), and P(L, .) misses the parent's edge bc. Each sub-triangle is then set up from
// its own vertices (EdgeTriangle::fromVerticesOriented, the parent's orientation): cracks
// (lost pixels) and overlaps (double hits) follow. In fixed point the additions are exact and
// associative, so all paths agree inside the parent; only the rounded dy, dx move the far edge.
//
// Recovery. The parent's oriented edge functions E_ab, E_bc, E_ca (interior positive) all equal
// A2 = 2 * area at the opposite vertex. Every sub-triangle edge lies on a line parallel to a
// parent edge through lattice points; with the functions kept multiplied by L (the paper halves
// a, b and c at each level; multiplying the parent by L instead changes no sign and keeps every
// constant an exact integer), the line m of family k is
//        F(k, m)(p) = L*a_k*px + L*b_k*py + C_k[m],   C_k[0] = L*c_k,   C_k[m] = C_k[m-1] - A2
// (one addition per constant, the paper's "forward difference DC"). With the lattice indices
//        U(i, j):  +F(ab, j),     +F(bc, L-1-i),  +F(ca, i-j)
//        D(i, j):  -F(ab, j+1),   -F(bc, L-i),    -F(ca, i-j)
// each interior line is used with + by the triangles on one side and with - (the exact negation)
// by those on the other, and line 0 of each family is the parent's own edge times L, exactly the
// negation of the neighbouring parent's. With the exact evaluator of rasterizer.hpp and the
// top-left rule this gives no lost and no double pixel (docs/paper-model.md has the proof).
#pragma once

#include <fdphong/reference/arithmetic.hpp>
#include <fdphong/reference/rasterizer.hpp>

#include <array>
#include <vector>

namespace fdphong::reference {

/// A screen triangle (pixels, y down) as the rasterizer's input: v[0] = Va, v[1] = Vb, v[2] = Vc.
struct ScreenTriangle {
  std::array<std::array<double, 2>, 3> v{};
};

/// Each coordinate rounded to the format.
ScreenTriangle roundToFormat(const ScreenTriangle& triangle, Arithmetic format);

/// Grid points of the triangle's (format-valued) vertices.
std::array<GridPoint, 3> toGridPoints(const ScreenTriangle& triangle);

/// The parent's sign of orientation on the grid (+1, -1, or 0 when degenerate).
int orientationOf(const ScreenTriangle& triangle);

/// The naive constant-memory forward difference in `format`: L*L sub-triangles in
/// latticeTriangles() order. `parent` should already hold values of the format.
std::vector<ScreenTriangle> naiveForwardDifferenceSubTriangles(const ScreenTriangle& parent, int level,
                                                               Arithmetic format);

/// The three edge families, indexed by the parent edge they are parallel to.
enum class EdgeFamily { AB = 0, BC = 1, CA = 2 };

/// The recovery's derived edge functions of one parent at one level.
struct RecoveryEdges {
  int level = 1;
  int orientation = 0;  ///< of the parent; 0: degenerate parent, no sub-triangles cover pixels
  Int128 doubleArea = 0;  ///< A2 > 0, in grid units squared
  std::array<EdgeFunction, 3> parentEdges{};  ///< E_ab, E_bc, E_ca, oriented interior-positive
  std::array<std::vector<Int128>, 3> constants;  ///< C_k[m], m = 0..L

  /// +F(k, m): (L a_k, L b_k, C_k[m]).
  EdgeFunction line(EdgeFamily family, int m) const;
};

/// Derives the constants by forward differences along each family (any L >= 1).
RecoveryEdges deriveRecoveryEdges(const std::array<GridPoint, 3>& parent, int level);

/// The same constants for L a power of two, derived level by level as in Fig. 7: halving (in
/// this scaled form: doubling the previous level's constants, C'[2m] = 2 C[m]) and one forward
/// difference for the new lines (C'[2m+1] = C'[2m] - A2). Equal to deriveRecoveryEdges().
RecoveryEdges deriveRecoveryEdgesByHalving(const std::array<GridPoint, 3>& parent, int level);

/// The L*L sub-triangles' edge functions (latticeTriangles() order), see the file comment.
std::vector<std::array<EdgeFunction, 3>> recoveredSubTriangleEdges(const RecoveryEdges& edges);

/// The L*L sub-triangles ready to rasterize: recovered edges plus conservative bounds from the
/// exact lattice points of `parent`.
std::vector<EdgeTriangle> recoveredSubTriangles(const ScreenTriangle& parent, int level);

}  // namespace fdphong::reference
