// One move-only RAII handle for every kind of GL object (after Magnum's wrappers): it owns a name
// and deletes it through the private function table. An empty handle (id 0) deletes nothing.
#pragma once

#include "gl/functions.hpp"

#include <utility>

namespace fdphong::gl {

enum class ObjectKind { Buffer, VertexArray, Program, Shader, Query, Framebuffer, Renderbuffer, Texture };

template <ObjectKind Kind>
class Handle {
 public:
  Handle() = default;
  Handle(const Functions& gl, GLuint id) : gl_(&gl), id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : gl_(other.gl_), id_(std::exchange(other.id_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      gl_ = other.gl_;
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  ~Handle() { reset(); }

  /// Creates one new object of this kind.
  static Handle create(const Functions& gl) {
    GLuint id = 0;
    if constexpr (Kind == ObjectKind::Buffer)
      gl.GenBuffers(1, &id);
    else if constexpr (Kind == ObjectKind::VertexArray)
      gl.GenVertexArrays(1, &id);
    else if constexpr (Kind == ObjectKind::Program)
      id = gl.CreateProgram();
    else if constexpr (Kind == ObjectKind::Query)
      gl.GenQueries(1, &id);
    else if constexpr (Kind == ObjectKind::Framebuffer)
      gl.GenFramebuffers(1, &id);
    else if constexpr (Kind == ObjectKind::Renderbuffer)
      gl.GenRenderbuffers(1, &id);
    else if constexpr (Kind == ObjectKind::Texture)
      gl.GenTextures(1, &id);
    else
      static_assert(Kind != ObjectKind::Shader,
                    "shaders are created with a stage: construct Handle(gl, gl.CreateShader(stage))");
    return Handle(gl, id);
  }

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  /// Gives up ownership without deleting (ShaderProgram::build hands its program to the host).
  GLuint release() { return std::exchange(id_, 0); }

  void reset() {
    if (!id_ || !gl_) return;
    if constexpr (Kind == ObjectKind::Buffer)
      gl_->DeleteBuffers(1, &id_);
    else if constexpr (Kind == ObjectKind::VertexArray)
      gl_->DeleteVertexArrays(1, &id_);
    else if constexpr (Kind == ObjectKind::Program)
      gl_->DeleteProgram(id_);
    else if constexpr (Kind == ObjectKind::Shader)
      gl_->DeleteShader(id_);
    else if constexpr (Kind == ObjectKind::Query)
      gl_->DeleteQueries(1, &id_);
    else if constexpr (Kind == ObjectKind::Framebuffer)
      gl_->DeleteFramebuffers(1, &id_);
    else if constexpr (Kind == ObjectKind::Renderbuffer)
      gl_->DeleteRenderbuffers(1, &id_);
    else if constexpr (Kind == ObjectKind::Texture)
      gl_->DeleteTextures(1, &id_);
    id_ = 0;
  }

 private:
  const Functions* gl_ = nullptr;
  GLuint id_ = 0;
};

using Buffer = Handle<ObjectKind::Buffer>;
using VertexArray = Handle<ObjectKind::VertexArray>;
using Program = Handle<ObjectKind::Program>;
using Shader = Handle<ObjectKind::Shader>;
using Query = Handle<ObjectKind::Query>;
using Framebuffer = Handle<ObjectKind::Framebuffer>;
using Renderbuffer = Handle<ObjectKind::Renderbuffer>;
using Texture = Handle<ObjectKind::Texture>;

}  // namespace fdphong::gl
