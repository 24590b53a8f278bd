#include "shading/statistics_queries.hpp"

#include "gl/state_guard.hpp"

namespace fdphong::shading {

StatisticsQueries StatisticsQueries::create(const gl::Functions& gl) {
  StatisticsQueries q;
  q.gl_ = &gl;
  for (Slot& s : q.slots_) {
    s.counterBuffer = gl::Buffer::create(gl);
    s.primitives = gl::Query::create(gl);
    s.invocations = gl::Query::create(gl);
    s.time = gl::Query::create(gl);
  }
  return q;
}

std::optional<MeasuredDraw> StatisticsQueries::advance() {
  current_ = (current_ + 1) % kSlots;
  Slot& slot = slots_[current_];
  if (!slot.pending.any()) return std::nullopt;
  if (slot.pending.queries) {
    GLuint64 available = 0;
    gl_->GetQueryObjectui64v(slot.primitives.id(), GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available) {
      slot.pending = Measurements{};  // dropped, never waited for
      return std::nullopt;
    }
  }
  MeasuredDraw out{slot.stats, slot.pending};
  read(slot, out.stats);
  return out;
}

void StatisticsQueries::bindCounters(GLuint binding) {
  const GLuint zero[4] = {0, 0, 0, 0};
  GLuint buffer = slots_[current_].counterBuffer.id();
  gl_->BindBuffer(GL_ATOMIC_COUNTER_BUFFER, buffer);
  gl_->BufferData(GL_ATOMIC_COUNTER_BUFFER, sizeof zero, zero, GL_STREAM_READ);
  gl_->BindBufferBase(GL_ATOMIC_COUNTER_BUFFER, binding, buffer);
}

void StatisticsQueries::begin(const Measurements& what) {
  Slot& slot = slots_[current_];
  slot.pending = what;
  if (what.queries) {
    gl_->BeginQuery(GL_PRIMITIVES_GENERATED, slot.primitives.id());
    gl_->BeginQuery(GL_TIME_ELAPSED, slot.time.id());
  }
  if (what.invocations) gl_->BeginQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB, slot.invocations.id());
}

void StatisticsQueries::end(const Stats& stats) {
  Slot& slot = slots_[current_];
  if (slot.pending.invocations) gl_->EndQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB);
  if (slot.pending.queries) {
    gl_->EndQuery(GL_TIME_ELAPSED);
    gl_->EndQuery(GL_PRIMITIVES_GENERATED);
  }
  slot.stats = stats;
}

std::optional<MeasuredDraw> StatisticsQueries::resolveLast() {
  Slot& slot = slots_[current_];
  if (!slot.pending.any()) return std::nullopt;
  MeasuredDraw out{slot.stats, slot.pending};
  read(slot, out.stats);
  return out;
}

// Reads (waiting) what `slot` measured into `stats`, and marks it read.
void StatisticsQueries::read(Slot& slot, Stats& stats) const {
  const Measurements what = slot.pending;
  slot.pending = Measurements{};
  const gl::Functions& g = *gl_;
  GLuint64 value = 0;
  if (what.queries) {
    g.GetQueryObjectui64v(slot.primitives.id(), GL_QUERY_RESULT, &value);
    stats.primitivesGenerated = value;
    g.GetQueryObjectui64v(slot.time.id(), GL_QUERY_RESULT, &value);
    stats.gpuMilliseconds = double(value) * 1e-6;
  }
  if (what.invocations) {
    g.GetQueryObjectui64v(slot.invocations.id(), GL_QUERY_RESULT, &value);
    stats.evaluationInvocations = value;
    stats.invocationsMeasured = true;
  }
  if (what.counters || what.triangleCounters) {
    auto kept = gl::keepBuffer(g, GL_ATOMIC_COUNTER_BUFFER);
    g.BindBuffer(GL_ATOMIC_COUNTER_BUFFER, slot.counterBuffer.id());
    GLuint values[4] = {};
    if (g.MemoryBarrier) g.MemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT);
    g.GetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof values, values);
    if (what.counters) {
      stats.patchesCulledBackFace = values[0];
      stats.patchesCulledFrustum = values[1];
      stats.patchesWhole = values[2];
      stats.patchesSubdivided = values[3];
      stats.patchCountsMeasured = true;
    } else {
      // Added to what the CPU counted (mixed mode's whole clusters).
      stats.trianglesPerPixel += values[0];
      stats.trianglesPerVertex += values[1];
    }
  }
}

}  // namespace fdphong::shading
