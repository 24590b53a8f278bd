#include "shading/auto_mode.hpp"

#include <algorithm>

namespace fdphong::shading {

// What each adds to the Gouraud path's cost of the same triangles: the patch path with its
// generated triangles, or the lighting of every covered pixel.
double subdivisionCost(const ClusterEstimate& e, const CostModel& costs) {
  return e.frontPatches * costs.patchUs + std::max(e.triangles - e.frontPatches, 0.0) * costs.generatedTriangleUs;
}
double perPixelCost(const ClusterEstimate& e, const CostModel& costs, int lights) {
  return e.pixels * double(std::max(lights, 1)) * costs.pixelLightUs;
}

ClusterKind cheapestKind(const ClusterEstimate& e, const CostModel& costs, int lights) {
  if (e.levelOne) return ClusterKind::Plain;
  return perPixelCost(e, costs, lights) < subdivisionCost(e, costs) ? ClusterKind::Phong : ClusterKind::Patch;
}

void chooseAutoKinds(const ClusterSet& set, const PatchCeilings& mirror, const CostModel& costs, int lights,
                     std::vector<ClusterKind>& kinds, std::vector<ClusterEstimate>& estimates) {
  estimates.assign(set.clusters.size(), ClusterEstimate{});
  std::uint32_t budget = kAutoSamplesPerDraw;
  for (std::size_t i = 0; i < set.clusters.size() && budget > 0; ++i) {
    if (kinds[i] != ClusterKind::Patch) continue;
    const Cluster& k = set.clusters[i];
    const std::uint32_t patches = k.indexCount / 3, first = k.firstIndex / 3;
    const std::uint32_t samples = std::min({kAutoSamplesPerCluster, patches, budget});
    if (samples == 0) continue;
    budget -= samples;
    ClusterEstimate& e = estimates[i];
    e.patches = patches;
    e.levelOne = true;
    double front = 0, pixels = 0, triangles = 0;
    for (std::uint32_t j = 0; j < samples; ++j) {
      // Evenly spread over the cluster's triangles (meshoptimizer keeps neighbours together).
      const std::uint32_t t = first + std::uint32_t((std::uint64_t(2 * j + 1) * patches) / (2 * samples));
      const PatchCeilings::Sample s = mirror.sample(t);
      if (s.backFacing) continue;
      front += 1;
      pixels += s.pixels;
      triangles += double(s.level) * double(s.level);  // a patch at level n generates about n^2
      if (s.level > 1) e.levelOne = false;
    }
    const double scale = double(patches) / double(samples);
    e.frontPatches = front * scale;
    e.pixels = pixels * scale;
    e.triangles = triangles * scale;
    kinds[i] = cheapestKind(e, costs, lights);
  }
  // Subdivision at all costs a patch draw: where the clusters it won would cost less per pixel
  // together, they all go per pixel.
  double subdivision = costs.patchDrawUs, perPixel = 0;
  bool any = false;
  for (std::size_t i = 0; i < set.clusters.size(); ++i) {
    if (kinds[i] != ClusterKind::Patch) continue;
    if (estimates[i].patches == 0) return;  // past the draw's samples: subdivided anyway
    any = true;
    subdivision += subdivisionCost(estimates[i], costs);
    perPixel += perPixelCost(estimates[i], costs, lights);
  }
  if (!any || perPixel >= subdivision) return;
  for (ClusterKind& k : kinds)
    if (k == ClusterKind::Patch) k = ClusterKind::Phong;
}

}  // namespace fdphong::shading
