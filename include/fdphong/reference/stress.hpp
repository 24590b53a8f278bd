// fdphong/reference/stress.hpp: the numerical-stability experiment of the paper's Figs. 3 and 5.
//
// For every case (a small conforming mesh of parent triangles: random, random pairs sharing an
// edge, slivers, tiny, huge coordinates, near-degenerate, lattice points on pixel centres, fans),
// every arithmetic and every level L in [minLevel, maxLevel], the parents are rounded to the
// format, rasterized (the reference coverage) and subdivided twice, naively and with recovery
// (fdphong/reference/recovery.hpp). Each pixel of the window is then classified:
//   lost    inside a parent (the parents' coverage) and in no sub-triangle  (the paper's green)
//   double  in two or more sub-triangles
//   spill   in a sub-triangle but in no parent (the sub-mesh overshooting the parent's edge)
// With recovery all three are 0 in every cell; naive counts are the anomaly.
#pragma once

#include <fdphong/image.hpp>
#include <fdphong/reference/arithmetic.hpp>
#include <fdphong/reference/recovery.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fdphong::reference {

enum class StressScheme { Naive, Recovery };
const char* stressSchemeName(StressScheme scheme);

struct StressOptions {
  int minLevel = 1;
  int maxLevel = 64;
  int randomCases = 24;  ///< random single triangles (the adversarial cases are always included)
  int randomPairs = 8;  ///< random pairs of triangles sharing an edge
  int windowSize = 48;  ///< square window, pixels
  int tileSize = 8;
  std::uint64_t seed = 1;
  std::vector<Arithmetic> arithmetics{kAllArithmetics.begin(), kAllArithmetics.end()};
};

/// One test mesh. Coordinates are pixels before rounding to a format.
struct StressCase {
  std::string kind;  ///< "random", "pair", "sliver", "tiny", "huge", "near-degenerate", ...
  std::vector<ScreenTriangle> parents;
};

/// The cases for one arithmetic (the huge cases scale with the format's range).
std::vector<StressCase> makeStressCases(const StressOptions& options, Arithmetic format);

/// Pixel counts of one case at one level, one arithmetic and one scheme.
struct CoverageCounts {
  std::uint64_t inside = 0;  ///< pixels inside a parent
  std::uint64_t lost = 0;
  std::uint64_t doubleHits = 0;
  std::uint64_t spill = 0;
  std::uint64_t parentOverlaps = 0;  ///< pixels in two parents (0 for a conforming mesh)
  bool anomalous() const { return lost || doubleHits || spill; }
};

/// Rasterizes `parents` (already rounded to `format`) and their sub-triangles. When given,
/// `parentCoverage` / `subCoverage` receive the hit grids (ids: parent index, and
/// parent * L*L + sub-triangle index).
CoverageCounts rasterizeSubdivided(const std::vector<ScreenTriangle>& parents, int level, Arithmetic format,
                                   StressScheme scheme, const RasterWindow& window,
                                   CoverageGrid* parentCoverage = nullptr, CoverageGrid* subCoverage = nullptr);

/// Totals over all cases of one (arithmetic, scheme, level).
struct StressCell {
  Arithmetic arithmetic = Arithmetic::Float32;
  StressScheme scheme = StressScheme::Naive;
  int level = 1;
  std::uint64_t cases = 0;
  std::uint64_t anomalousCases = 0;
  CoverageCounts counts;  ///< summed
};

struct StressReport {
  StressOptions options;
  std::uint64_t casesPerArithmetic = 0;
  std::vector<StressCell> cells;  ///< arithmetic-major, then scheme, then level

  /// Sum over levels of one (arithmetic, scheme).
  StressCell total(Arithmetic arithmetic, StressScheme scheme) const;
  /// True when every recovery cell has 0 lost, 0 double, 0 spill and no parent overlaps.
  bool recoveryClean() const;
};

StressReport runStress(const StressOptions& options);

/// Human-readable summary: per arithmetic and scheme, totals and the levels with anomalies.
std::string formatStressReport(const StressReport& report);

/// A Fig. 3-like picture: a shaded mesh of parents (a lit sphere-like blob) rasterized at
/// `level` in `format`, naive on the left and with recovery on the right; lost pixels green
/// (as in the paper), double hits red, sub-triangles shaded in alternating tones. `lost` and
/// `doubleHits`, when given, receive the naive panel's counts.
Image renderFigure3(int size, int level, Arithmetic format, std::uint64_t* lost = nullptr,
                    std::uint64_t* doubleHits = nullptr);

}  // namespace fdphong::reference
