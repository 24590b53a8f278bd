#include "shading/statistics_queries.hpp"

#include "gl/state_guard.hpp"

namespace fdphong::shading {

StatisticsQueries StatisticsQueries::create(const gl::Functions& gl) {
  StatisticsQueries q;
  q.gl_ = &gl;
  q.counterBuffer_ = gl::Buffer::create(gl);
  q.primitives_ = gl::Query::create(gl);
  q.invocations_ = gl::Query::create(gl);
  q.time_ = gl::Query::create(gl);
  return q;
}

void StatisticsQueries::bindCounters(GLuint binding) {
  const GLuint zero[4] = {0, 0, 0, 0};
  gl_->BindBuffer(GL_ATOMIC_COUNTER_BUFFER, counterBuffer_.id());
  gl_->BufferData(GL_ATOMIC_COUNTER_BUFFER, sizeof zero, zero, GL_STREAM_READ);
  gl_->BindBufferBase(GL_ATOMIC_COUNTER_BUFFER, binding, counterBuffer_.id());
}

void StatisticsQueries::begin(const Measurements& what) {
  pending_ = what;
  if (what.queries) {
    gl_->BeginQuery(GL_PRIMITIVES_GENERATED, primitives_.id());
    gl_->BeginQuery(GL_TIME_ELAPSED, time_.id());
  }
  if (what.invocations) gl_->BeginQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB, invocations_.id());
}

void StatisticsQueries::end() {
  if (pending_.invocations) gl_->EndQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB);
  if (pending_.queries) {
    gl_->EndQuery(GL_TIME_ELAPSED);
    gl_->EndQuery(GL_PRIMITIVES_GENERATED);
  }
}

Measurements StatisticsQueries::resolve(Stats& stats, bool wait) {
  Measurements read = pending_;
  pending_ = Measurements{};
  if (!read.queries && !read.invocations && !read.counters) return read;
  const gl::Functions& g = *gl_;
  if (!wait && read.queries) {
    GLuint64 available = 0;
    g.GetQueryObjectui64v(primitives_.id(), GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available) return Measurements{};
  }
  GLuint64 value = 0;
  if (read.queries) {
    g.GetQueryObjectui64v(primitives_.id(), GL_QUERY_RESULT, &value);
    stats.primitivesGenerated = value;
    g.GetQueryObjectui64v(time_.id(), GL_QUERY_RESULT, &value);
    stats.gpuMilliseconds = double(value) * 1e-6;
  }
  if (read.invocations) {
    g.GetQueryObjectui64v(invocations_.id(), GL_QUERY_RESULT, &value);
    stats.evaluationInvocations = value;
    stats.invocationsMeasured = true;
  }
  if (read.counters) {
    auto kept = gl::keepBuffer(g, GL_ATOMIC_COUNTER_BUFFER);
    g.BindBuffer(GL_ATOMIC_COUNTER_BUFFER, counterBuffer_.id());
    GLuint values[4] = {};
    if (g.MemoryBarrier) g.MemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT);
    g.GetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof values, values);
    stats.patchesCulledBackFace = values[0];
    stats.patchesCulledFrustum = values[1];
    stats.patchesWhole = values[2];
    stats.patchesSubdivided = values[3];
    stats.patchCountsMeasured = true;
  }
  return read;
}

}  // namespace fdphong::shading
