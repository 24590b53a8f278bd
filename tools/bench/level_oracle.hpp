// The best any choice of one level per patch could do (fdphong-bench --level-oracle,
// docs/benchmarks.md "What one level per patch can reach").
//
// Per view, every patch's mean squared error against per-pixel lighting is computed on the CPU at
// each level 1..kOracleTop (the control stage's lighting compiled as C++, PatchCeilings::
// latticeError, about two samples a pixel), times the pixels the frame shows of it (a
// depth-tested draw of patch ids: a patch behind another holds no error). The oracle then knows each patch's
// error at every level and spends triangles where they remove the most of it: the lower convex
// hull of each patch's (triangles, error) points, its segments taken in the order of error removed
// per triangle over all patches. That gives, for any error, the fewest triangles with which one
// level per patch (GL's triangle domain at that level, `nativeTriangles`) reaches it.
//
// Each uniform level and adaptive target of the view is captured (Renderer::capture: the levels the
// GPU gave every patch) and priced by the same model, so the ratios compare like with like:
// triangles generated against the oracle's at the error the run's own levels leave.
#pragma once

#include "sweep.hpp"

#include <fdphong/fdphong.hpp>
#include <fdphong/io.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fdphong::bench {

/// The highest level the oracle may give a patch.
constexpr int kOracleTop = 24;

/// One patch: [0] its pixels, [n] its squared error against per-pixel lighting at level n, summed
/// over its pixels ((1/255)^2, averaged over the channels).
using PatchErrors = std::array<double, kOracleTop + 1>;

/// The fewest triangles with which one level per patch reaches an error: from every patch with
/// pixels at level 1, the steps along each patch's lower convex hull of (nativeTriangles(n), its
/// error at n), steepest first over all patches. Within a step the count is interpolated, so it is
/// a lower bound on what whole levels reach (within one step of it).
class OracleCurve {
 public:
  explicit OracleCurve(const std::vector<PatchErrors>& patches);
  /// The triangles for a total error at most `error`; -1 if no level up to kOracleTop reaches it.
  double trianglesFor(double error) const;
  /// The error removed per triangle by the step that reaches `error` (the price every patch's
  /// level is chosen at: each takes the steps of its hull that remove at least that much).
  double priceFor(double error) const;

  struct Segment {
    double triangles, removed;  ///< what a step adds and the error it takes away
  };

 private:
  double baseTriangles_ = 0, baseError_ = 0;
  std::vector<Segment> segments_;
};

struct OracleRun {
  std::string method;  ///< the Method's label ("uniform native L8", "adaptive e2")
  int level = 0;  ///< uniform level, -1 adaptive
  float errorTarget = 0;
  std::uint64_t triangles = 0;  ///< generated (captured, without the cluster tier)
  /// The run's levels as the oracle counts them: nativeTriangles of each drawn patch's highest
  /// level (at least `triangles`, more where an edge is below the patch's level).
  double pricedTriangles = 0;
  double modelPsnr = 0;  ///< the model's PSNR of the run's levels over the patches' pixels
  double oracleTriangles = 0;  ///< the fewest the oracle needs for the same model error
};

struct OracleView {
  std::string view;
  std::size_t patches = 0;  ///< patches with pixels on screen
  double pixels = 0;  ///< the pixels the frame shows of them (their window areas without `visibility`)
  /// Whether each patch's error is over the pixels the frame shows of it (a depth-tested draw of
  /// patch ids through libepoxy: EGL only), or over its whole window area, hidden parts too.
  bool visibility = false;
  std::string visibilityMissing;  ///< why not
  /// Gouraud's PSNR from the images and from the model (level 1 everywhere): the model's check.
  double gouraudImagePsnr = 0, gouraudModelPsnr = 0;
  bool textured = false;  ///< a textured object: its model error is a bound (no texels on the CPU)
  std::size_t unmatched = 0;  ///< captured patches the model could not find (0, or the view is not priced right)
  std::vector<OracleRun> runs;
};

/// The runs the oracle prices: the library's uniform levels and adaptive targets in GL's own
/// pattern (the lattice pattern's triangles are another count).
bool pricedByTheOracle(const Method& method);

struct OracleOptions {
  /// Runs estimated to generate more are left out: a capture holds every generated vertex (about
  /// 240 bytes a triangle).
  double maxTriangles = 1e6;
  /// The run (a Method label, "adaptive e2") whose levels are written per patch against the
  /// oracle's at its error, to patchesDir/VIEW.csv; "" for none.
  std::string patchesOf, patchesDir;
};

/// Runs the oracle over the uniform and adaptive methods of every view of `plan`; `onView` after each.
Status runLevelOracle(const Context& context, const Plan& plan, const std::vector<io::Scene>& scenes,
                      const OracleOptions& options, const std::function<void(const OracleView&)>& onView);

/// OUT/level-oracle.csv: one row per run, the view's columns repeated.
Status writeOracleCsv(const std::string& path, const std::vector<OracleView>& views);
/// OUT/level-oracle.md: per view the oracle over uniform at L4, L8, L16 (the best ratio one level
/// per patch can reach at that level's error) and each adaptive target's triangles over uniform's
/// at the same model error (log-linear between levels) and over the oracle's.
Status writeOracleMarkdown(const std::string& path, const std::vector<OracleView>& views);

}  // namespace fdphong::bench
