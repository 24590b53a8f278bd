#include "gl/state_guard.hpp"

namespace fdphong::gl {
namespace {

GLenum bufferBindingQuery(GLenum target) {
  switch (target) {
    case GL_UNIFORM_BUFFER: return GL_UNIFORM_BUFFER_BINDING;
    case GL_ATOMIC_COUNTER_BUFFER: return GL_ATOMIC_COUNTER_BUFFER_BINDING;
    case GL_TRANSFORM_FEEDBACK_BUFFER: return GL_TRANSFORM_FEEDBACK_BUFFER_BINDING;
    case GL_ELEMENT_ARRAY_BUFFER: return GL_ELEMENT_ARRAY_BUFFER_BINDING;
    default: return GL_ARRAY_BUFFER_BINDING;
  }
}

struct IndexedQueries {
  GLenum binding, start, size;
};

IndexedQueries indexedQueries(GLenum target) {
  switch (target) {
    case GL_ATOMIC_COUNTER_BUFFER:
      return {GL_ATOMIC_COUNTER_BUFFER_BINDING, GL_ATOMIC_COUNTER_BUFFER_START, GL_ATOMIC_COUNTER_BUFFER_SIZE};
    case GL_TRANSFORM_FEEDBACK_BUFFER:
      return {GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, GL_TRANSFORM_FEEDBACK_BUFFER_START,
              GL_TRANSFORM_FEEDBACK_BUFFER_SIZE};
    default: return {GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_START, GL_UNIFORM_BUFFER_SIZE};
  }
}

}  // namespace

ScopedInteger::ScopedInteger(const Functions& gl, GLenum query, GLenum target, Restore restore)
    : gl_(gl), target_(target), restore_(restore) {
  gl.GetIntegerv(query, &value_);
}

ScopedInteger keepProgram(const Functions& gl) {
  return {gl, GL_CURRENT_PROGRAM, 0, [](const Functions& g, GLenum, GLint v) { g.UseProgram(GLuint(v)); }};
}
ScopedInteger keepVertexArray(const Functions& gl) {
  return {gl, GL_VERTEX_ARRAY_BINDING, 0, [](const Functions& g, GLenum, GLint v) { g.BindVertexArray(GLuint(v)); }};
}
ScopedInteger keepBuffer(const Functions& gl, GLenum target) {
  return {gl, bufferBindingQuery(target), target,
          [](const Functions& g, GLenum t, GLint v) { g.BindBuffer(t, GLuint(v)); }};
}
ScopedInteger keepTexture2D(const Functions& gl) {
  return {gl, GL_TEXTURE_BINDING_2D, GL_TEXTURE_2D,
          [](const Functions& g, GLenum t, GLint v) { g.BindTexture(t, GLuint(v)); }};
}
ScopedInteger keepFramebuffer(const Functions& gl, GLenum target) {
  return {gl, GLenum(target == GL_READ_FRAMEBUFFER ? GL_READ_FRAMEBUFFER_BINDING : GL_DRAW_FRAMEBUFFER_BINDING), target,
          [](const Functions& g, GLenum t, GLint v) { g.BindFramebuffer(t, GLuint(v)); }};
}
ScopedInteger keepRenderbuffer(const Functions& gl) {
  return {gl, GL_RENDERBUFFER_BINDING, GL_RENDERBUFFER,
          [](const Functions& g, GLenum t, GLint v) { g.BindRenderbuffer(t, GLuint(v)); }};
}
ScopedInteger keepPixelStore(const Functions& gl, GLenum name) {
  return {gl, name, name, [](const Functions& g, GLenum n, GLint v) { g.PixelStorei(n, v); }};
}

ScopedCapability::ScopedCapability(const Functions& gl, GLenum capability)
    : gl_(gl), capability_(capability), enabled_(gl.IsEnabled(capability)) {}
ScopedCapability::~ScopedCapability() { enabled_ ? gl_.Enable(capability_) : gl_.Disable(capability_); }

ScopedIndexedBuffer::ScopedIndexedBuffer(const Functions& gl, GLenum target, GLuint index)
    : gl_(gl), target_(target), index_(index) {
  // Start and size are 64-bit state; GetInteger64i_v is GL 3.2 but not in the table, and any
  // range a host binds for these targets fits in 32 bits.
  IndexedQueries q = indexedQueries(target);
  gl.GetIntegeri_v(q.binding, index, &buffer_);
  gl.GetIntegeri_v(q.start, index, &start_);
  gl.GetIntegeri_v(q.size, index, &size_);
}
ScopedIndexedBuffer::~ScopedIndexedBuffer() {
  if (buffer_ != 0 && size_ > 0)
    gl_.BindBufferRange(target_, index_, GLuint(buffer_), GLintptr(start_), GLsizeiptr(size_));
  else
    gl_.BindBufferBase(target_, index_, GLuint(buffer_));
}

StateGuard::StateGuard(const Functions& gl, GLuint uniformBinding, GLuint atomicBinding, GLuint textureUnit,
                       bool atomicCounters)
    : gl_(gl), textureUnit_(textureUnit), uniformIndexed_(std::in_place, gl, GL_UNIFORM_BUFFER, uniformBinding) {
  gl.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
  gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray_);
  gl.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer_);
  gl.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &uniformBuffer_);
  gl.GetIntegerv(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, &transformFeedbackBuffer_);
  if (atomicCounters) {
    gl.GetIntegerv(GL_ATOMIC_COUNTER_BUFFER_BINDING, &atomicBuffer_);
    atomicIndexed_.emplace(gl, GL_ATOMIC_COUNTER_BUFFER, atomicBinding);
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
  // Restoring an indexed binding also sets the generic one: indexed first, then the generic.
  uniformIndexed_.reset();
  gl.BindBuffer(GL_UNIFORM_BUFFER, GLuint(uniformBuffer_));
  if (atomicIndexed_) {
    atomicIndexed_.reset();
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
