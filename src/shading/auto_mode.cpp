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

std::uint32_t everyLight(int lights) { return lights >= 32 ? ~0u : (1u << std::max(lights, 0)) - 1u; }

int lightsIn(std::uint32_t mask) {
  int n = 0;
  for (; mask != 0; mask &= mask - 1) ++n;
  return n;
}

namespace {

// The mean of the samples' errors plus one standard error (estimateClusters says why).
double meanPlusStandardError(const std::vector<double>& errors) {
  const double samples = double(errors.size());
  double sum = 0, squares = 0;
  for (double error : errors) sum += error, squares += error * error;
  const double mean = sum / samples;
  const double variance = errors.size() > 1 ? std::max(squares - sum * mean, 0.0) / (samples - 1) : mean * mean;
  return mean + std::sqrt(variance / samples);
}

// The per-pixel ladder of a cluster over the aim as Gouraud (ClusterEstimate::pixelLightMask). Its
// first step lights per pixel every light whose highlight may fall on the cluster (`highlights`,
// the H-test per light over the cluster's cones): samples cannot be trusted to choose among those
// (a highlight narrower than their spacing, on a patch not sampled, stays per vertex; WusonOBJ came
// to RMSE 2.47 at target 2 with lights chosen from samples alone). What the other lights miss is
// their diffuse terms and specular tails, smooth, which the samples do measure. Then one light at a
// time, the one whose per-pixel lighting removes the most sampled error; the ladder ends where what
// is left is negligible, at kAutoMostPixelLights steps, or with every light but one.
void estimatePixelLights(const std::vector<PatchCeilings::LightSplit>& splits, const std::vector<std::uint32_t>& sample,
                         int lights, std::uint32_t highlights, double aim, ClusterEstimate& e) {
  std::vector<double> errors(sample.size());
  const auto errorOf = [&](std::uint32_t mask) {
    for (std::size_t j = 0; j < sample.size(); ++j) errors[j] = splits[sample[j]].error(mask);
    return meanPlusStandardError(errors);
  };
  std::uint32_t mask = highlights & everyLight(lights);
  double error = mask ? errorOf(mask) : e.gouraudError;
  if (mask) {
    if (lightsIn(mask) >= lights) return;  // every light: no ladder
    e.pixelLightMask[0] = mask;
    e.pixelLightError[0] = error;
    e.pixelLightSteps = 1;
  }
  while (e.pixelLightSteps < kAutoMostPixelLights && lightsIn(mask) < lights - 1 && error > 1e-3 * aim * aim) {
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t bestMask = 0;
    for (int i = 0; i < lights; ++i) {
      if (mask >> i & 1u) continue;
      const double tried = errorOf(mask | 1u << i);
      if (tried < best) best = tried, bestMask = mask | 1u << i;
    }
    mask = bestMask;
    error = best;
    e.pixelLightMask[std::size_t(e.pixelLightSteps)] = mask;
    e.pixelLightError[std::size_t(e.pixelLightSteps)] = error;
    ++e.pixelLightSteps;
  }
}

}  // namespace

