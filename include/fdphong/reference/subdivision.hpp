// fdphong/reference/subdivision.hpp: the two subdivision schemes the paper compares.
//
//  * RecursiveSubdivision: the conventional scheme of the paper's Fig. 1. A triangle is pushed on
//    an explicit stack; popping it generates its edge midpoints and either pushes its four
//    children or, at the last level, outputs them. Every push writes 3 vertex records and every
//    pop reads 3 (OperationCounters::memoryWrites / memoryReads).
//  * ForwardDifferenceSubdivision: the proposed scheme of §II (Fig. 2). Two difference vectors
//        dy = (Vb - Va) / L,   dx = (Vc - Vb) / L
//    and two accumulators (a row start advanced by dy, a row walker advanced by dx) generate the
//    (L+1)(L+2)/2 lattice vertices; each vertex is written once. The paper writes "level =
//    log2(number of generated triangles)"; that equals the number of segments per edge only for 4
//    and 16 triangles, so here the level L is the number of segments per edge: L*L triangles.
//
// Both produce the same lattice. Lattice coordinates (i, j), 0 <= j <= i <= L, name the point
//        P(i, j) = Va + i * dy + j * dx
// so Va = P(0,0), Vb = P(L,0), Vc = P(L,L); row i holds i+1 points. Sub-triangles (the order
// both schemes' results are compared in, and the order of the forward-difference output):
//        upward   U(i, j) = P(i,j), P(i+1,j), P(i+1,j+1)   for 0 <= j <= i < L
//        downward D(i, j) = P(i,j), P(i+1,j+1), P(i,j+1)   for 0 <= j <  i < L
// For L = 2 these are exactly Fig. 1's children (1,4,5), (4,2,6), (4,6,5), (5,6,3).
//
// The conventional recursion halves edges, so it exists for L a power of two. For other L this
// model generalises it (documented, not from the paper): the stack levels split by the prime
// factors of L, smallest first (a p-split makes p*p children from the p-section points).
#pragma once

#include <fdphong/reference/counters.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fdphong::reference {

/// Up to this many scalar attributes (depth, fog, texture coordinates...) per vertex.
inline constexpr int kMaxVertexAttributes = 8;

using Vector3 = std::array<double, 3>;

/// A lattice point P(i, j) of the subdivision of one parent triangle (see the file comment).
struct LatticeCoord {
  int i = 0;
  int j = 0;
  friend bool operator==(LatticeCoord a, LatticeCoord b) { return a.i == b.i && a.j == b.j; }
  friend bool operator!=(LatticeCoord a, LatticeCoord b) { return !(a == b); }
};

/// One vertex as the subdivision pipeline carries it. Everything is linear, so subdivision
/// interpolates every field the same way.
struct SubdivisionVertex {
  Vector3 eye{};  ///< eye-space position (lighting needs it for point and spot lights)
  Vector3 normal{};  ///< eye-space normal, not renormalised by subdivision
  Vector3 screen{};  ///< window x, y (pixels, y down) and depth; valid when hasScreen
  bool hasScreen = false;
  int attributeCount = 0;  ///< how many entries of `attributes` are carried (0..kMaxVertexAttributes)
  std::array<double, kMaxVertexAttributes> attributes{};
  LatticeCoord lattice{};  ///< where in the parent's lattice this vertex lies
};

/// The output of one subdivision: distinct vertices and L*L triangles indexing them.
struct SubdivisionResult {
  int level = 0;
  std::vector<SubdivisionVertex> vertices;  ///< distinct lattice points ((L+1)(L+2)/2 of them)
  std::vector<std::array<int, 3>> triangles;  ///< indices into `vertices`, in emission order
};

/// Index of P(i, j) in the row-major lattice order used by ForwardDifferenceSubdivision:
/// i*(i+1)/2 + j.
int latticeIndex(LatticeCoord coord);

/// Number of lattice vertices for level L: (L+1)(L+2)/2.
int latticeVertexCount(int level);

/// The conventional recursive scheme with an explicit stack (Fig. 1). See the file comment.
class RecursiveSubdivision {
 public:
  /// level >= 1. Powers of two are the paper's scheme; other levels split by prime factors.
  explicit RecursiveSubdivision(int level);

  int level() const { return level_; }
  /// The split factor of each stack level, smallest first, e.g. {2, 2} for level 4.
  const std::vector<int>& splitFactors() const { return factors_; }

  /// Subdivides (a, b, c). With `counters`, adds its stack traffic and generated vertices. With
  /// `trace`, appends Fig. 1-style lines ("Push vertices 1, 2, 3 (3 write)", "Pop ...",
  /// "Gen vertices 4, 5, 6", "Output triangle 1, 7, 8"); vertex numbers start at 1, 2, 3 for the
  /// parent and count up as the recursion generates vertices (a shared midpoint generated twice
  /// gets two numbers, as in Fig. 1). Children are pushed in reverse so that the stack pops them
  /// in Fig. 1's order. The result's vertex list is de-duplicated by lattice coordinate.
  SubdivisionResult run(const SubdivisionVertex& a, const SubdivisionVertex& b, const SubdivisionVertex& c,
                        OperationCounters* counters = nullptr, std::vector<std::string>* trace = nullptr) const;

 private:
  int level_;
  std::vector<int> factors_;
};

/// The proposed forward-difference scheme of §II. See the file comment.
class ForwardDifferenceSubdivision {
 public:
  explicit ForwardDifferenceSubdivision(int level);

  int level() const { return level_; }

  /// Subdivides (a, b, c) = (Va, Vb, Vc) by accumulation: P(i, 0) = P(i-1, 0) + dy and
  /// P(i, j) = P(i, j-1) + dx, in double precision. With `counters`: one memory read for the
  /// parent triangle record, one memory write per emitted vertex, one vector addition per
  /// accumulation step, 2 for the difference vectors. Vertices come out in latticeIndex() order;
  /// triangles in the U/D order of the file comment, row by row.
  SubdivisionResult run(const SubdivisionVertex& a, const SubdivisionVertex& b, const SubdivisionVertex& c,
                        OperationCounters* counters = nullptr) const;

 private:
  int level_;
};

/// The lattice triangles of level L in emission order (row i: U(i,0), D(i,0), U(i,1), ..., U(i,i); see file
/// comment), as lattice coordinates. Both schemes' outputs can be compared against this.
std::vector<std::array<LatticeCoord, 3>> latticeTriangles(int level);

}  // namespace fdphong::reference
