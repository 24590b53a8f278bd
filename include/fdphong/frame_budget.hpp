// fdphong/frame_budget.hpp: a frame-time budget for adaptive subdivision (the paper's "it can
// control rendering quality dynamically"). FrameBudget steers Config::errorTarget from frame to
// frame so the frames the host measures meet a budget at the best quality they can. It owns no
// clock and no GL: the host times its frames however it likes and feeds the times in.
//
//   FrameBudget budget({/*budgetMs*/ 12.0});
//   each frame: config.errorTarget = budget.errorTarget(); renderer.setConfig(config);
//               draw, measure ms; budget.update(ms);
//   scene or viewport changed: budget.reset();
//
// The controller works on log(target): a frame over the budget raises the target (coarser, fewer
// triangles), one under it lowers it, by a damped step sized with the measured sensitivity of the
// frame time to the target (a secant over the last two targets, clamped). Frames within the dead
// band around the aim (a little under the budget, so noise does not push it over) leave the
// target alone, and once settled only twice that band moves it again; the median of the last three
// frames is what is compared, so one slow frame does not move it. The target stays within
// [minErrorTarget, maxErrorTarget].
#pragma once

#include <cstddef>

namespace fdphong {

class FrameBudget {
 public:
  struct Settings {
    double budgetMs = 16.6;  ///< the frame time to meet
    float initialErrorTarget = 2.0f;  ///< where reset() starts
    float minErrorTarget = 0.5f;  ///< the finest target it asks for (1/255 units)
    float maxErrorTarget = 64.0f;  ///< the coarsest
    double aim = 0.9;  ///< fraction of the budget aimed at
    double deadBand = 0.1;  ///< relative band around the aim that leaves the target alone
    double gain = 0.7;  ///< fraction of the estimated correction applied per frame
  };

  FrameBudget();
  explicit FrameBudget(Settings settings);

  /// The error target for the next frame.
  float errorTarget() const { return target_; }
  /// The frame drawn at errorTarget() took `frameMs`: moves the target, returns the new one.
  /// Non-finite or non-positive times are ignored.
  float update(double frameMs);
  /// Starts again from the initial target (call when the scene or the viewport changes).
  void reset();
  /// True once the last `frames` updates left the target within 10% of where it is (or pinned at
  /// a clamp): the controller has settled.
  bool settled(std::size_t frames = 5) const;
  /// Frames since reset() until the controller first settled; 0 while it has not.
  std::size_t framesToSettle() const { return settledAt_; }

  const Settings& settings() const { return settings_; }
  /// A new budget (keeps the current target as the starting point).
  void setBudget(double budgetMs);

 private:
  Settings settings_;
  float target_ = 2.0f;
  double recent_[3] = {0, 0, 0};  // last frame times at the current target
  std::size_t recentCount_ = 0;
  double lastLogTarget_ = 0, lastLogTime_ = 0;  // the previous step, for the secant
  bool haveLast_ = false;
  std::size_t updates_ = 0, steadyFor_ = 0, settledAt_ = 0;
};

}  // namespace fdphong
