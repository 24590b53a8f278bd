// Auto mode's choice per cluster (ShadingMode::Auto): after the cluster tier's classification
// (culled, plain when its bounded Gouraud error is within the target, patch), each patch cluster
// is estimated from a few of its patches, sampled with the control stage's own level functions
// (PatchCeilings::sample), and drawn the cheapest way that meets the target under the cost model:
//   Gouraud     every sampled patch at level 1: subdividing would change nothing the samples see;
//   per-pixel   lighting its pixels costs less than the patch path and the triangles it generates;
//   subdivision otherwise (adaptive levels).
// Watertightness is the tier's: Gouraud and per-pixel clusters draw their base triangles, their
// vertices are flagged plain, and the control stage keeps every edge between two flagged vertices
// at level 1, so a subdivided neighbour meets them edge to edge.
#pragma once

#include <fdphong/renderer.hpp>

#include "shading/clusters.hpp"
#include "shading/patch_levels.hpp"

#include <cstdint>
#include <vector>

namespace fdphong::shading {

/// What the samples of one patch cluster estimate.
struct ClusterEstimate {
  double patches = 0;      ///< its triangles
  double frontPatches = 0; ///< of them, those not back-facing beyond doubt (estimated)
  double pixels = 0;       ///< the pixels they cover (estimated)
  double triangles = 0;    ///< the triangles adaptive subdivision generates for them (estimated)
  bool levelOne = false;   ///< every sampled patch at level 1
};

/// What subdividing the cluster and lighting its pixels add to its Gouraud cost (microseconds).
double subdivisionCost(const ClusterEstimate& estimate, const CostModel& costs);
double perPixelCost(const ClusterEstimate& estimate, const CostModel& costs, int lights);

/// The cheapest kind for a patch cluster: Plain (Gouraud), Phong (per pixel) or Patch (subdivision).
ClusterKind cheapestKind(const ClusterEstimate& estimate, const CostModel& costs, int lights);

/// Patches sampled per cluster, and per draw: clusters past the draw's samples stay patches.
constexpr std::uint32_t kAutoSamplesPerCluster = 4;
constexpr std::uint32_t kAutoSamplesPerDraw = 512;

/// Replaces each Patch of `kinds` by cheapestKind() of its samples; `estimates` receives them
/// (one per cluster, zero for the others). Then, when the clusters left to subdivision would cost
/// more together with CostModel::patchDrawUs than lighting their pixels, they go per pixel too.
void chooseAutoKinds(const ClusterSet& set, const PatchCeilings& mirror, const CostModel& costs, int lights,
                     std::vector<ClusterKind>& kinds, std::vector<ClusterEstimate>& estimates);

}  // namespace fdphong::shading
