// Naive and recovered forward-difference sub-triangles. See fdphong/reference/recovery.hpp.
#include <fdphong/reference/recovery.hpp>
#include <fdphong/reference/subdivision.hpp>

#include <algorithm>
#include <cassert>

namespace fdphong::reference {

ScreenTriangle roundToFormat(const ScreenTriangle& triangle, Arithmetic format) {
  ScreenTriangle out;
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t c = 0; c < 2; ++c) out.v[k][c] = roundToFormat(format, triangle.v[k][c]);
  }
  return out;
}

std::array<GridPoint, 3> toGridPoints(const ScreenTriangle& triangle) {
  std::array<GridPoint, 3> points{};
  for (std::size_t k = 0; k < 3; ++k) points[k] = {toGrid(triangle.v[k][0]), toGrid(triangle.v[k][1])};
  return points;
}

int orientationOf(const ScreenTriangle& triangle) {
  const Int128 area = doubleSignedArea(toGridPoints(triangle));
  return area > 0 ? 1 : (area < 0 ? -1 : 0);
}

std::vector<ScreenTriangle> naiveForwardDifferenceSubTriangles(const ScreenTriangle& parent, int level,
                                                               Arithmetic format) {
  assert(level >= 1);
  const FormatArithmetic f{format};
  using Point = std::array<double, 2>;
  auto add = [&](const Point& p, const Point& d) { return Point{f.add(p[0], d[0]), f.add(p[1], d[1])}; };
  const double steps = double(level);  // exact in every format (level <= 64)
  const Point dy{f.div(f.sub(parent.v[1][0], parent.v[0][0]), steps),
                 f.div(f.sub(parent.v[1][1], parent.v[0][1]), steps)};
  const Point dx{f.div(f.sub(parent.v[2][0], parent.v[1][0]), steps),
                 f.div(f.sub(parent.v[2][1], parent.v[1][1]), steps)};

  std::vector<ScreenTriangle> out;
  out.reserve(std::size_t(level) * std::size_t(level));
  Point rowStart = parent.v[0];
  for (int i = 0; i < level; ++i) {
    Point walker = rowStart;
    for (int j = 0; j <= i; ++j) {
      const Point below = add(walker, dy);
      out.push_back(ScreenTriangle{{walker, below, add(below, dx)}});  // U(i, j)
      if (j < i) {
        const Point right = add(walker, dx);
        out.push_back(ScreenTriangle{{walker, add(right, dy), right}});  // D(i, j)
        walker = right;
      }
    }
    rowStart = add(rowStart, dy);
  }
  return out;
}

EdgeFunction RecoveryEdges::line(EdgeFamily family, int m) const {
  const std::size_t k = std::size_t(family);
  const Int128 scale = level;
  return EdgeFunction{scale * parentEdges[k].a, scale * parentEdges[k].b, constants[k][std::size_t(m)]};
}

namespace {

/// The parent's oriented edge functions and A2; orientation 0 for a degenerate parent.
RecoveryEdges orientedParent(const std::array<GridPoint, 3>& parent, int level) {
  RecoveryEdges r;
  r.level = level;
  r.parentEdges = {EdgeFunction::through(parent[0], parent[1]), EdgeFunction::through(parent[1], parent[2]),
                   EdgeFunction::through(parent[2], parent[0])};
  Int128 area = r.parentEdges[0].evaluate(parent[2]);
  if (area == 0) return r;
  r.orientation = area > 0 ? 1 : -1;
  if (area < 0) {
    for (auto& e : r.parentEdges) e = e.negated();
    area = -area;
  }
  r.doubleArea = area;
  return r;
}

}  // namespace

RecoveryEdges deriveRecoveryEdges(const std::array<GridPoint, 3>& parent, int level) {
  assert(level >= 1);
  RecoveryEdges r = orientedParent(parent, level);
  if (r.orientation == 0) return r;
  for (std::size_t k = 0; k < 3; ++k) {
    auto& c = r.constants[k];
    c.resize(std::size_t(level) + 1);
    c[0] = Int128(level) * r.parentEdges[k].c;
    for (std::size_t m = 1; m <= std::size_t(level); ++m) c[m] = c[m - 1] - r.doubleArea;  // DC = -A2
  }
  return r;
}

RecoveryEdges deriveRecoveryEdgesByHalving(const std::array<GridPoint, 3>& parent, int level) {
  assert(level >= 1 && (level & (level - 1)) == 0);
  RecoveryEdges r = orientedParent(parent, 1);
  if (r.orientation == 0) {
    r.level = level;
    return r;
  }
  for (std::size_t k = 0; k < 3; ++k) r.constants[k] = {r.parentEdges[k].c, r.parentEdges[k].c - r.doubleArea};
  for (int current = 1; current < level; current *= 2) {
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& previous = r.constants[k];
      std::vector<Int128> next(std::size_t(2 * current) + 1);
      for (std::size_t m = 0; m <= std::size_t(current); ++m) {
        next[2 * m] = 2 * previous[m];  // the paper's halving, in the scaled form
        if (2 * m + 1 < next.size()) next[2 * m + 1] = next[2 * m] - r.doubleArea;  // forward difference
      }
      r.constants[k] = std::move(next);
    }
  }
  r.level = level;
  return r;
}

std::vector<std::array<EdgeFunction, 3>> recoveredSubTriangleEdges(const RecoveryEdges& edges) {
  std::vector<std::array<EdgeFunction, 3>> out;
  if (edges.orientation == 0) return out;
  const int L = edges.level;
  out.reserve(std::size_t(L) * std::size_t(L));
  for (int i = 0; i < L; ++i) {
    for (int j = 0; j <= i; ++j) {
      out.push_back({edges.line(EdgeFamily::AB, j), edges.line(EdgeFamily::BC, L - 1 - i),
                     edges.line(EdgeFamily::CA, i - j)});  // U(i, j)
      if (j < i) {
        out.push_back({edges.line(EdgeFamily::AB, j + 1).negated(), edges.line(EdgeFamily::BC, L - i).negated(),
                       edges.line(EdgeFamily::CA, i - j).negated()});  // D(i, j)
      }
    }
  }
  return out;
}

std::vector<EdgeTriangle> recoveredSubTriangles(const ScreenTriangle& parent, int level) {
  const RecoveryEdges edges = deriveRecoveryEdges(toGridPoints(parent), level);
  const auto functions = recoveredSubTriangleEdges(edges);
  std::vector<EdgeTriangle> out;
  if (functions.empty()) return out;
  const auto lattice = latticeTriangles(level);
  auto point = [&](LatticeCoord l, std::size_t c) {
    return parent.v[0][c] + (parent.v[1][c] - parent.v[0][c]) * l.i / level +
           (parent.v[2][c] - parent.v[1][c]) * l.j / level;
  };
  out.reserve(functions.size());
  for (std::size_t t = 0; t < functions.size(); ++t) {
    double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
    for (const LatticeCoord& l : lattice[t]) {
      minX = std::min(minX, point(l, 0)), maxX = std::max(maxX, point(l, 0));
      minY = std::min(minY, point(l, 1)), maxY = std::max(maxY, point(l, 1));
    }
    // One pixel of margin: the bounds only limit the traversal, the edge functions decide.
    out.push_back(EdgeTriangle::fromEdges(functions[t], minX - 1, minY - 1, maxX + 1, maxY + 1));
  }
  return out;
}

}  // namespace fdphong::reference
