// The one draw skeleton: a DrawPlan (draw_plan.hpp) issued under one ErrorScope and StateGuard, one
// frame block upload and one set of statistics queries. The planners decide everything before it
// runs; nothing here depends on the mode but what the plan says.
#include "shading/renderer_impl.hpp"

#include "gl/state_guard.hpp"

#include <cstdint>

namespace fdphong {

void Renderer::Impl::beginDraw() {
  if (std::optional<shading::MeasuredDraw> old = queries.advance()) learn(*old);
  stats = Stats{};
}

void Renderer::Impl::learn(const shading::MeasuredDraw& draw) {
  if (draw.read.queries && config.mode == ShadingMode::Subdivision) batches.observe(draw.stats, draw.read.counters);
}

void Renderer::Impl::resolve() {
  if (std::optional<shading::MeasuredDraw> last = queries.resolveLast()) {
    stats = last->stats;
    learn(*last);
  }
}

Status Renderer::Impl::execute(Result<shading::DrawPlan> planned) {
  if (planned && planned->steps.empty()) return Status::success();  // nothing to draw, nothing asked
  takeProgramBuilds();
  if (!planned) return Error{planned.error()};
  const shading::DrawPlan& plan = *planned;
  const gl::Functions& g = gl();
  const GLenum type = indexType(plan.indexSize);

  gl::ErrorScope errors(*context, "draw");
  gl::StateGuard guard(g, config.uniformBinding, config.atomicCounterBinding, config.textureUnit,
                       context->info.atomicCounters);
  g.BindBuffer(GL_UNIFORM_BUFFER, frameBuffer.id());
  g.BufferData(GL_UNIFORM_BUFFER, sizeof plan.frame, &plan.frame, GL_STREAM_DRAW);
  g.BindBufferBase(GL_UNIFORM_BUFFER, config.uniformBinding, frameBuffer.id());
  if (plan.flags) {
    g.BindBuffer(GL_ARRAY_BUFFER, plan.flagBuffer);
    g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(plan.flags->size()), plan.flags->data(), GL_STREAM_DRAW);
  }
  if (plan.measure.counters || plan.measure.triangleCounters) queries.bindCounters(config.atomicCounterBinding);
  // The first step's program first: binding another for nothing costs llvmpipe a state validation
  // of its stages.
  g.UseProgram(plan.steps.front().program);
  g.BindVertexArray(plan.vertexArray);
  g.Enable(GL_DEPTH_TEST);
  g.DepthFunc(GL_LESS);
  g.DepthMask(GL_TRUE);
  g.Disable(GL_BLEND);
  g.PolygonMode(GL_FRONT_AND_BACK, config.wireframe ? GL_LINE : GL_FILL);
  if (material.baseColourTexture) {
    g.ActiveTexture(GL_TEXTURE0 + config.textureUnit);
    g.BindTexture(GL_TEXTURE_2D, material.baseColourTexture);
  }

  const Stats built = stats;  // takeProgramBuilds' counts, kept
  stats = plan.stats;
  stats.programsBuilt = built.programsBuilt;
  stats.programBuildMilliseconds = built.programBuildMilliseconds;
  queries.begin(plan.measure);
  if (plan.capture) g.BeginTransformFeedback(GL_TRIANGLES);
  GLuint bound = plan.steps.front().program;
  bool patchSize = false;
  std::vector<GLsizei> counts;
  std::vector<const void*> offsets;
  const auto offset = [&](std::uint32_t triangle) {
    return reinterpret_cast<const void*>(std::uintptr_t(triangle) * 3 * std::uintptr_t(plan.indexSize));
  };
  for (const shading::DrawStep& step : plan.steps) {
    if (step.ranges.empty()) continue;
    if (step.program != bound) g.UseProgram(bound = step.program);
    step.rasteriserCulls ? g.Enable(GL_CULL_FACE) : g.Disable(GL_CULL_FACE);
    if (step.patches && !patchSize) g.PatchParameteri(GL_PATCH_VERTICES, 3);
    patchSize = patchSize || step.patches;
    const GLenum mode = step.patches ? GL_PATCHES : GL_TRIANGLES;
    if (step.ranges.size() == 1) {
      g.DrawElements(mode, GLsizei(step.ranges[0].second * 3), type, offset(step.ranges[0].first));
    } else {
      // One call for every range; Mesa's draw module still runs each range of patches alone, under
      // its vertices-per-run limit (the sliver tests: 0 crack pixels at level 64 with every range
      // of a draw in one call).
      counts.clear();
      offsets.clear();
      for (auto [first, count] : step.ranges) {
        counts.push_back(GLsizei(count * 3));
        offsets.push_back(offset(first));
      }
      g.MultiDrawElements(mode, counts.data(), type, offsets.data(), GLsizei(counts.size()));
    }
    ++stats.drawCalls;
    stats.drawRanges += step.ranges.size();
  }
  if (plan.capture) g.EndTransformFeedback();
  queries.end(stats);
  if (std::string raised = errors.raised(); !raised.empty())
    return Error{std::string("draw (") + plan.what + ") raised " + raised};
  return Status::success();
}

}  // namespace fdphong
