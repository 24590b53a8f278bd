// The numerical-stability experiment and the Fig. 3-like picture. See fdphong/reference/stress.hpp.
#include <fdphong/reference/stress.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fdphong::reference {

const char* stressSchemeName(StressScheme scheme) { return scheme == StressScheme::Naive ? "naive" : "recovery"; }

namespace {

/// splitmix64: a small, fully specified generator, so cases are the same on every platform.
class CaseRandom {
 public:
  explicit CaseRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

using Point = std::array<double, 2>;

ScreenTriangle tri(Point a, Point b, Point c) { return ScreenTriangle{{a, b, c}}; }

/// Two triangles sharing edge a-c, with b and d on opposite sides (a conforming pair). The two
/// parents walk the shared edge in opposite directions and from different start vertices.
StressCase pairCase(const std::string& kind, Point a, Point c, double sideB, double alongB, double sideD,
                    double alongD) {
  const Point d{c[0] - a[0], c[1] - a[1]};
  const Point n{-d[1], d[0]};
  const Point b{a[0] + alongB * d[0] + sideB * n[0], a[1] + alongB * d[1] + sideB * n[1]};
  const Point e{a[0] + alongD * d[0] - sideD * n[0], a[1] + alongD * d[1] - sideD * n[1]};
  return StressCase{kind, {tri(a, b, c), tri(c, e, a)}};
}

}  // namespace

std::vector<StressCase> makeStressCases(const StressOptions& options, Arithmetic format) {
  std::vector<StressCase> cases;
  CaseRandom random(options.seed);
  const double w = options.windowSize;
  auto randomPoint = [&](double lo, double hi) { return Point{random.uniform(lo, hi), random.uniform(lo, hi)}; };

  for (int k = 0; k < options.randomCases; ++k) {
    cases.push_back(
        {"random",
         {tri(randomPoint(-0.25 * w, 1.25 * w), randomPoint(-0.25 * w, 1.25 * w), randomPoint(-0.25 * w, 1.25 * w))}});
  }
  for (int k = 0; k < options.randomPairs; ++k) {
    cases.push_back(pairCase("pair", randomPoint(-0.1 * w, 1.1 * w), randomPoint(-0.1 * w, 1.1 * w),
                             random.uniform(0.1, 0.8), random.uniform(0.1, 0.9), random.uniform(0.1, 0.8),
                             random.uniform(0.1, 0.9)));
  }
  // Slivers: long and thin, width 0.4, 0.05 and 0.003 pixels.
  for (double width : {0.4, 0.05, 0.003}) {
    const Point a = randomPoint(0, 0.2 * w);
    const Point c{a[0] + 0.9 * w, a[1] + random.uniform(0.3, 0.7) * w};
    const double length = std::hypot(c[0] - a[0], c[1] - a[1]);
    const double t = random.uniform(0.3, 0.7);
    const Point b{a[0] + t * (c[0] - a[0]) - width * (c[1] - a[1]) / length,
                  a[1] + t * (c[1] - a[1]) + width * (c[0] - a[0]) / length};
    cases.push_back({"sliver", {tri(a, b, c)}});
  }
  // Tiny: sub-pixel to two-pixel triangles.
  for (double size : {0.3, 0.9, 2.0}) {
    const Point a = randomPoint(0.2 * w, 0.8 * w);
    cases.push_back({"tiny", {tri(a, Point{a[0] + size, a[1] + 0.3 * size}, Point{a[0] + 0.4 * size, a[1] + size})}});
  }
  // Huge coordinates: 0.45 of the format's range (at most 2^23), seen through the window.
  const double h = 0.45 * std::min(formatMaxMagnitude(format), kGridMaxCoordinate);
  cases.push_back({"huge", {tri(Point{-h, -h}, Point{h, -0.9 * h}, Point{0.2 * w, h})}});
  cases.push_back(pairCase("huge-pair", Point{-h, 0.4 * w}, Point{h, 0.6 * w}, 0.55, 0.45, 0.6, 0.55));
  // Near-degenerate: the middle vertex 1e-3 and 1e-6 pixels off the line.
  for (double offset : {1e-3, 1e-6}) {
    const Point a{-0.1 * w, 0.3 * w}, c{1.1 * w, 0.7 * w};
    const double length = std::hypot(c[0] - a[0], c[1] - a[1]);
    const Point b{0.5 * (a[0] + c[0]) - offset * (c[1] - a[1]) / length,
                  0.5 * (a[1] + c[1]) + offset * (c[0] - a[0]) / length};
    cases.push_back({"near-degenerate", {tri(a, b, c)}});
  }
  // Lattice points on pixel centres: the exact lattice puts vertices and edges through sample
  // points, where a rounding error of one ulp decides ownership.
  const double e1 = std::exp2(std::floor(std::log2(0.75 * w)));
  cases.push_back({"lattice-on-centres", {tri(Point{2.5, 2.5}, Point{2.5 + e1, 2.5}, Point{2.5 + e1, 2.5 + e1})}});
  const double e2 = std::floor(0.85 * w);
  cases.push_back({"lattice-on-centres", {tri(Point{1.5, 1.5}, Point{1.5, 1.5 + e2}, Point{1.5 + e2, 1.5 + e2})}});
  // A fan around a pixel centre.
  {
    StressCase fan{"fan", {}};
    const Point centre{std::floor(w / 2) + 0.5, std::floor(w / 2) + 0.5};
    std::vector<Point> rim;
    for (int k = 0; k < 7; ++k) {
      const double angle = 2 * 3.14159265358979323846 * (k + random.uniform(-0.3, 0.3)) / 7;
      rim.push_back({centre[0] + 0.45 * w * std::cos(angle), centre[1] + 0.45 * w * std::sin(angle)});
    }
    for (std::size_t k = 0; k < rim.size(); ++k) fan.parents.push_back(tri(centre, rim[k], rim[(k + 1) % rim.size()]));
    cases.push_back(fan);
  }
  // A jittered 3x3 grid of quads, diagonals alternating.
  {
    StressCase grid{"grid", {}};
    const int n = 3;
    std::vector<Point> p;
    for (int y = 0; y <= n; ++y) {
      for (int x = 0; x <= n; ++x) {
        p.push_back({-0.05 * w + 1.1 * w * x / n + random.uniform(-0.08, 0.08) * w,
                     -0.05 * w + 1.1 * w * y / n + random.uniform(-0.08, 0.08) * w});
      }
    }
    auto at = [&](int x, int y) { return p[std::size_t(y * (n + 1) + x)]; };
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        if ((x + y) % 2 == 0) {
          grid.parents.push_back(tri(at(x, y), at(x + 1, y), at(x + 1, y + 1)));
          grid.parents.push_back(tri(at(x + 1, y + 1), at(x, y + 1), at(x, y)));
        } else {
          grid.parents.push_back(tri(at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)));
          grid.parents.push_back(tri(at(x, y + 1), at(x, y), at(x + 1, y)));
        }
      }
    }
    cases.push_back(grid);
  }
  return cases;
}

