// FrameBudget against simulated frame-time models: a fixed cost plus triangles ~ 1 / target (what
// adaptive subdivision measures), with and without noise. It settles within 20 frames, does not
// oscillate, meets the budget (<= 1.25x) whenever the budget is reachable, clamps where it is
// not, gives a finer target for a larger budget, and starts again on reset().
#include <fdphong/frame_budget.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace fdphong {
namespace {

// Frame time at error target t: fixed + variable / t^elasticity, times noise.
struct Scene {
  double fixed, variable, elasticity;
  double at(double t) const { return fixed + variable / std::pow(t, elasticity); }
};

struct Trace {
  std::vector<float> targets;
  std::vector<double> times;
};

Trace drive(FrameBudget& b, const Scene& s, int frames, double noise = 0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-noise, noise);
  Trace r;
  for (int f = 0; f < frames; ++f) {
    const double t = s.at(b.errorTarget()) * (1 + jitter(rng));
    r.targets.push_back(b.errorTarget());
    r.times.push_back(t);
    b.update(t);
  }
  return r;
}

double medianOfLast(const std::vector<double>& v, std::size_t n) {
  std::vector<double> tail(v.end() - std::ptrdiff_t(n), v.end());
  std::sort(tail.begin(), tail.end());
  return tail[n / 2];
}

const Scene kScenes[] = {{4, 20, 1.0}, {10, 40, 0.6}, {2, 6, 0.3}, {1, 200, 1.0}};

TEST(FrameBudget, SettlesWithin20FramesAndMeetsAReachableBudget) {
  for (const Scene& s : kScenes)
    for (double budgetFactor : {2.0, 3.0, 6.0}) {  // budgets of 2x, 3x and 6x the coarsest frame
      const double budget = budgetFactor * s.at(64);
      FrameBudget b({budget});
      Trace r = drive(b, s, 40);
      EXPECT_GT(b.framesToSettle(), 0u) << "fixed " << s.fixed << " budget " << budget;
      EXPECT_LE(b.framesToSettle(), 20u) << "fixed " << s.fixed << " budget " << budget;
      EXPECT_LE(medianOfLast(r.times, 10), 1.25 * budget) << "fixed " << s.fixed << " budget " << budget;
      // Settled means settled: the last 20 frames keep one target (no oscillation).
      for (int f = 20; f < 40; ++f) EXPECT_EQ(r.targets[std::size_t(f)], r.targets[39]) << "frame " << f;
    }
}

TEST(FrameBudget, HoldsUnderNoiseWithoutOscillating) {
  for (const Scene& s : kScenes) {
    const double budget = 3 * s.at(64);
    FrameBudget b({budget});
    Trace r = drive(b, s, 60, 0.15, 7);
    EXPECT_LE(medianOfLast(r.times, 10), 1.25 * budget);
    int reversals = 0;
    for (std::size_t f = 22; f < r.targets.size(); ++f) {
      double a = r.targets[f - 1] - r.targets[f - 2], c = r.targets[f] - r.targets[f - 1];
      reversals += (a > 0 && c < 0) || (a < 0 && c > 0);
    }
    EXPECT_LE(reversals, 2) << "fixed " << s.fixed << ": the target swings with the noise";
  }
}

TEST(FrameBudget, ALargerBudgetNeverGivesACoarserTarget) {
  for (const Scene& s : kScenes) {
    float previous = 1e9f;
    for (double budgetFactor : {1.5, 2.0, 3.0, 5.0, 8.0, 20.0}) {
      FrameBudget b({budgetFactor * s.at(64)});
      drive(b, s, 40);
      EXPECT_LE(b.errorTarget(), previous * 1.1f) << "fixed " << s.fixed << " budget x" << budgetFactor;
      previous = b.errorTarget();
    }
  }
}

TEST(FrameBudget, ClampsWhereTheBudgetCannotBeMetOrIsGenerous) {
  const Scene s{4, 20, 1.0};
  FrameBudget tight({1.0});  // under the fixed cost: coarsest target
  drive(tight, s, 40);
  EXPECT_EQ(tight.errorTarget(), tight.settings().maxErrorTarget);
  EXPECT_TRUE(tight.settled());
  FrameBudget generous({1000.0});
  drive(generous, s, 40);
  EXPECT_EQ(generous.errorTarget(), generous.settings().minErrorTarget);
}

TEST(FrameBudget, ResetStartsAgainAndBadTimesAreIgnored) {
  FrameBudget b({30.0});
  drive(b, {4, 20, 1.0}, 30);
  EXPECT_NE(b.errorTarget(), 2.0f);
  b.reset();
  EXPECT_EQ(b.errorTarget(), 2.0f);
  EXPECT_EQ(b.framesToSettle(), 0u);
  for (double bad : {0.0, -3.0, std::nan(""), std::numeric_limits<double>::infinity()}) EXPECT_EQ(b.update(bad), 2.0f);
}

}  // namespace
}  // namespace fdphong
