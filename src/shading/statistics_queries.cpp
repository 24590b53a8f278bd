#include "shading/statistics_queries.hpp"

#include "gl/state_guard.hpp"

namespace fdphong::shading {

StatisticsQueries StatisticsQueries::create(const gl::Functions& gl) {
  StatisticsQueries q;
  q.gl_ = &gl;
  q.slots_.reserve(kSlots);
  q.open_.emplace_back();
  q.open_.back().stats.total.gpuMilliseconds = 0;
  return q;
}

StatisticsQueries::Slot& StatisticsQueries::newSlot() {
  Slot& s = slots_.emplace_back();
  s.counterBuffer = gl::Buffer::create(*gl_);
  s.primitives = gl::Query::create(*gl_);
  s.invocations = gl::Query::create(*gl_);
  s.time = gl::Query::create(*gl_);
  return s;
}

// Each query the slot will read is asked, so that reading them afterwards cannot wait.
bool StatisticsQueries::available(const Slot& slot) const {
  const auto in = [&](const gl::Query& q) {
    GLuint64 available = 0;
    gl_->GetQueryObjectui64v(q.id(), GL_QUERY_RESULT_AVAILABLE, &available);
    return available != 0;
  };
  if (slot.pending.queries && !(in(slot.primitives) && in(slot.time))) return false;
  return !slot.pending.invocations || in(slot.invocations);
}

StatisticsQueries::OpenFrame& StatisticsQueries::frameOf(std::uint64_t frame) {
  for (auto it = open_.rbegin(); it != open_.rend(); ++it)
    if (it->stats.frame == frame) return *it;
  return open_.back();  // (every frame with unread draws is open; the current one always is)
}

void StatisticsQueries::closeFrames() {
  while (open_.size() > 1 && open_.front().unread == 0) {
    complete_ = open_.front().stats;
    complete_.complete = true;
    open_.pop_front();
  }
}

MeasuredDraw StatisticsQueries::take(std::size_t index) {
  Slot& slot = slots_[index];
  MeasuredDraw out{slot.stats, slot.pending};
  read(slot, out.stats);
  free_.push_back(index);
  OpenFrame& f = frameOf(slot.frame);
  f.stats.total += out.stats;
  --f.unread;
  closeFrames();
  return out;
}

void StatisticsQueries::drop(std::size_t index) {
  Slot& slot = slots_[index];
  slot.pending = Measurements{};
  free_.push_back(index);
  OpenFrame& f = frameOf(slot.frame);
  f.stats.total += slot.stats;  // what the CPU knew of it
  ++f.stats.drawsUnmeasured;
  --f.unread;
  closeFrames();
}

std::optional<MeasuredDraw> StatisticsQueries::advance() {
  if (held_) free_.push_back(current_);  // the last draw never ended (it failed before its queries)
  held_ = true;
  drawing_ = true;
  std::optional<MeasuredDraw> old;
  if (free_.empty() && slots_.size() < (framed_ ? kMostSlots : kSlots)) {
    newSlot();
    free_.push_back(slots_.size() - 1);
  } else if (free_.empty()) {
    // Every slot waits to be read: the oldest goes, read if the GPU has it, never waited for.
    const std::size_t oldest = unread_.front();
    unread_.pop_front();
    if (available(slots_[oldest]))
      old = take(oldest);
    else
      drop(oldest);
  }
  current_ = free_.back();
  free_.pop_back();
  slots_[current_].pending = Measurements{};
  return old;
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
  slot.frame = frame_;
  held_ = false;
  OpenFrame& f = open_.back();
  ++f.stats.draws;
  if (slot.pending.any()) {
    unread_.push_back(current_);
    ++f.unread;
  } else {
    f.stats.total += stats;  // nothing to wait for
    free_.push_back(current_);
  }
}

std::optional<MeasuredDraw> StatisticsQueries::resolveLast() {
  if (!drawing_ || !slots_[current_].pending.any()) return std::nullopt;
  // The current draw's slot is the newest unread one.
  if (!unread_.empty() && unread_.back() == current_) unread_.pop_back();
  return take(current_);
}

std::vector<MeasuredDraw> StatisticsQueries::poll() {
  framed_ = true;
  std::vector<MeasuredDraw> read;
  while (!unread_.empty() && available(slots_[unread_.front()])) {
    const std::size_t oldest = unread_.front();
    unread_.pop_front();
    read.push_back(take(oldest));
  }
  return read;
}

void StatisticsQueries::beginFrame() {
  framed_ = true;  // a host that groups its draws in frames reads them as frames: keep them all
  OpenFrame& next = open_.emplace_back();
  next.stats.frame = ++frame_;
  next.stats.total.gpuMilliseconds = 0;
  closeFrames();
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
