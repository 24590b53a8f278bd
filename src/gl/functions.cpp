#include "gl/functions.hpp"

namespace fdphong::gl {

Status loadFunctions(Functions& gl, const GetProcAddress& getProcAddress) {
  if (!getProcAddress) return Error{"no getProcAddress given"};
  std::string missing;
#define FDPHONG_GL_LOAD_REQUIRED(type, name)                    \
  gl.name = reinterpret_cast<type>(getProcAddress("gl" #name)); \
  if (!gl.name) missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
#define FDPHONG_GL_LOAD_OPTIONAL(type, name) gl.name = reinterpret_cast<type>(getProcAddress("gl" #name));
  FDPHONG_GL_REQUIRED(FDPHONG_GL_LOAD_REQUIRED)
  FDPHONG_GL_OPTIONAL(FDPHONG_GL_LOAD_OPTIONAL)
#undef FDPHONG_GL_LOAD_REQUIRED
#undef FDPHONG_GL_LOAD_OPTIONAL
  if (!missing.empty()) return Error{"GL entry points missing (needs GL 4.0 core): " + missing};
  return Status::success();
}

const char* errorName(GLenum error) {
  switch (error) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error (unknown code)";
  }
}

}  // namespace fdphong::gl
