#include <fdphong/frame_budget.hpp>

#include <algorithm>
#include <cmath>

namespace fdphong {

FrameBudget::FrameBudget() : FrameBudget(Settings{}) {}

FrameBudget::FrameBudget(Settings settings) : settings_(settings) {
  settings_.minErrorTarget = std::max(settings_.minErrorTarget, 1e-3f);
  settings_.maxErrorTarget = std::max(settings_.maxErrorTarget, settings_.minErrorTarget);
  reset();
}

void FrameBudget::reset() {
  target_ = std::clamp(settings_.initialErrorTarget, settings_.minErrorTarget, settings_.maxErrorTarget);
  recentCount_ = 0;
  haveLast_ = false;
  updates_ = steadyFor_ = settledAt_ = 0;
}

void FrameBudget::setBudget(double budgetMs) {
  settings_.budgetMs = budgetMs;
  recentCount_ = 0;
  steadyFor_ = 0;
  settledAt_ = 0;
  updates_ = 0;
}

bool FrameBudget::settled(std::size_t frames) const { return steadyFor_ >= frames; }

float FrameBudget::update(double frameMs) {
  if (!(frameMs > 0) || !std::isfinite(frameMs) || !(settings_.budgetMs > 0)) return target_;
  ++updates_;
  // The median of the last three frames at this target (fewer right after a change).
  recent_[recentCount_ % 3] = frameMs;
  ++recentCount_;
  double sorted[3] = {recent_[0], recent_[1], recent_[2]};
  const std::size_t n = std::min<std::size_t>(recentCount_, 3);
  std::sort(sorted, sorted + n);
  const double measured = sorted[n / 2];

  const double logTarget = std::log(double(target_));
  const double logTime = std::log(measured);
  const double error = logTime - std::log(settings_.aim * settings_.budgetMs);  // > 0: too slow
  float next = target_;
  // Hysteresis: once settled, only a clear change (twice the band) moves the target again, so
  // frame-to-frame noise does not.
  const double band = settled() ? 2 * settings_.deadBand : settings_.deadBand;
  if (std::abs(error) > std::log1p(band)) {
    // Sensitivity of log(time) to log(target): frame time falls as the target rises, typically
    // with a slope of -0.2 .. -1 (a fixed cost plus triangles ~ 1 / target). Measured by the secant
    // over the last step when it moved enough, clamped; -0.5 until then.
    double slope = -0.5;
    if (haveLast_ && std::abs(logTarget - lastLogTarget_) > 0.2)
      slope = std::clamp((logTime - lastLogTime_) / (logTarget - lastLogTarget_), -2.0, -0.15);
    double step = -settings_.gain * error / slope;
    step = std::clamp(step, -std::log(4.0), std::log(4.0));  // at most 4x per frame
    next = std::clamp(float(std::exp(logTarget + step)), settings_.minErrorTarget, settings_.maxErrorTarget);
  }
  const bool moved = std::abs(std::log(double(next)) - logTarget) > std::log(1.1);
  if (next != target_) {
    lastLogTarget_ = logTarget;
    lastLogTime_ = logTime;
    haveLast_ = true;
    target_ = next;
    recentCount_ = 0;  // new target: new frames
  }
  steadyFor_ = moved ? 0 : steadyFor_ + 1;
  if (settledAt_ == 0 && settled()) settledAt_ = updates_;
  return target_;
}

}  // namespace fdphong
