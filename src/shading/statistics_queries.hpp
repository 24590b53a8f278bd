// The counters of a draw: GL_PRIMITIVES_GENERATED and GL_TIME_ELAPSED queries, the evaluation
// invocations (ARB_pipeline_statistics_query) and the four atomic counters of the control stage's
// patch decisions.
//
// Each draw measures into its own slot of a ring, and nothing is read until the host asks for
// Stats. Polling or reusing a query whose draw the driver has not finished costs far more than the
// query: llvmpipe flushes its scene to answer a poll and finishes all rendering before a query still
// in flight is begun again (lp_query.c), so one query set reused draw after draw (and polled before
// each) cut a 115-mesh frame into 115 scenes, each loading and storing the whole framebuffer:
// measured, 2CylinderEngine Gouraud at 1920x1080, 47 ms a frame against 26 ms without queries.
// With the ring a slot comes back only kSlots draws later, normally in a later frame, whose
// rendering the host has flushed; its unread results are then read if they are in (for the batch
// sizer), never waited for.
#pragma once

#include "gl/handle.hpp"

#include <fdphong/renderer.hpp>

#include <array>
#include <optional>

namespace fdphong::shading {

/// What one draw measures.
struct Measurements {
  bool queries = false;      ///< primitives generated and GPU time
  bool invocations = false;  ///< evaluation-stage invocations
  bool counters = false;     ///< the patch counters (a variant built with FDPHONG_STATS)
  bool triangleCounters = false;  ///< mixed mode's counters (FDPHONG_MIXED_STATS), in the same buffer
  bool any() const { return queries || invocations || counters || triangleCounters; }
};

/// A draw's Stats completed with what its slot measured.
struct MeasuredDraw {
  Stats stats;
  Measurements read;
};

class StatisticsQueries {
 public:
  static constexpr std::size_t kSlots = 64;
  static StatisticsQueries create(const gl::Functions& gl);

  /// Moves to the next slot, for a new draw. If that slot holds an older draw whose results were
  /// never read, they are returned when the GPU has produced them (no wait), else dropped.
  std::optional<MeasuredDraw> advance();
  /// Zeroes the current slot's patch counters and binds them at `binding` (inside the draw's StateGuard).
  void bindCounters(GLuint binding);
  void begin(const Measurements& what);
  /// Ends the current slot's queries; `stats` is what the draw knows without them (patches, draw calls).
  void end(const Stats& stats);

  /// The last draw's Stats, completed with its measurements, waiting for the GPU; nullopt when they
  /// were read already (or nothing was measured).
  std::optional<MeasuredDraw> resolveLast();

 private:
  struct Slot {
    gl::Buffer counterBuffer;
    gl::Query primitives, invocations, time;
    Measurements pending;
    Stats stats;
  };
  void read(Slot& slot, Stats& stats) const;

  const gl::Functions* gl_ = nullptr;
  std::array<Slot, kSlots> slots_;
  std::size_t current_ = kSlots - 1;
};

}  // namespace fdphong::shading
