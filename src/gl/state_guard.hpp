// The GL state contract, in one place: StateGuard saves every piece of state fdphong's draws may
// change and restores it on destruction (Dear ImGui's backend discipline). The list here is the
// list in renderer.hpp; the state-contract test checks both.
#pragma once

#include "gl/functions.hpp"

namespace fdphong::gl {

class StateGuard {
 public:
  StateGuard(const Functions& gl, GLuint uniformBinding, GLuint atomicBinding, GLuint textureUnit);
  StateGuard(const StateGuard&) = delete;
  StateGuard& operator=(const StateGuard&) = delete;
  ~StateGuard();

 private:
  struct IndexedBuffer {
    GLint buffer = 0;
    GLint64 start = 0;
    GLint64 size = 0;
  };
  const Functions& gl_;
  GLuint uniformBinding_, atomicBinding_, textureUnit_;
  GLint program_ = 0, vertexArray_ = 0, arrayBuffer_ = 0, uniformBuffer_ = 0, atomicBuffer_ = 0;
  GLint transformFeedbackBuffer_ = 0;
  IndexedBuffer uniformIndexed_, atomicIndexed_;
  GLint patchVertices_ = 3, polygonMode_[2] = {GL_FILL, GL_FILL}, depthFunc_ = GL_LESS;
  GLboolean depthMask_ = GL_TRUE, depthTest_ = GL_FALSE, cullFace_ = GL_FALSE, blend_ = GL_FALSE;
  GLint activeTexture_ = GL_TEXTURE0, texture2D_ = 0;
  bool atomics_ = false;
};

}  // namespace fdphong::gl
