#include "epoxy_program.hpp"

#include <epoxy/gl.h>

#include <algorithm>

namespace fdphong::bench {
namespace {

std::string infoLog(GLuint object, bool program) {
  GLint length = 0;
  program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(std::max(length, 1)), '\0');
  program ? glGetProgramInfoLog(object, length, nullptr, log.data())
          : glGetShaderInfoLog(object, length, nullptr, log.data());
  return log;
}

Result<GLuint> compile(const std::string& what, GLenum stage, const std::string& source) {
  GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  std::string log = infoLog(shader, false);
  glDeleteShader(shader);
  return Error{what + ": the " + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
               " shader does not compile: " + log + "\n" + source};
}

}  // namespace

Result<std::uint32_t> buildEpoxyProgram(const std::string& what, const std::string& vertex,
                                        const std::string& fragment) {
  Result<GLuint> vs = compile(what, GL_VERTEX_SHADER, vertex);
  if (!vs) return Error{vs.error()};
  Result<GLuint> fs = compile(what, GL_FRAGMENT_SHADER, fragment);
  if (!fs) {
    glDeleteShader(*vs);
    return Error{fs.error()};
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  glLinkProgram(program);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok) return program;
  std::string log = infoLog(program, true);
  glDeleteProgram(program);
  return Error{what + ": the program does not link: " + log};
}

}  // namespace fdphong::bench
