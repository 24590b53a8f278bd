// The GL state contract, in one place: StateGuard saves every piece of state fdphong's draws may
// change and restores it on destruction (Dear ImGui's backend discipline). The list here is the
// list in renderer.hpp; the state-contract test checks both. Code that changes one or two
// bindings outside a draw (uploads, readback, the program cache) uses the scoped helpers below:
// there is no other save/restore code in fdphong.
#pragma once

#include "gl/functions.hpp"

#include <optional>

namespace fdphong::gl {

/// One integer piece of state (a binding, a pixel-store value), read now and put back at scope end.
class ScopedInteger {
 public:
  using Restore = void (*)(const Functions& gl, GLenum target, GLint value);
  ScopedInteger(const Functions& gl, GLenum query, GLenum target, Restore restore);
  ScopedInteger(const ScopedInteger&) = delete;
  ScopedInteger& operator=(const ScopedInteger&) = delete;
  ~ScopedInteger() { restore_(gl_, target_, value_); }

 private:
  const Functions& gl_;
  GLenum target_;
  GLint value_ = 0;
  Restore restore_;
};

ScopedInteger keepProgram(const Functions& gl);
ScopedInteger keepVertexArray(const Functions& gl);
/// GL_ARRAY_BUFFER, GL_UNIFORM_BUFFER, GL_ATOMIC_COUNTER_BUFFER, GL_TRANSFORM_FEEDBACK_BUFFER.
ScopedInteger keepBuffer(const Functions& gl, GLenum target);
/// The 2D texture of the active unit.
ScopedInteger keepTexture2D(const Functions& gl);
/// GL_DRAW_FRAMEBUFFER or GL_READ_FRAMEBUFFER.
ScopedInteger keepFramebuffer(const Functions& gl, GLenum target);
ScopedInteger keepRenderbuffer(const Functions& gl);
/// GL_PACK_ALIGNMENT or GL_UNPACK_ALIGNMENT.
ScopedInteger keepPixelStore(const Functions& gl, GLenum name);

/// An enable bit, read now and restored at scope end.
class ScopedCapability {
 public:
  ScopedCapability(const Functions& gl, GLenum capability);
  ScopedCapability(const ScopedCapability&) = delete;
  ScopedCapability& operator=(const ScopedCapability&) = delete;
  ~ScopedCapability();

 private:
  const Functions& gl_;
  GLenum capability_;
  GLboolean enabled_;
};

/// The depth write mask, restored at scope end.
class ScopedDepthMask {
 public:
  explicit ScopedDepthMask(const Functions& gl) : gl_(gl) { gl.GetBooleanv(GL_DEPTH_WRITEMASK, &mask_); }
  ScopedDepthMask(const ScopedDepthMask&) = delete;
  ScopedDepthMask& operator=(const ScopedDepthMask&) = delete;
  ~ScopedDepthMask() { gl_.DepthMask(mask_); }

 private:
  const Functions& gl_;
  GLboolean mask_ = GL_TRUE;
};

/// An indexed buffer binding (buffer, and the range when the host bound one), restored at scope end.
class ScopedIndexedBuffer {
 public:
  ScopedIndexedBuffer(const Functions& gl, GLenum target, GLuint index);
  ScopedIndexedBuffer(const ScopedIndexedBuffer&) = delete;
  ScopedIndexedBuffer& operator=(const ScopedIndexedBuffer&) = delete;
  ~ScopedIndexedBuffer();

 private:
  const Functions& gl_;
  GLenum target_;
  GLuint index_;
  GLint buffer_ = 0, start_ = 0, size_ = 0;
};

class StateGuard {
 public:
  /// `atomicCounters`: the context has atomic counter buffers (ContextInfo::atomicCounters), so
  /// their bindings are part of the state to keep.
  StateGuard(const Functions& gl, GLuint uniformBinding, GLuint atomicBinding, GLuint textureUnit, bool atomicCounters);
  StateGuard(const StateGuard&) = delete;
  StateGuard& operator=(const StateGuard&) = delete;
  ~StateGuard();

 private:
  const Functions& gl_;
  GLuint textureUnit_;
  GLint program_ = 0, vertexArray_ = 0, arrayBuffer_ = 0, uniformBuffer_ = 0, atomicBuffer_ = 0;
  GLint transformFeedbackBuffer_ = 0;
  // Optional so the destructor can restore them before the generic bindings they overwrite;
  // atomicIndexed_ only where the context has atomic counters.
  std::optional<ScopedIndexedBuffer> uniformIndexed_, atomicIndexed_;
  GLint patchVertices_ = 3, polygonMode_[2] = {GL_FILL, GL_FILL}, depthFunc_ = GL_LESS;
  GLboolean depthMask_ = GL_TRUE, depthTest_ = GL_FALSE, cullFace_ = GL_FALSE, blend_ = GL_FALSE;
  GLint activeTexture_ = GL_TEXTURE0, texture2D_ = 0;
};

}  // namespace fdphong::gl
