#include "shading/auto_mode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
    const std::uint32_t samples =
        std::min({std::clamp(wanted, kAutoSamplesPerCluster, kAutoMostSamplesPerCluster), budget});
    budget -= samples;
    chosen.clear();
    double below = 0;
    std::uint32_t m = 0;
    for (std::uint32_t j = 0; j < samples; ++j) {
      const double at = (double(j) + 0.5) / double(samples) * measuredPixels;
      while (m + 1 < measured && below + area[m] <= at) below += area[m++];
      chosen.push_back(first + m * stride);
    }
    // The mean, plus one standard error: with a few samples a cluster whose estimate came out low
    // by chance would stay Gouraud while the high ones are upgraded, and the frame would miss the
    // aim (WusonOBJ: RMSE 1.60 from 2 samples a cluster, 1.35 from 16, against an aim of 1.4).
    double sum = 0, squares = 0, error = 0;
    for (std::size_t j = 0; j < chosen.size(); ++j) {
      // A patch larger than the sampling step is drawn more than once, in a row: lit once.
      if (j == 0 || chosen[j] != chosen[j - 1]) error = mirror.gouraudError(chosen[j]);
      sum += error;
      squares += error * error;
    }
    const double mean = sum / double(samples);
    const double variance = samples > 1 ? std::max(squares - sum * mean, 0.0) / double(samples - 1) : mean * mean;
    e.gouraudError = mean + std::sqrt(variance / double(samples));
    if (e.gouraudError <= aim * aim) continue;  // Gouraud: nothing more to know
    // Subdivision costs at least its patches: where that alone is over lighting its pixels, per pixel.
    if (e.frontPatches * costs.patchUs >= perPixelCost(e, costs, lights)) continue;
    // What subdividing would generate and leave, from the first of the same samples.
    const std::uint32_t deeper = std::min<std::uint32_t>(samples, kAutoSubdivisionSamples);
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

namespace {

struct Upgrade {
  ClusterKind kind = ClusterKind::Phong;
  double gain = 0;  // squared error x pixels it removes
  double cost = 0;  // microseconds it adds
};

// Per pixel (error 0), or subdivided where its sampled levels leave at most `limit` (squared):
// whichever costs less (`cheapest`), or removes more error per microsecond.
Upgrade upgradeOf(const ClusterEstimate& e, const CostModel& costs, int lights, double target, double limit,
                  bool cheapest) {
  const Upgrade phong{ClusterKind::Phong, e.pixels * e.gouraudError, perPixelCost(e, costs, lights)};
  const double left = subdivisionError(e, kAutoSubdivisionAim * target);
  if (e.levelOne || left > limit) return phong;
  const Upgrade subdivided{ClusterKind::Patch, e.pixels * (e.gouraudError - left), subdivisionCost(e, costs)};
  if (cheapest) return subdivided.cost < phong.cost ? subdivided : phong;
  return subdivided.gain * phong.cost > phong.gain * subdivided.cost ? subdivided : phong;  // no division by 0
}

void keepPatchDrawWorthIt(const std::vector<ClusterEstimate>& estimates, const CostModel& costs, int lights,
                          std::vector<ClusterKind>& kinds);

}  // namespace

void AutoFramePrice::record(const Part& part) {
  recorded_ = true;
  current_.gouraudError += part.gouraudError;
  current_.pixels += part.pixels;
  current_.upgrades.insert(current_.upgrades.end(), part.upgrades.begin(), part.upgrades.end());
  lastPart_ = part;
}

void AutoFramePrice::endFrame() {
  if (recorded_) {
    last_ = std::move(current_);
    std::sort(last_.upgrades.begin(), last_.upgrades.end(),
              [](const auto& a, const auto& b) { return a.first * b.second > b.first * a.second; });
    known_ = true;
    pricedAim_ = -1;
  }
  recorded_ = false;
  current_ = Part{};
}

double AutoFramePrice::price(double aim) {
  if (aim == pricedAim_) return price_;
  pricedAim_ = aim;
  double excess = last_.gouraudError - aim * aim * last_.pixels;
  price_ = std::numeric_limits<double>::infinity();  // within the aim: no upgrade
  for (const auto& [gain, cost] : last_.upgrades) {
    if (excess <= 0) break;
    excess -= gain;
    price_ = cost > 0 ? gain / cost : std::numeric_limits<double>::max();
  }
  if (excess > 0) price_ = 0;  // every upgrade that removes error, and still over the aim
  return price_;
}