void estimateClusters(const ClusterSet& set, const PatchCeilings& mirror, const std::vector<ClusterKind>& kinds,
                      const CostModel& costs, int lights, double errorTarget, std::vector<ClusterEstimate>& estimates,
                      const std::vector<std::uint32_t>* highlights) {
  estimates.assign(set.clusters.size(), ClusterEstimate{});
  const double aim = kAutoAim * std::max(errorTarget, 1e-3);
  std::uint32_t budget = kAutoSamplesPerDraw;
  std::vector<double> area;
  std::vector<std::uint32_t> chosen, sample;
  std::vector<PatchCeilings::LightSplit> splits;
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
    // Per pixel with the lights that matter only: the same samples, split by light.
    if (lights > 1) {
      splits.resize(std::max(splits.size(), chosen.size()));
      sample.clear();
      std::uint32_t unique = 0;
      for (std::size_t j = 0; j < chosen.size(); ++j) {
        if (j == 0 || chosen[j] != chosen[j - 1]) mirror.lightSplit(chosen[j], splits[unique++]);
        sample.push_back(unique - 1);
      }
      // The lights whose highlight may fall on one of its patches (and on the cluster's cones).
      std::uint32_t mask = 0;
      for (std::uint32_t t = first; t < first + patches && mask != everyLight(lights); ++t)
        mask |= mirror.highlightLights(t);
      if (highlights) mask &= (*highlights)[i];
      estimatePixelLights(splits, sample, lights, mask, aim, e);
    }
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

// One way to draw a cluster: Gouraud, per pixel with some lights (`lights`, the others per vertex)
// or all of them, or subdivided; what it adds to Gouraud's cost (us) and the error it leaves.
struct Option {
  ClusterKind kind = ClusterKind::Plain;
  std::uint32_t lights = 0;
  double cost = 0, error = 0;
};

// The cluster's ways: per pixel with each step of its ladder and with every light (error 0), and
// subdivision where it has levels above 1. Some lights per pixel cost one light more than they
// hold: the loop over the mask's bits and the per-vertex colour's varyings (builtin:slivers:1 at
// 1080p: every light through that loop 38 ms, through the Phong program's unrolled lights 35 ms,
// 3.2 ms a light).
std::vector<Option> optionsOf(const ClusterEstimate& e, const CostModel& costs, int lights, double target) {
  std::vector<Option> options;
  for (int k = 0; k < e.pixelLightSteps; ++k) {
    const std::uint32_t mask = e.pixelLightMask[std::size_t(k)];
    options.push_back({ClusterKind::Phong, mask, perPixelCost(e, costs, lightsIn(mask) + 1),
                       e.pixelLightError[std::size_t(k)]});
  }
  options.push_back({ClusterKind::Phong, everyLight(lights), perPixelCost(e, costs, lights), 0.0});
  if (!e.levelOne)
    options.push_back(
        {ClusterKind::Patch, 0, subdivisionCost(e, costs), subdivisionError(e, kAutoSubdivisionAim * target)});
  return options;
}

// The cheapest way that leaves at most `limit` (squared error); every light per pixel leaves 0.
Option cheapestWithin(const std::vector<Option>& options, double limit, bool perPixelOnly = false) {
  Option best{ClusterKind::Plain, 0, std::numeric_limits<double>::infinity(), 0};
  for (const Option& o : options)
    if (o.error <= limit && o.cost < best.cost && (!perPixelOnly || o.kind == ClusterKind::Phong)) best = o;
  return best;
}

// The lower convex hull of the ways from Gouraud (no cost, its error): steps of falling error per
// microsecond, each its gain (squared error x pixels it removes) and cost over the step before.
struct Step {
  Option to;
  double gain = 0, cost = 0;
};
std::vector<Step> stepsOf(const ClusterEstimate& e, const std::vector<Option>& options) {
  std::vector<Step> steps;
  Option at{ClusterKind::Plain, 0, 0.0, e.gouraudError};
  for (;;) {
    const Option* next = nullptr;
    double steepest = -1;
    for (const Option& o : options) {
      if (!(o.error < at.error)) continue;
      const double slope =
          o.cost <= at.cost ? std::numeric_limits<double>::infinity() : (at.error - o.error) / (o.cost - at.cost);
      if (slope > steepest || (slope == steepest && o.error < next->error)) steepest = slope, next = &o;
    }
    if (!next) return steps;
    steps.push_back({*next, e.pixels * (at.error - next->error), next->cost - at.cost});
    at = *next;
  }
}

void keepPatchDrawWorthIt(const std::vector<ClusterEstimate>& estimates, const CostModel& costs, int lights,
                          double target, std::vector<ClusterKind>& kinds, std::vector<std::uint32_t>& pixelLights);

// At most kAutoMostLightSets sets of lights per pixel: the sets of the fewest pixels go to every light.
void keepLightSetsFew(const std::vector<ClusterEstimate>& estimates, int lights, const std::vector<ClusterKind>& kinds,
                      std::vector<std::uint32_t>& pixelLights) {
  std::vector<std::pair<double, std::uint32_t>> sets;  // pixels, lights
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (kinds[i] != ClusterKind::Phong || pixelLights[i] == everyLight(lights)) continue;
    auto at = std::find_if(sets.begin(), sets.end(), [&](const auto& s) { return s.second == pixelLights[i]; });
    if (at == sets.end()) at = sets.insert(sets.end(), {0.0, pixelLights[i]});
    at->first += estimates[i].pixels;
  }
  if (sets.size() <= kAutoMostLightSets) return;
  std::sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  sets.resize(kAutoMostLightSets);
  for (std::size_t i = 0; i < kinds.size(); ++i)
    if (kinds[i] == ClusterKind::Phong &&
        std::none_of(sets.begin(), sets.end(), [&](const auto& s) { return s.second == pixelLights[i]; }))
      pixelLights[i] = everyLight(lights);
}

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
                   double errorTarget, std::vector<ClusterKind>& kinds, AutoFramePrice* frame,
                   std::vector<std::uint32_t>* pixelLightsOut) {
  const double target = std::max(errorTarget, 1e-3), aim = kAutoAim * target;
  std::vector<std::uint32_t> own;
  std::vector<std::uint32_t>& pixelLights = pixelLightsOut ? *pixelLightsOut : own;
  pixelLights.assign(kinds.size(), everyLight(lights));
  const auto take = [&](std::size_t i, const Option& o) {
    kinds[i] = o.kind;
    pixelLights[i] = o.kind == ClusterKind::Phong ? o.lights : everyLight(lights);
  };
  if (frame) {
    // The draw's part of the frame, whatever the price: Gouraud's error and every step.
    AutoFramePrice::Part part;
    std::vector<std::pair<std::size_t, std::vector<Step>>> open;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      if (kinds[i] != ClusterKind::Patch || estimates[i].patches == 0) continue;
      const ClusterEstimate& e = estimates[i];
      part.gouraudError += e.pixels * e.gouraudError;
      part.pixels += e.pixels;
      if (e.gouraudError <= 0) continue;
      open.emplace_back(i, stepsOf(e, optionsOf(e, costs, lights, target)));
      for (const Step& s : open.back().second) part.upgrades.emplace_back(s.gain, s.cost);
    }
    frame->record(part);
    if (frame->known()) {
      // Where the frame as a whole is within its aim as Gouraud, every cluster is Gouraud; else a
      // cluster over the target on its own still takes the cheapest way that meets it (the
      // estimates are samples, and a draw's pixels overlap: a frame short of error to spare keeps
      // each cluster's own promise), and the others the steps worth the frame's price.
      const double price = frame->price(aim);
      for (std::size_t i = 0; i < kinds.size(); ++i)
        if (kinds[i] == ClusterKind::Patch && estimates[i].patches > 0) kinds[i] = ClusterKind::Plain;
      if (price != std::numeric_limits<double>::infinity())
        for (const auto& [i, steps] : open) {
          const ClusterEstimate& e = estimates[i];
          if (e.gouraudError > target * target) {
            take(i, cheapestWithin(optionsOf(e, costs, lights, target), target * target));
            continue;
          }
          for (const Step& s : steps) {
            if (!(s.gain > 0 && s.gain >= price * s.cost)) break;
            take(i, s.to);
          }
        }
      keepPatchDrawWorthIt(estimates, costs, lights, target, kinds, pixelLights);
      keepLightSetsFew(estimates, lights, kinds, pixelLights);
      return;
    }
  }
  // Gouraud first, except where a cluster is over the target on its own; what the draw's pixels
  // then hold over the aim is the excess the steps must remove, the steepest first.
  double excess = 0;
  struct Candidate {
    std::size_t cluster, index;
    Step step;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (kinds[i] != ClusterKind::Patch || estimates[i].patches == 0) continue;
    const ClusterEstimate& e = estimates[i];
    excess += e.pixels * (e.gouraudError - aim * aim);
    const std::vector<Option> options = optionsOf(e, costs, lights, target);
    if (e.gouraudError > target * target) {
      const Option o = cheapestWithin(options, target * target);
      take(i, o);
      excess -= e.pixels * (e.gouraudError - o.error);
    } else {
      kinds[i] = ClusterKind::Plain;
      if (e.gouraudError <= 0) continue;
      const std::vector<Step> steps = stepsOf(e, options);
      for (std::size_t j = 0; j < steps.size(); ++j) candidates.push_back({i, j, steps[j]});
    }
  }
  if (excess > 0) {
    // A cluster's steps fall in gain per microsecond: in this order each comes after the one before.
    std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
      return a.step.gain * std::max(b.step.cost, 0.0) > b.step.gain * std::max(a.step.cost, 0.0);
    });
    for (const Candidate& c : candidates) {
      if (excess <= 0) break;
      take(c.cluster, c.step.to);
      excess -= c.step.gain;
    }
  }
  keepPatchDrawWorthIt(estimates, costs, lights, target, kinds, pixelLights);
  keepLightSetsFew(estimates, lights, kinds, pixelLights);
}

