// Renderer::capture: the generated triangles of one subdivision draw, read back through transform
// feedback (verification: tests, fdphong-ref). Two passes: the first counts the triangles so the
// capture buffer is sized exactly, the second runs the capture variant into it.
#include "shading/renderer_impl.hpp"

#include "gl/state_guard.hpp"

namespace fdphong {

Result<std::vector<Renderer::CapturedVertex>> Renderer::capture(const Mesh& mesh, const Mat4& model) {
  Impl& impl = *impl_;
  if (impl.config.mode != ShadingMode::Subdivision) return Error{"capture() needs the subdivision mode"};
  const gl::Functions& g = impl.gl();
  gl::ErrorScope errors(*impl.context, "capture");
  auto keptFeedback = gl::keepBuffer(g, GL_TRANSFORM_FEEDBACK_BUFFER);  // restored last: after the indexed one
  gl::ScopedIndexedBuffer keptFeedbackIndexed(g, GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  gl::ScopedCapability keptDiscard(g, GL_RASTERIZER_DISCARD);
  g.Enable(GL_RASTERIZER_DISCARD);

  // Creases as a draw has them; no cluster tier (so no plain flags, and no seams).
  const bool creased = mesh.impl_->creased;
  Status counted = impl.drawIndexed(mesh.vertexArray(), mesh.indexCount(), 4, model, {true, false, false, creased});
  if (!counted) return Error{counted.error()};
  impl.resolve();
  std::uint64_t triangles = impl.stats.primitivesGenerated;
  std::vector<CapturedVertex> out(std::size_t(triangles) * 3);
  if (triangles == 0) return out;
  static_assert(sizeof(CapturedVertex) == 20 * sizeof(float), "captured vertex layout: vec4, 4 x vec3, float, ivec3");
  const auto bytes = GLsizeiptr(out.size() * sizeof(CapturedVertex));
  if (!impl.captureBuffer) impl.captureBuffer = gl::Buffer::create(g);
  g.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, impl.captureBuffer.id());
  g.BufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
  g.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, impl.captureBuffer.id());
  // The capture variant; drawIndexed brackets its draws with Begin/EndTransformFeedback.
  Status drawn = impl.drawIndexed(mesh.vertexArray(), mesh.indexCount(), 4, model, {true, true, false, creased});
  if (!drawn) return Error{drawn.error()};
  impl.resolve();
  if (impl.stats.primitivesGenerated != triangles)
    return Error{"capture: the two passes generated different triangle counts"};
  g.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, impl.captureBuffer.id());
  g.GetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, out.data());
  if (std::string raised = errors.raised(); !raised.empty()) return Error{"capture raised " + raised};
  return out;
}

}  // namespace fdphong
