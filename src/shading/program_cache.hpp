// Which program a draw runs, and the programs built so far. describeVariant() turns what is fixed
// for a draw (the configuration, the material's sidedness, a capture) into the stage files and
// #defines of one variant; ProgramCache builds each variant once and keeps it under a key made of
// everything that went into it.
#pragma once

#include "gl/program.hpp"

#include <fdphong/renderer.hpp>

#include <map>
#include <string>

namespace fdphong::shading {

/// What one draw asks of the program.
struct VariantRequest {
  const Config& config;
  bool twoSided = false;  ///< the material's: no culling in the control stage
  bool capture = false;   ///< the transform-feedback variant of Renderer::capture
  bool collectStats = false;
};

/// Whether the variant counts its patch decisions in atomic counters.
bool usesPatchCounters(const VariantRequest& request, const ContextInfo& info);

gl::ProgramDescription describeVariant(const VariantRequest& request, const ContextInfo& info);

class ProgramCache {
 public:
  ProgramCache() = default;
  ProgramCache(const Context::Impl& context, const std::string& shaderDirectory);

  /// The program of `description`, built on first use with FdphongFrame at `uniformBinding` and
  /// the base-colour sampler on `textureUnit`. A build that failed is not retried (its error is
  /// returned again, logged once) until clear().
  Result<GLuint> get(const gl::ProgramDescription& description, GLuint uniformBinding, GLuint textureUnit);
  void clear();
  /// New sources (another shader directory): clears.
  void setShaderDirectory(const std::string& directory);

 private:
  Result<gl::Program> build(const gl::ProgramDescription& description, GLuint uniformBinding, GLuint textureUnit);

  const Context::Impl* context_ = nullptr;
  gl::ShaderSources sources_;
  std::map<std::string, gl::Program> programs_;
  std::map<std::string, std::string> failed_;
};

}  // namespace fdphong::shading