namespace {

void clearGrid(CoverageGrid& grid) {
  std::fill(grid.hits.begin(), grid.hits.end(), std::uint16_t(0));
  std::fill(grid.lastId.begin(), grid.lastId.end(), -1);
}

void rasterizeParents(const std::vector<ScreenTriangle>& parents, const RasterWindow& window, CoverageGrid& grid) {
  for (std::size_t p = 0; p < parents.size(); ++p) {
    rasterizeInto(EdgeTriangle::fromVertices(toGridPoints(parents[p])), window, grid, std::int32_t(p));
  }
}

void rasterizeSubs(const std::vector<ScreenTriangle>& parents, int level, Arithmetic format, StressScheme scheme,
                   const RasterWindow& window, CoverageGrid& grid) {
  const std::int32_t perParent = level * level;
  for (std::size_t p = 0; p < parents.size(); ++p) {
    const int orientation = orientationOf(parents[p]);
    if (orientation == 0) continue;  // a degenerate parent covers nothing, nor do its children
    const std::int32_t base = std::int32_t(p) * perParent;
    if (scheme == StressScheme::Naive) {
      const auto subs = naiveForwardDifferenceSubTriangles(parents[p], level, format);
      for (std::size_t t = 0; t < subs.size(); ++t) {
        rasterizeInto(EdgeTriangle::fromVerticesOriented(toGridPoints(subs[t]), orientation), window, grid,
                      base + std::int32_t(t));
      }
    } else {
      const auto subs = recoveredSubTriangles(parents[p], level);
      for (std::size_t t = 0; t < subs.size(); ++t) rasterizeInto(subs[t], window, grid, base + std::int32_t(t));
    }
  }
}

CoverageCounts compare(const CoverageGrid& parents, const CoverageGrid& subs) {
  CoverageCounts counts;
  for (std::size_t i = 0; i < parents.hits.size(); ++i) {
    const bool inside = parents.hits[i] > 0;
    counts.inside += inside;
    counts.parentOverlaps += parents.hits[i] > 1;
    counts.lost += inside && subs.hits[i] == 0;
    counts.doubleHits += subs.hits[i] > 1;
    counts.spill += !inside && subs.hits[i] > 0;
  }
  return counts;
}

std::vector<ScreenTriangle> rounded(const std::vector<ScreenTriangle>& parents, Arithmetic format) {
  std::vector<ScreenTriangle> out;
  for (const auto& p : parents) out.push_back(roundToFormat(p, format));
  return out;
}

}  // namespace

