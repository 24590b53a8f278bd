#include "shading/auto_mode.hpp"

#include <algorithm>
#include <cmath>

namespace fdphong::shading {

float autoSubdivisionTarget(float errorTarget) { return float(kAutoSubdivisionAim * double(errorTarget)); }

double subdivisionError(const ClusterEstimate& e, double target) {
  if (e.levelOne) return e.gouraudError;
  return std::min(e.gouraudError, std::max(e.subdividedError, 0.85 * 0.85 * target * target));
}

// What each adds to the Gouraud path's cost of the same triangles: the patch path with its
// generated triangles, or the lighting of every covered pixel.
double subdivisionCost(const ClusterEstimate& e, const CostModel& costs) {
  return e.frontPatches * costs.patchUs + std::max(e.triangles - e.frontPatches, 0.0) * costs.generatedTriangleUs;
}
double perPixelCost(const ClusterEstimate& e, const CostModel& costs, int lights) {
  return e.pixels * double(std::max(lights, 1)) * costs.pixelLightUs;
}

void estimateClusters(const ClusterSet& set, const PatchCeilings& mirror, const std::vector<ClusterKind>& kinds,
                      const CostModel& costs, int lights, double errorTarget, std::vector<ClusterEstimate>& estimates) {
  estimates.assign(set.clusters.size(), ClusterEstimate{});
  const double aim = kAutoAim * std::max(errorTarget, 1e-3);
  std::uint32_t budget = kAutoSamplesPerDraw;
  std::vector<double> area;
  std::vector<std::uint32_t> chosen;
  for (std::size_t i = 0; i < set.clusters.size() && budget > 0; ++i) {
    if (kinds[i] != ClusterKind::Patch) continue;
    const Cluster& k = set.clusters[i];
    const std::uint32_t patches = k.indexCount / 3, first = k.firstIndex / 3;
    if (patches == 0) continue;
    ClusterEstimate& e = estimates[i];
    e.patches = patches;
    e.levelOne = true;
    // The pixels of every patch, or of every stride-th one in a cluster of more than
    // kAutoMeasuredPatches; the samples then with probability in proportion to them (systematic
    // sampling along their running sum), so the plain mean of the samples' errors estimates the
    // cluster's mean over its pixels.
    const std::uint32_t stride = (patches + kAutoMeasuredPatches - 1) / kAutoMeasuredPatches;
    const std::uint32_t measured = (patches + stride - 1) / stride;
    area.resize(measured);
    double front = 0;
    for (std::uint32_t m = 0; m < measured; ++m) {
      area[m] = mirror.pixels(first + m * stride);
      e.pixels += area[m];
      front += area[m] > 0;
    }
    const double scale = double(patches) / double(measured);
    e.frontPatches = front * scale;
    if (e.pixels <= 0) continue;
    const double measuredPixels = e.pixels;
    e.pixels *= scale;
    const std::uint32_t wanted = std::uint32_t(std::ceil(e.pixels / kAutoPixelsPerSample));
    const std::uint32_t samples = std::min({std::clamp(wanted, kAutoSamplesPerCluster, kAutoMostSamplesPerCluster), budget});
    budget -= samples;
    chosen.clear();
    double below = 0;
    std::uint32_t m = 0;
    for (std::uint32_t j = 0; j < samples; ++j) {
      const double at = (double(j) + 0.5) / double(samples) * measuredPixels;
      while (m + 1 < measured && below + area[m] <= at) below += area[m++];
      chosen.push_back(first + m * stride);
    }
    for (std::uint32_t c : chosen) e.gouraudError += mirror.gouraudError(c);
    e.gouraudError /= double(samples);
    if (e.gouraudError <= aim * aim) continue;  // Gouraud: nothing more to know
    // Subdivision costs at least its patches: where that alone is over lighting its pixels, per pixel.
    if (e.frontPatches * costs.patchUs >= perPixelCost(e, costs, lights)) continue;
    // What subdividing would generate and leave, from the first of the same samples.
    const std::uint32_t deeper = std::min<std::uint32_t>(samples, kAutoSamplesPerCluster);
    double perPatch = 0;
    for (std::uint32_t j = 0; j < deeper; ++j) {
      const PatchCeilings::Subdivided s = mirror.subdivided(chosen[j * samples / deeper]);
      perPatch += double(s.level) * double(s.level);  // a patch at level n generates about n^2
      e.subdividedError += s.error;
      if (s.level > 1) e.levelOne = false;
    }
    e.triangles = perPatch / double(deeper) * e.frontPatches;
    e.subdividedError /= double(deeper);
  }
}

void allocateKinds(const std::vector<ClusterEstimate>& estimates, const CostModel& costs, int lights, double errorTarget,
                   std::vector<ClusterKind>& kinds) {
  const double target = std::max(errorTarget, 1e-3), aim = kAutoAim * target;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (kinds[i] != ClusterKind::Patch || estimates[i].patches == 0) continue;
    const ClusterEstimate& e = estimates[i];
    if (e.gouraudError <= aim * aim) {
      kinds[i] = ClusterKind::Plain;
      continue;
    }
    // Per pixel meets any target; subdivision where its samples' levels meet the aim and it costs less.
    const bool subdivisionMeets = !e.levelOne && subdivisionError(e, kAutoSubdivisionAim * target) <= aim * aim;
    kinds[i] = subdivisionMeets && subdivisionCost(e, costs) < perPixelCost(e, costs, lights) ? ClusterKind::Patch
                                                                                               : ClusterKind::Phong;
  }
  // Subdivision at all costs a patch draw: where the clusters it won would cost less per pixel
  // together, they all go per pixel.
  double subdivision = costs.patchDrawUs, perPixel = 0;
  bool any = false;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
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

void chooseAutoKinds(const ClusterSet& set, const PatchCeilings& mirror, const CostModel& costs, int lights,
                     double errorTarget, std::vector<ClusterKind>& kinds, std::vector<ClusterEstimate>& estimates) {
  estimateClusters(set, mirror, kinds, costs, lights, errorTarget, estimates);
  allocateKinds(estimates, costs, lights, errorTarget, kinds);
}

}  // namespace fdphong::shading
