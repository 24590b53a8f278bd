#include "gl/state_guard.hpp"

namespace fdphong::gl {

StateGuard::StateGuard(const Functions& gl, GLuint uniformBinding, GLuint atomicBinding, GLuint textureUnit)
    : gl_(gl), uniformBinding_(uniformBinding), atomicBinding_(atomicBinding), textureUnit_(textureUnit) {
  gl.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
  gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray_);
  gl.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer_);
  gl.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &uniformBuffer_);
  gl.GetIntegerv(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, &transformFeedbackBuffer_);
  GLint ubo = 0;
  gl.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, uniformBinding, &ubo);
  uniformIndexed_.buffer = ubo;
  // Start/size are 64-bit queries; GetInteger64i_v is GL 3.2 but not in our table, and fdphong
  // only ever binds whole buffers with BindBufferBase, so restoring with BindBufferBase/Range
  // needs the range only when the host had one: read it through GetIntegeri_v (fits in 32 bits
  // for any sane uniform block).
  GLint start = 0, size = 0;
  gl.GetIntegeri_v(GL_UNIFORM_BUFFER_START, uniformBinding, &start);
  gl.GetIntegeri_v(GL_UNIFORM_BUFFER_SIZE, uniformBinding, &size);
  uniformIndexed_.start = start;
  uniformIndexed_.size = size;
  while (gl.GetError() != GL_NO_ERROR) {
  }
  gl.GetIntegerv(GL_ATOMIC_COUNTER_BUFFER_BINDING, &atomicBuffer_);
  atomics_ = gl.GetError() == GL_NO_ERROR;
  if (atomics_) {
    GLint ac = 0, acStart = 0, acSize = 0;
    gl.GetIntegeri_v(GL_ATOMIC_COUNTER_BUFFER_BINDING, atomicBinding, &ac);
    gl.GetIntegeri_v(GL_ATOMIC_COUNTER_BUFFER_START, atomicBinding, &acStart);
    gl.GetIntegeri_v(GL_ATOMIC_COUNTER_BUFFER_SIZE, atomicBinding, &acSize);
    atomicIndexed_ = {ac, acStart, acSize};
  }
  gl.GetIntegerv(GL_PATCH_VERTICES, &patchVertices_);
  gl.GetIntegerv(GL_POLYGON_MODE, polygonMode_);
  gl.GetIntegerv(GL_DEPTH_FUNC, &depthFunc_);
  gl.GetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
  depthTest_ = gl.IsEnabled(GL_DEPTH_TEST);
  cullFace_ = gl.IsEnabled(GL_CULL_FACE);
  blend_ = gl.IsEnabled(GL_BLEND);
  gl.GetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
  gl.ActiveTexture(GL_TEXTURE0 + textureUnit);
  gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &texture2D_);
  gl.ActiveTexture(GLenum(activeTexture_));
}

StateGuard::~StateGuard() {
  const Functions& gl = gl_;
  gl.UseProgram(GLuint(program_));
  gl.BindVertexArray(GLuint(vertexArray_));
  gl.BindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer_));
  auto restoreIndexed = [&](GLenum target, GLuint index, const IndexedBuffer& b) {
    if (b.buffer != 0 && b.size > 0)
      gl.BindBufferRange(target, index, GLuint(b.buffer), GLintptr(b.start), GLsizeiptr(b.size));
    else
      gl.BindBufferBase(target, index, GLuint(b.buffer));
  };
  restoreIndexed(GL_UNIFORM_BUFFER, uniformBinding_, uniformIndexed_);
  gl.BindBuffer(GL_UNIFORM_BUFFER, GLuint(uniformBuffer_));
  if (atomics_) {
    restoreIndexed(GL_ATOMIC_COUNTER_BUFFER, atomicBinding_, atomicIndexed_);
    gl.BindBuffer(GL_ATOMIC_COUNTER_BUFFER, GLuint(atomicBuffer_));
  }
  gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, GLuint(transformFeedbackBuffer_));
  gl.PatchParameteri(GL_PATCH_VERTICES, patchVertices_);
  gl.PolygonMode(GL_FRONT_AND_BACK, GLenum(polygonMode_[0]));
  gl.DepthFunc(GLenum(depthFunc_));
  gl.DepthMask(depthMask_);
  auto set = [&](GLenum cap, GLboolean on) { on ? gl.Enable(cap) : gl.Disable(cap); };
  set(GL_DEPTH_TEST, depthTest_);
  set(GL_CULL_FACE, cullFace_);
  set(GL_BLEND, blend_);
  gl.ActiveTexture(GL_TEXTURE0 + textureUnit_);
  gl.BindTexture(GL_TEXTURE_2D, GLuint(texture2D_));
  gl.ActiveTexture(GLenum(activeTexture_));
}

}  // namespace fdphong::gl
