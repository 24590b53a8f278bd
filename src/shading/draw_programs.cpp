// Which programs a configuration draws with, from the program cache: the variant of a draw request,
// mixed mode's per-pixel pass, and the cluster tier's plain, per-pixel and patch programs.
#include "shading/renderer_impl.hpp"

namespace fdphong {

void Renderer::Impl::takeProgramBuilds() {
  stats.programsBuilt = programs.built() - programsBuiltSeen;
  stats.programBuildMilliseconds = programs.buildMilliseconds() - buildMsSeen;
  programsBuiltSeen = programs.built();
  buildMsSeen = programs.buildMilliseconds();
}

Status Renderer::Impl::prepare() {
  if (clusterTier()) {
    Result<GLuint> patch = tierPatchProgram();
    if (!patch) return Error{patch.error()};
    Result<GLuint> plain = plainProgram();
    if (!plain) return Error{plain.error()};
    if (autoMode()) {
      Result<GLuint> phong = phongProgram();
      if (!phong) return Error{phong.error()};
    }
    if (config.mode != ShadingMode::Mixed) return Status::success();
    // Mixed mode draws the host's VAOs (no clusters) and the clusters it tests per triangle with
    // its two passes.
  }
  Result<GLuint> program = config.mode == ShadingMode::Mixed && config.lightPerPixel ? perPixelPassProgram(hostDraw())
                                                                                    : this->program(hostDraw());
  if (!program) return Error{program.error()};
  if (config.mode == ShadingMode::Mixed) {
    Result<GLuint> perPixel = perPixelPassProgram(hostDraw());
    if (!perPixel) return Error{perPixel.error()};
  }
  return Status::success();
}

Result<GLuint> Renderer::Impl::program(const DrawRequest& request) {
  return programs.get(variant(request), context->info, config.uniformBinding, config.textureUnit);
}

Result<GLuint> Renderer::Impl::perPixelPassProgram(const DrawRequest& request) {
  shading::VariantRequest v = variant(request);
  v.perPixelPass = true;
  return programs.get(v, context->info, config.uniformBinding, config.textureUnit);
}

Result<GLuint> Renderer::Impl::plainProgram() {
  Config gouraud = config;
  gouraud.mode = ShadingMode::Gouraud;  // Phong's program under Config::lightPerPixel
  return programs.get({gouraud, material, lights, false, false, false}, context->info, config.uniformBinding,
                      config.textureUnit);
}

Result<GLuint> Renderer::Impl::phongProgram() {
  Config phong = config;
  phong.mode = ShadingMode::Phong;
  return programs.get({phong, material, lights, false, false, false}, context->info, config.uniformBinding,
                      config.textureUnit);
}

Result<GLuint> Renderer::Impl::tierPatchProgram(bool creases) {
  return config.mode == ShadingMode::Mixed ? phongProgram() : program(clusterDraw(creases));
}

}  // namespace fdphong