CoverageCounts rasterizeSubdivided(const std::vector<ScreenTriangle>& parents, int level, Arithmetic format,
                                   StressScheme scheme, const RasterWindow& window, CoverageGrid* parentCoverage,
                                   CoverageGrid* subCoverage) {
  CoverageGrid parentGrid(window.width, window.height), subGrid(window.width, window.height);
  rasterizeParents(parents, window, parentGrid);
  rasterizeSubs(parents, level, format, scheme, window, subGrid);
  const CoverageCounts counts = compare(parentGrid, subGrid);
  if (parentCoverage) *parentCoverage = std::move(parentGrid);
  if (subCoverage) *subCoverage = std::move(subGrid);
  return counts;
}

StressCell StressReport::total(Arithmetic arithmetic, StressScheme scheme) const {
  StressCell sum;
  sum.arithmetic = arithmetic;
  sum.scheme = scheme;
  sum.level = 0;
  for (const auto& cell : cells) {
    if (cell.arithmetic != arithmetic || cell.scheme != scheme) continue;
    sum.cases += cell.cases;
    sum.anomalousCases += cell.anomalousCases;
    sum.counts.inside += cell.counts.inside;
    sum.counts.lost += cell.counts.lost;
    sum.counts.doubleHits += cell.counts.doubleHits;
    sum.counts.spill += cell.counts.spill;
    sum.counts.parentOverlaps += cell.counts.parentOverlaps;
  }
  return sum;
}

bool StressReport::recoveryClean() const {
  bool any = false;
  for (const auto& cell : cells) {
    if (cell.scheme != StressScheme::Recovery) continue;
    any = true;
    if (cell.counts.anomalous() || cell.counts.parentOverlaps) return false;
  }
  return any;
}

StressReport runStress(const StressOptions& options) {
  StressReport report;
  report.options = options;
  const RasterWindow window{options.windowSize, options.windowSize, options.tileSize};
  CoverageGrid parentGrid(window.width, window.height), subGrid(window.width, window.height);
  for (Arithmetic format : options.arithmetics) {
    const std::vector<StressCase> cases = makeStressCases(options, format);
    report.casesPerArithmetic = cases.size();
    std::vector<std::vector<ScreenTriangle>> parents;
    std::vector<CoverageGrid> parentGrids;
    for (const auto& c : cases) {
      parents.push_back(rounded(c.parents, format));
      clearGrid(parentGrid);
      rasterizeParents(parents.back(), window, parentGrid);
      parentGrids.push_back(parentGrid);
    }
    for (StressScheme scheme : {StressScheme::Naive, StressScheme::Recovery}) {
      for (int level = options.minLevel; level <= options.maxLevel; ++level) {
        StressCell cell;
        cell.arithmetic = format;
        cell.scheme = scheme;
        cell.level = level;
        for (std::size_t c = 0; c < cases.size(); ++c) {
          clearGrid(subGrid);
          rasterizeSubs(parents[c], level, format, scheme, window, subGrid);
          const CoverageCounts counts = compare(parentGrids[c], subGrid);
          cell.cases += 1;
          cell.anomalousCases += counts.anomalous();
          cell.counts.inside += counts.inside;
          cell.counts.lost += counts.lost;
          cell.counts.doubleHits += counts.doubleHits;
          cell.counts.spill += counts.spill;
          cell.counts.parentOverlaps += counts.parentOverlaps;
        }
        report.cells.push_back(cell);
      }
    }
  }
  return report;
}

