// fdphong::ShaderProgram: a host's stages handed to the program assembly (gl/program.hpp) as
// in-memory files, so they take the same compile/link path and errors as fdphong's own.
#include <fdphong/shader_program.hpp>

#include "gl/context_impl.hpp"
#include "gl/program.hpp"

namespace fdphong {

namespace {
GLenum glStage(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::Vertex: return GL_VERTEX_SHADER;
    case ShaderStage::TessControl: return GL_TESS_CONTROL_SHADER;
    case ShaderStage::TessEvaluation: return GL_TESS_EVALUATION_SHADER;
    case ShaderStage::Geometry: return GL_GEOMETRY_SHADER;
    case ShaderStage::Fragment: return GL_FRAGMENT_SHADER;
  }
  return GL_NONE;
}
}  // namespace

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this == &other) return *this;
  if (id_) context_->gl.DeleteProgram(id_);
  context_ = other.context_;
  id_ = std::exchange(other.id_, 0);
  return *this;
}

ShaderProgram::~ShaderProgram() {
  if (id_) context_->gl.DeleteProgram(id_);
}

Result<ShaderProgram> ShaderProgram::build(const Context& context, const ShaderProgramDescription& description) {
  if (description.stages.empty()) return Error{description.name + ": a program needs at least one stage"};
  gl::ShaderSources sources;
  gl::ProgramDescription program;
  program.name = description.name;
  program.glslVersion = description.glslVersion;
  for (const ShaderStageSource& stage : description.stages) {
    for (const gl::StageSource& earlier : program.stages)
      if (earlier.path == stage.name) return Error{description.name + ": two stages are named " + stage.name};
    sources.addFile(stage.name, stage.text);
    program.stages.push_back({glStage(stage.stage), stage.name});
  }
  Result<gl::Program> built = gl::buildProgram(context.impl(), sources, program);
  if (!built) return Error{built.error()};
  return ShaderProgram(context.impl(), built->release());
}

}  // namespace fdphong
