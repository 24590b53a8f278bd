// The counters of a draw: GL_PRIMITIVES_GENERATED and GL_TIME_ELAPSED queries, the evaluation
// invocations (ARB_pipeline_statistics_query) and the four atomic counters of the control stage's
// patch decisions.
//
// Each draw measures into a slot of its own, and nothing is read until the host asks. Polling or
// reusing a query whose draw the driver has not finished costs far more than the query: llvmpipe
// flushes its scene to answer a poll and finishes all rendering before a query still in flight is
// begun again (lp_query.c), so one query set reused draw after draw (and polled before each) cut a
// 115-mesh frame into 115 scenes (docs/benchmarks.md, "Statistics without a wait per draw").
//
// So slots come from a pool that grows with the draws in flight (up to kMostSlots); a slot is taken
// back when its results were read. Frames (beginFrame) group the draws: at the start of a frame the
// earlier frames' results are polled once, in draw order, after the host has flushed them (a swap,
// a finish), and a frame whose results are all in becomes frameStats(). Without beginFrame a slot
// comes back kSlots draws later; its unread results are then read if they are in (for the batch
// sizer), never waited for.
#pragma once

#include "gl/handle.hpp"

#include <fdphong/renderer.hpp>

#include <deque>
#include <optional>
#include <vector>

namespace fdphong::shading {

/// What one draw measures.
struct Measurements {
  bool queries = false;  ///< primitives generated and GPU time
  bool invocations = false;  ///< evaluation-stage invocations
  bool counters = false;  ///< the patch counters (a variant built with FDPHONG_STATS)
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
  /// Draws whose results may stay unread while the host never calls beginFrame.
  static constexpr std::size_t kSlots = 64;
  /// Draws whose results may stay unread at all (a frame of more draws drops the oldest results).
  static constexpr std::size_t kMostSlots = 4096;
  static StatisticsQueries create(const gl::Functions& gl);

  /// Takes a slot for a new draw. If it is an older draw's whose results were never read, they are
  /// returned when the GPU has produced them (no wait), else dropped.
  std::optional<MeasuredDraw> advance();
  /// Zeroes the current slot's patch counters and binds them at `binding` (inside the draw's StateGuard).
  void bindCounters(GLuint binding);
  void begin(const Measurements& what);
  /// Ends the current slot's queries; `stats` is what the draw knows without them (patches, draw calls).
  void end(const Stats& stats);

  /// The last draw's Stats, completed with its measurements, waiting for the GPU; nullopt when they
  /// were read already (or nothing was measured).
  std::optional<MeasuredDraw> resolveLast();

  /// Ends the current frame and starts the next. Asks the GPU nothing: a question flushes llvmpipe's
  /// scene, which at the start of a frame holds the host's clear (a whole framebuffer pass more).
  void beginFrame();
  /// Asks, in draw order and never waiting, for the results of earlier draws; each one read counts
  /// in its frame and is returned (for the batch sizer). From the first call on (or the first
  /// beginFrame), the pool keeps up to kMostSlots draws unread.
  std::vector<MeasuredDraw> poll();
  /// The latest frame whose draws' results are all in.
  const FrameStats& frameStats() const { return complete_; }

 private:
  struct Slot {
    gl::Buffer counterBuffer;
    gl::Query primitives, invocations, time;
    Measurements pending;
    Stats stats;
    std::uint64_t frame = 0;
  };
  struct OpenFrame {
    FrameStats stats;
    std::size_t unread = 0;  ///< its draws' slots still pending
  };
  void read(Slot& slot, Stats& stats) const;
  Slot& newSlot();
  bool available(const Slot& slot) const;
  /// Reads (waiting) what `slot` measured into `stats`, frees it and counts it in its frame.
  MeasuredDraw take(std::size_t slot);
  /// Frees `slot` without its results (the pool was full before the GPU had them).
  void drop(std::size_t slot);
  OpenFrame& frameOf(std::uint64_t frame);
  void closeFrames();

  const gl::Functions* gl_ = nullptr;
  std::vector<Slot> slots_;
  std::vector<std::size_t> free_;
  std::deque<std::size_t> unread_;  ///< slots with pending results, in draw order
  std::size_t current_ = 0;
  bool drawing_ = false;  ///< current_ is a draw's (advance() was called)
  bool held_ = false;  ///< current_ is in neither free_ nor unread_ (advance() without end())
  std::uint64_t frame_ = 0;
  bool framed_ = false;  ///< the host reads frame statistics (beginFrame, poll)
  std::deque<OpenFrame> open_;  ///< frames with unread draws, oldest first; the last is frame_
  FrameStats complete_;
};

}  // namespace fdphong::shading
