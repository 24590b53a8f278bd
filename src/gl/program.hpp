// Program assembly and the one compile/link function.
//
// A stage is assembled as: #version, extension lines, generated #defines, then the stage file with
// its #include "..." lines expanded. Every chunk is preceded by `#line 1 N`, where N indexes the
// file, so driver logs (Mesa "0:12(3)", NVIDIA "0(12)") are rewritten to "shaders/<file>:12".
#pragma once

#include "gl/context_impl.hpp"
#include "gl/handle.hpp"

#include <fdphong/result.hpp>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fdphong::gl {

/// Where shader files come from: the copies embedded at build time, or (for hot reload in the
/// viewer, or tests of broken shaders) a directory on disk searched first.
class ShaderSources {
 public:
  ShaderSources() = default;
  explicit ShaderSources(std::string overrideDirectory) : overrideDirectory_(std::move(overrideDirectory)) {}
  /// Adds an in-memory file that shadows everything else (used by tests).
  void addFile(std::string path, std::string text) { extra_.emplace_back(std::move(path), std::move(text)); }
  /// The text of `path` (relative to shaders/, e.g. "include/lighting.glsl").
  Result<std::string> read(const std::string& path) const;

 private:
  std::string overrideDirectory_;
  std::vector<std::pair<std::string, std::string>> extra_;
};

struct StageSource {
  GLenum stage;  ///< GL_VERTEX_SHADER, GL_TESS_CONTROL_SHADER, ...
  std::string path;  ///< relative to shaders/
};

struct ProgramDescription {
  std::string name;  ///< for messages: "subdivision (native, recovery)"
  std::vector<StageSource> stages;
  std::vector<std::string> defines;  ///< "FDPHONG_RECOVERY" or "FDPHONG_MAX_LIGHTS 16"
  std::vector<std::string> extensions;  ///< "GL_ARB_shader_atomic_counters"
  std::vector<std::pair<std::string, GLuint>> attributeLocations;
  std::vector<std::string> feedbackVaryings;  ///< interleaved transform feedback capture
  int glslVersion = 400;
};

/// One assembled stage: the text given to the driver and the file table its #line numbers use.
struct AssembledStage {
  std::string text;
  std::vector<std::string> files;  ///< index N of "#line L N" -> path relative to shaders/
};

Result<AssembledStage> assembleStage(const ShaderSources& sources, const ProgramDescription& program,
                                     const StageSource& stage);

/// Rewrites source-string references in a driver log to shaders/<file>:<line>.
std::string mapLog(std::string_view log, const std::vector<std::string>& files);

/// Compiles and links. Errors name the program, the file and line, and carry the driver's log;
/// a non-empty log on success goes to the log callback as a warning.
Result<Program> buildProgram(const Context::Impl& context, const ShaderSources& sources,
                             const ProgramDescription& program);

const char* stageName(GLenum stage);

}  // namespace fdphong::gl
