// The counters of a draw: GL_PRIMITIVES_GENERATED and GL_TIME_ELAPSED queries, the evaluation
// invocations (ARB_pipeline_statistics_query) and the four atomic counters of the control stage's
// patch decisions. Results are read lazily - when the host asks for Stats, or before the next draw
// reuses the queries - so a host that never looks never waits for the GPU.
#pragma once

#include "gl/handle.hpp"

#include <fdphong/renderer.hpp>

namespace fdphong::shading {

/// What one draw measures.
struct Measurements {
  bool queries = false;      ///< primitives generated and GPU time
  bool invocations = false;  ///< evaluation-stage invocations
  bool counters = false;     ///< the patch counters (a variant built with FDPHONG_STATS)
};

class StatisticsQueries {
 public:
  static StatisticsQueries create(const gl::Functions& gl);

  /// Zeroes the patch counters and binds them at `binding` (inside the draw's StateGuard).
  void bindCounters(GLuint binding);
  void begin(const Measurements& what);
  void end();

  /// Reads the results of the last begin()/end() into `stats`. With wait false, results the GPU
  /// has not produced yet are dropped instead of waited for. Returns what was read.
  Measurements resolve(Stats& stats, bool wait);

 private:
  const gl::Functions* gl_ = nullptr;
  gl::Buffer counterBuffer_;
  gl::Query primitives_, invocations_, time_;
  Measurements pending_;
};

}  // namespace fdphong::shading
