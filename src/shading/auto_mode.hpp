// Auto mode's choice per cluster (ShadingMode::Auto). After the cluster tier's classification
// (culled, plain when its bounded Gouraud error is within the target, patch), each patch cluster is
// estimated on the CPU through PatchCeilings: its pixels, and Gouraud's mean squared error over
// them against per-pixel lighting, from 2-16 of its patches drawn in proportion to their pixels
// (the lighting evaluated inside each by a midpoint rule), plus one standard error. Then, per draw:
//   every cluster is Gouraud, except one over the target on its own, which takes the cheaper of
//   per-pixel Phong (error 0) and subdivision (where its sampled levels bring it within the target);
//   while the draw's pixels hold more squared error than the aim's, the clusters that remove the
//   most error per microsecond under the cost model (Config::costs) go per pixel or are subdivided;
//   the patch path costs a draw at all: where the clusters it won cost less per pixel together,
//   they all go per pixel.
// With frames (Renderer::beginFrame) the error is shared by the frame's draws, as the target is the
// frame's: each draw records what Gouraud would leave over the aim and the upgrades it could make
// (AutoFramePrice); from the frame before, the price in removed error per microsecond that meets
// the aim over the whole frame; each draw then takes exactly the upgrades worth that price, and a
// cluster over the target on its own stays Gouraud where the frame has error to spare. A scene of
// many objects already within the target as a whole is then drawn by Gouraud (2CylinderEngine).
// The aim is kAutoAim x the target (RMSE): the estimates are sampled, and the draws' pixels overlap
// (regr01.obj: 1.23M estimated pixels for 610k covered), so a draw's average is not the frame's.
// Subdivided clusters are drawn at kAutoSubdivisionAim x the target (autoSubdivisionTarget).
//
// Watertightness is the tier's: Gouraud and per-pixel clusters draw their base triangles, their
// vertices are flagged plain, and the control stage keeps every edge between two flagged vertices
// at level 1, so a subdivided neighbour meets them edge to edge.
#pragma once

#include <fdphong/renderer.hpp>

#include "shading/clusters.hpp"
#include "shading/patch_levels.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace fdphong::shading {

/// What the samples of one patch cluster estimate.
struct ClusterEstimate {
  double patches = 0;  ///< its triangles
  double frontPatches = 0;  ///< of them, those not back-facing beyond doubt (estimated)
  double pixels = 0;  ///< the pixels they cover (estimated)
  double triangles = 0;  ///< the triangles adaptive subdivision generates for them (estimated)
  bool levelOne = false;  ///< every sampled patch at level 1: subdividing changes nothing
  double gouraudError = 0;  ///< Gouraud's mean squared error over its pixels, (1/255)^2
  double subdividedError = 0;  ///< the same, each patch subdivided at its sampled level
};

/// The share of the error target auto mode aims each cluster at (RMSE), and the share its subdivided
/// clusters are drawn at (adaptive subdivision's RMSE came to 0.6-1.0x its target on the corpus,
/// docs/benchmarks.md, and the edges its Gouraud and per-pixel neighbours keep at level 1 add to it).
constexpr double kAutoAim = 0.7;
constexpr double kAutoSubdivisionAim = 0.6;
float autoSubdivisionTarget(float errorTarget);

/// The mean squared error a cluster subdivided at adaptive `target` is expected to keep: its
/// samples' at their sampled levels, and no less than (0.85 x target)^2, what adaptive subdivision
/// keeps on most of the corpus (docs/benchmarks.md, "Auto mode on the corpus"); never more than
/// Gouraud's.
double subdivisionError(const ClusterEstimate& estimate, double target);

/// What subdividing the cluster and lighting its pixels add to its Gouraud cost (microseconds).
double subdivisionCost(const ClusterEstimate& estimate, const CostModel& costs);
double perPixelCost(const ClusterEstimate& estimate, const CostModel& costs, int lights);

/// Patches sampled per cluster: one per kAutoPixelsPerSample of its pixels, from 2 to 8 (a sample
/// costs about 10 us with 8 lights here: 2CylinderEngine samples 970 clusters a frame); and per
/// draw: clusters past the draw's samples stay patches. Subdivision's levels and error come from at
/// most kAutoSubdivisionSamples of them. The samples are drawn from the pixels of at most
/// kAutoMeasuredPatches patches of a cluster, evenly spread.
constexpr std::uint32_t kAutoSamplesPerCluster = 2;
constexpr std::uint32_t kAutoMostSamplesPerCluster = 8;
constexpr std::uint32_t kAutoSubdivisionSamples = 4;
constexpr double kAutoPixelsPerSample = 2000;
constexpr std::uint32_t kAutoMeasuredPatches = 16;
constexpr std::uint32_t kAutoSamplesPerDraw = 512;

/// Estimates each Patch cluster of `kinds` (`estimates`: one per cluster, zero for the others and
/// for those past the draw's samples): its pixels, Gouraud's error from samples chosen in
/// proportion to their pixels, and where that is over the aim at `errorTarget` and subdivision
/// might cost less than per-pixel lighting, what subdivision would generate and leave, from
/// kAutoSubdivisionSamples of them (else `levelOne`: subdivision is not a choice).
void estimateClusters(const ClusterSet& set, const PatchCeilings& mirror, const std::vector<ClusterKind>& kinds,
                      const CostModel& costs, int lights, double errorTarget, std::vector<ClusterEstimate>& estimates);

/// Auto mode's error shared by the draws of a frame: the price (squared error x pixels removed per
/// microsecond) from which an upgrade is worth it, from what the draws of the frame before recorded.
class AutoFramePrice {
 public:
  /// Whether a frame with auto draws has ended (before that each draw meets the aim alone).
  bool known() const { return known_; }
  /// The price at which the last frame's upgrades, best gain per microsecond first, bring its
  /// squared error to `aim`^2 (RMSE, 1/255): infinite when Gouraud already does, 0 when they cannot.
  /// (At another target than the last frame's, as the frame budget steers it, from the same records.)
  double price(double aim);
  /// A draw's part: Gouraud's squared error x pixels and the pixels, and the (gain, cost) of each
  /// upgrade it could make.
  struct Part {
    double gouraudError = 0, pixels = 0;
    std::vector<std::pair<double, double>> upgrades;  // gain, cost
  };
  void record(const Part& part);
  /// The part record() was last given (a draw that repeats its decision records it again).
  const Part& lastPart() const { return lastPart_; }
  /// Ends a frame (Renderer::beginFrame); a frame without auto draws keeps the records it had.
  void endFrame();

 private:
  Part last_, current_, lastPart_;
  bool known_ = false, recorded_ = false;
  double pricedAim_ = -1, price_ = 0;
};

/// The kinds for the sampled Patch clusters of `kinds` (Plain, Phong or Patch), from their
/// estimates, at `errorTarget` (Config::errorTarget, 1/255 units). Clusters without an estimate
/// keep their kind. With `frame`, the draw records its part and takes the frame's price when known.
void allocateKinds(const std::vector<ClusterEstimate>& estimates, const CostModel& costs, int lights,
                   double errorTarget, std::vector<ClusterKind>& kinds, AutoFramePrice* frame = nullptr);

/// estimateClusters, then allocateKinds.
void chooseAutoKinds(const ClusterSet& set, const PatchCeilings& mirror, const CostModel& costs, int lights,
                     double errorTarget, std::vector<ClusterKind>& kinds, std::vector<ClusterEstimate>& estimates,
                     AutoFramePrice* frame = nullptr);

}  // namespace fdphong::shading
