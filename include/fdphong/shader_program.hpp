// fdphong/shader_program.hpp: a program of the host's own, built by fdphong's one compile path.
//
// For a front-end that draws something of its own beside fdphong's renders (the viewer's
// compositor) and wants fdphong's handling of shader errors: the whole driver log (no fixed-size
// buffer), each message mapped to the stage and line, a log on success sent to the Context's log
// callback as a warning. The stages are files of fdphong's shader tree for the build, so messages
// call them "shaders/<name>". The program is compiled and linked through the Context's function
// table; the host binds it and sets its uniforms with its own loader, as for any program of its own.
//
// Same rules as every fdphong object: use it where the Context's GL context is current, destroy it
// before the Context.
#pragma once

#include <fdphong/context.hpp>
#include <fdphong/result.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fdphong {

enum class ShaderStage { Vertex, TessControl, TessEvaluation, Geometry, Fragment };

struct ShaderStageSource {
  ShaderStage stage = ShaderStage::Vertex;
  std::string name;  ///< the stage's path in the source tree ("viewer/composite.frag"); unique
  /// GLSL without a #version line: fdphong puts "#version <glslVersion> core" first.
  std::string text;
};

struct ShaderProgramDescription {
  std::string name;  ///< for messages: "viewer composite"
  std::vector<ShaderStageSource> stages;
  int glslVersion = 330;
};

class ShaderProgram {
 public:
  /// Compiles every stage and links them. The error names the program, the stage and its lines,
  /// and carries the driver's log.
  static Result<ShaderProgram> build(const Context& context, const ShaderProgramDescription& description);

  /// GL name of the program (for glUseProgram, glGetUniformLocation); 0 once moved from.
  std::uint32_t id() const { return id_; }

  ShaderProgram(ShaderProgram&& other) noexcept : context_(other.context_), id_(std::exchange(other.id_, 0)) {}
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ~ShaderProgram();  ///< deletes the program through the Context's function table

 private:
  ShaderProgram(const Context::Impl& context, std::uint32_t id) : context_(&context), id_(id) {}
  const Context::Impl* context_ = nullptr;  // stays put when the Context moves
  std::uint32_t id_ = 0;
};

}  // namespace fdphong