std::string formatStressReport(const StressReport& report) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "stress: %llu cases per arithmetic, L = %d..%d, window %dx%d, tiles %dx%d\n",
                static_cast<unsigned long long>(report.casesPerArithmetic), report.options.minLevel,
                report.options.maxLevel, report.options.windowSize, report.options.windowSize, report.options.tileSize,
                report.options.tileSize);
  out += line;
  std::snprintf(line, sizeof line, "%-11s %-9s %12s %10s %10s %10s %16s %s\n", "arithmetic", "scheme", "inside px",
                "lost", "double", "spill", "anomalous c*L", "levels with anomalies");
  out += line;
  for (Arithmetic format : report.options.arithmetics) {
    for (StressScheme scheme : {StressScheme::Naive, StressScheme::Recovery}) {
      const StressCell total = report.total(format, scheme);
      int levelsWithAnomaly = 0, worstLevel = 0;
      std::uint64_t worst = 0;
      for (const auto& cell : report.cells) {
        if (cell.arithmetic != format || cell.scheme != scheme) continue;
        const std::uint64_t bad = cell.counts.lost + cell.counts.doubleHits + cell.counts.spill;
        if (bad) ++levelsWithAnomaly;
        if (bad > worst) worst = bad, worstLevel = cell.level;
      }
      char worstText[64] = "";
      if (worst)
        std::snprintf(worstText, sizeof worstText, " (worst L=%d: %llu px)", worstLevel,
                      static_cast<unsigned long long>(worst));
      char anomalous[48];
      std::snprintf(anomalous, sizeof anomalous, "%llu/%llu", static_cast<unsigned long long>(total.anomalousCases),
                    static_cast<unsigned long long>(total.cases));
      std::snprintf(line, sizeof line, "%-11s %-9s %12llu %10llu %10llu %10llu %16s %d%s\n", arithmeticName(format),
                    stressSchemeName(scheme), static_cast<unsigned long long>(total.counts.inside),
                    static_cast<unsigned long long>(total.counts.lost),
                    static_cast<unsigned long long>(total.counts.doubleHits),
                    static_cast<unsigned long long>(total.counts.spill), anomalous, levelsWithAnomaly, worstText);
      out += line;
    }
  }
  out += report.recoveryClean() ? "recovery: 0 lost, 0 double, 0 spill in every cell: OK\n"
                                : "recovery: ANOMALIES FOUND (see the cells above): FAIL\n";
  return out;
}

Image renderFigure3(int size, int level, Arithmetic format, std::uint64_t* lost, std::uint64_t* doubleHits) {
  // A 6x6 grid of quads mapped onto a disc (orientation-preserving, so the mesh stays conforming).
  const int n = 6;
  const double radius = 0.46 * size, centre = 0.5 * size;
  std::vector<Point> p;
  for (int y = 0; y <= n; ++y) {
    for (int x = 0; x <= n; ++x) {
      const double u = -1 + 2.0 * x / n, v = -1 + 2.0 * y / n;
      p.push_back({centre + radius * u * std::sqrt(1 - v * v / 2), centre + radius * v * std::sqrt(1 - u * u / 2)});
    }
  }
  auto at = [&](int x, int y) { return p[std::size_t(y * (n + 1) + x)]; };
  std::vector<ScreenTriangle> parents;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      parents.push_back(tri(at(x, y), at(x + 1, y), at(x + 1, y + 1)));
      parents.push_back(tri(at(x + 1, y + 1), at(x, y + 1), at(x, y)));
    }
  }
  parents = rounded(parents, format);
  const RasterWindow window{size, size, 8};
  const int gap = 8;
  Image image(2 * size + gap, size);
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
    image.pixels[i] = image.pixels[i + 1] = image.pixels[i + 2] = 32;
    image.pixels[i + 3] = 255;
  }
  const double lx = -0.4, ly = -0.5, lz = 0.77;  // light direction (y down)
  for (int panel = 0; panel < 2; ++panel) {
    CoverageGrid parentGrid, subGrid;
    const StressScheme scheme = panel == 0 ? StressScheme::Naive : StressScheme::Recovery;
    const CoverageCounts counts = rasterizeSubdivided(parents, level, format, scheme, window, &parentGrid, &subGrid);
    if (panel == 0) {
      if (lost) *lost = counts.lost;
      if (doubleHits) *doubleHits = counts.doubleHits;
    }
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const std::size_t i = parentGrid.index(x, y);
        std::uint8_t* out = image.at(panel * (size + gap) + x, y);
        const bool inside = parentGrid.hits[i] > 0;
        std::array<double, 3> colour{};
        if (inside && subGrid.hits[i] == 0) {
          colour = {0, 255, 0};  // lost: green, as in the paper's Fig. 3(a)
        } else if (subGrid.hits[i] > 1) {
          colour = {255, 0, 0};  // double hit
        } else if (!inside && subGrid.hits[i] > 0) {
          colour = {0, 96, 255};  // spill outside the parents
        } else if (inside) {
          const double sx = (x + 0.5 - centre) / radius, sy = (y + 0.5 - centre) / radius;
          const double sz = std::sqrt(std::max(0.0, 1 - sx * sx - sy * sy));
          const double diffuse = std::max(0.0, sx * lx + sy * ly + sz * lz);
          const double tone = (subGrid.lastId[i] % 2) ? 0.9 : 1.0;
          const double shade = (0.15 + 0.85 * diffuse) * tone;
          colour = {230 * shade, 190 * shade, 120 * shade};
        } else {
          continue;
        }
        for (int c = 0; c < 3; ++c) out[c] = std::uint8_t(std::clamp(colour[std::size_t(c)], 0.0, 255.0));
      }
    }
  }
  return image;
}

}  // namespace fdphong::reference