namespace {

// Subdivision at all costs a patch draw: where the clusters it won would cost less per pixel
// together, each leaving no more than subdivision would, they all go per pixel.
void keepPatchDrawWorthIt(const std::vector<ClusterEstimate>& estimates, const CostModel& costs, int lights,
                          double target, std::vector<ClusterKind>& kinds, std::vector<std::uint32_t>& pixelLights) {
  double subdivision = costs.patchDrawUs, perPixel = 0;
  std::vector<std::pair<std::size_t, Option>> instead;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (kinds[i] != ClusterKind::Patch) continue;
    if (estimates[i].patches == 0) return;  // past the draw's samples: subdivided anyway
    const ClusterEstimate& e = estimates[i];
    subdivision += subdivisionCost(e, costs);
    const Option o =
        cheapestWithin(optionsOf(e, costs, lights, target), subdivisionError(e, kAutoSubdivisionAim * target), true);
    perPixel += o.cost;
    instead.emplace_back(i, o);
  }
  if (instead.empty() || perPixel >= subdivision) return;
  for (const auto& [i, o] : instead) kinds[i] = ClusterKind::Phong, pixelLights[i] = o.lights;
}

}  // namespace

void chooseAutoKinds(const ClusterSet& set, const PatchCeilings& mirror, const CostModel& costs, int lights,
                     double errorTarget, std::vector<ClusterKind>& kinds, std::vector<ClusterEstimate>& estimates,
                     AutoFramePrice* frame, std::vector<std::uint32_t>* pixelLights,
                     const std::vector<std::uint32_t>* highlights) {
  estimateClusters(set, mirror, kinds, costs, lights, errorTarget, estimates, highlights);
  allocateKinds(estimates, costs, lights, errorTarget, kinds, frame, pixelLights);
}

}  // namespace fdphong::shading