void allocateKinds(const std::vector<ClusterEstimate>& estimates, const CostModel& costs, int lights,
                   double errorTarget, std::vector<ClusterKind>& kinds, AutoFramePrice* frame) {
  const double target = std::max(errorTarget, 1e-3), aim = kAutoAim * target;
  if (frame) {
    // The draw's part of the frame, whatever the price: Gouraud's error and every upgrade.
    AutoFramePrice::Part part;
    std::vector<std::pair<std::size_t, Upgrade>> best;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      if (kinds[i] != ClusterKind::Patch || estimates[i].patches == 0) continue;
      const ClusterEstimate& e = estimates[i];
      part.gouraudError += e.pixels * e.gouraudError;
      part.pixels += e.pixels;
      if (e.gouraudError <= 0) continue;
      best.emplace_back(i, upgradeOf(e, costs, lights, target, e.gouraudError, false));
      part.upgrades.emplace_back(best.back().second.gain, best.back().second.cost);
    }
    frame->record(part);
    if (frame->known()) {
      // Where the frame as a whole is within its aim as Gouraud, every cluster is Gouraud; else a
      // cluster over the target on its own still takes the cheapest upgrade that meets it (the
      // estimates are samples, and a draw's pixels overlap: a frame short of error to spare keeps
      // each cluster's own promise), and the others those worth the frame's price.
      const double price = frame->price(aim);
      for (std::size_t i = 0; i < kinds.size(); ++i)
        if (kinds[i] == ClusterKind::Patch && estimates[i].patches > 0) kinds[i] = ClusterKind::Plain;
      if (price != std::numeric_limits<double>::infinity())
        for (const auto& [i, u] : best) {
          const ClusterEstimate& e = estimates[i];
          if (e.gouraudError > target * target)
            kinds[i] = upgradeOf(e, costs, lights, target, target * target, true).kind;
          else if (u.gain > 0 && u.gain >= price * u.cost)
            kinds[i] = u.kind;
        }
      keepPatchDrawWorthIt(estimates, costs, lights, kinds);
      return;
    }
  }
  // Gouraud first, except where a cluster is over the target on its own; what the draw's pixels
  // then hold over the aim is the excess the upgrades must remove.
  double excess = 0;
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (kinds[i] != ClusterKind::Patch || estimates[i].patches == 0) continue;
    const ClusterEstimate& e = estimates[i];
    excess += e.pixels * (e.gouraudError - aim * aim);
    if (e.gouraudError > target * target) {
      const Upgrade u = upgradeOf(e, costs, lights, target, target * target, true);
      kinds[i] = u.kind;
      excess -= u.gain;
    } else {
      kinds[i] = ClusterKind::Plain;
      if (e.gouraudError > 0) open.push_back(i);
    }
  }
  if (excess > 0) {
    std::vector<std::pair<std::size_t, Upgrade>> upgrades;
    for (std::size_t i : open)
      upgrades.emplace_back(i, upgradeOf(estimates[i], costs, lights, target, estimates[i].gouraudError, false));
    std::sort(upgrades.begin(), upgrades.end(), [](const auto& a, const auto& b) {
      return a.second.gain * b.second.cost > b.second.gain * a.second.cost;
    });
    for (const auto& [i, u] : upgrades) {
      if (excess <= 0) break;
      kinds[i] = u.kind;
      excess -= u.gain;
    }
  }
  keepPatchDrawWorthIt(estimates, costs, lights, kinds);
}

namespace {

// Subdivision at all costs a patch draw: where the clusters it won would cost less per pixel
// together, they all go per pixel.
void keepPatchDrawWorthIt(const std::vector<ClusterEstimate>& estimates, const CostModel& costs, int lights,
                          std::vector<ClusterKind>& kinds) {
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

}  // namespace

void chooseAutoKinds(const ClusterSet& set, const PatchCeilings& mirror, const CostModel& costs, int lights,
                     double errorTarget, std::vector<ClusterKind>& kinds, std::vector<ClusterEstimate>& estimates,
                     AutoFramePrice* frame) {
  estimateClusters(set, mirror, kinds, costs, lights, errorTarget, estimates);
  allocateKinds(estimates, costs, lights, errorTarget, kinds, frame);
}

}  // namespace fdphong::shading
