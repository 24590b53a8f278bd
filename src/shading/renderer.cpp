// The Renderer: a thin composition of the shading units. The program cache picks and builds the
// variant (program_cache.cpp), the frame block carries camera, material and lights
// (frame_block.cpp), the batch sizer cuts patch draws (batching.cpp) and the statistics queries
// measure them (statistics_queries.cpp); capture() is in capture.cpp. Shaders live in shaders/.
#include "shading/renderer_impl.hpp"

#include "gl/state_guard.hpp"
#include "shading/auto_mode.hpp"
#include "shading/frame_block.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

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
  Result<GLuint> program = this->program(hostDraw());
  if (!program) return Error{program.error()};
  if (config.mode == ShadingMode::Mixed) {
    Result<GLuint> perPixel = perPixelPassProgram(hostDraw());
    if (!perPixel) return Error{perPixel.error()};
  }
  return Status::success();
}

Result<GLuint> Renderer::Impl::program(const DrawRequest& request) {
  return programs.get(shading::describeVariant(variant(request), context->info), config.uniformBinding,
                      config.textureUnit);
}

Result<GLuint> Renderer::Impl::perPixelPassProgram(const DrawRequest& request) {
  shading::VariantRequest v = variant(request);
  v.perPixelPass = true;
  return programs.get(shading::describeVariant(v, context->info), config.uniformBinding, config.textureUnit);
}

void Renderer::Impl::learn(const shading::MeasuredDraw& draw) {
  if (draw.read.queries && config.mode == ShadingMode::Subdivision) batches.observe(draw.stats, draw.read.counters);
}

void Renderer::Impl::resolve() {
  if (std::optional<shading::MeasuredDraw> last = queries.resolveLast()) {
    stats = last->stats;
    learn(*last);
  }
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Config drawingConfig(const Config& config) {
  if (config.mode != ShadingMode::Auto) return config;
  Config c = config;
  c.mode = ShadingMode::Subdivision;
  c.adaptive = true;
  c.conventional = false;
  c.errorTarget = shading::autoSubdivisionTarget(config.errorTarget);  // auto aims under its target
  return c;
}

Result<Renderer> Renderer::create(const Context& context, const Config& config) {
  if (Status valid = config.validate(context.info()); !valid) return Error{valid.error()};
  auto impl = std::make_unique<Impl>();
  impl->context = &context.impl();
  impl->userConfig = config;
  impl->config = drawingConfig(config);
  impl->programs = shading::ProgramCache(context.impl(), config.shaderDirectory);
  const gl::Functions& gl = context.impl().gl;
  impl->frameBuffer = gl::Buffer::create(gl);
  impl->queries = shading::StatisticsQueries::create(gl);
  if (Status ready = impl->prepare(); !ready) return Error{ready.error()};
  return Renderer(std::move(impl));
}

Status Renderer::setConfig(const Config& config) {
  if (Status valid = config.validate(impl_->context->info); !valid) return valid;
  bool newSources = config.shaderDirectory != impl_->config.shaderDirectory;
  // The measured triangles per patch (batch sizing) stays valid unless the levels can change.
  if (shading::levelsMayDiffer(impl_->config, drawingConfig(config))) impl_->batches.forget();
  impl_->userConfig = config;
  impl_->config = drawingConfig(config);
  if (newSources) impl_->programs.setShaderDirectory(config.shaderDirectory);
  if (Status ready = impl_->prepare(); !ready) return ready;
  return Status::success();
}

const Config& Renderer::config() const { return impl_->userConfig; }

Status Renderer::reloadShaders() {
  impl_->programs.clear();
  if (Status ready = impl_->prepare(); !ready) return ready;
  return Status::success();
}
std::size_t Renderer::programCount() const { return impl_->programs.size(); }

const Stats& Renderer::stats() const {
  impl_->resolve();
  return impl_->stats;
}

Status Renderer::setLights(const std::vector<Light>& lights) {
  if (lights.size() > std::size_t(kMaxLights))
    return Error{std::to_string(lights.size()) + " lights given; at most " + std::to_string(kMaxLights) + " are supported"};
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const Light& l = lights[i];
    const std::pair<const char*, float> values[] = {
        {"position.x", l.position.x}, {"position.y", l.position.y}, {"position.z", l.position.z},
        {"direction.x", l.direction.x}, {"direction.y", l.direction.y}, {"direction.z", l.direction.z},
        {"colour.r", l.colour.x}, {"colour.g", l.colour.y}, {"colour.b", l.colour.z}, {"intensity", l.intensity},
        {"constantAttenuation", l.constantAttenuation}, {"linearAttenuation", l.linearAttenuation},
        {"quadraticAttenuation", l.quadraticAttenuation}, {"spotInnerDegrees", l.spotInnerDegrees},
        {"spotOuterDegrees", l.spotOuterDegrees}};
    for (auto& [name, v] : values)
      if (!std::isfinite(v))
        return Error{"light " + std::to_string(i) + " " + name + " is " + std::to_string(v) + " (must be finite)"};
    if (l.type != LightType::Point && length(l.direction) == 0)
      return Error{"light " + std::to_string(i) + " has a zero direction"};
  }
  impl_->lights = lights;
  // A light set of a new shape: its variant compiles now (errors surface here), then is kept.
  if (Status ready = impl_->prepare(); !ready) return ready;
  return Status::success();
}

Status Renderer::setMaterial(const Material& material) {
  if (!(material.shininess >= 1.0f && material.shininess <= 1024.0f))
    return Error{"shininess " + std::to_string(material.shininess) + " is out of range (1..1024)"};
  const std::pair<const char*, float> values[] = {
      {"ambient.r", material.ambient.x}, {"ambient.g", material.ambient.y}, {"ambient.b", material.ambient.z},
      {"diffuse.r", material.diffuse.x}, {"diffuse.g", material.diffuse.y}, {"diffuse.b", material.diffuse.z},
      {"specular.r", material.specular.x}, {"specular.g", material.specular.y}, {"specular.b", material.specular.z}};
  for (auto& [name, v] : values)
    if (!std::isfinite(v)) return Error{std::string("material ") + name + " is " + std::to_string(v) + " (must be finite)"};
  impl_->material = material;
  if (Status ready = impl_->prepare(); !ready) return ready;
  return Status::success();
}

void Renderer::setCamera(const Camera& camera) { impl_->camera = camera; }

Status Renderer::draw(const Mesh& mesh, const Mat4& model) {
  if (impl_->clustered(*mesh.impl_)) return impl_->drawClustered(*mesh.impl_, model);
  return impl_->drawIndexed(mesh.vertexArray(), mesh.indexCount(), 4, model, impl_->hostDraw());
}

Status Renderer::drawVertexArray(std::uint32_t vertexArray, std::uint32_t indexCount, int indexSize, const Mat4& model) {
  if (indexCount % 3 != 0)
    return Error{"index count " + std::to_string(indexCount) + " is not a multiple of 3: fdphong draws triangle lists only"};
  if (indexSize != 1 && indexSize != 2 && indexSize != 4)
    return Error{"index size " + std::to_string(indexSize) + " is not 1, 2 or 4 bytes"};
  if (vertexArray == 0) return Error{"vertex array 0 is not a VAO (core profile needs one)"};
  if (indexCount > 0) {
    const gl::Functions& g = impl_->gl();
    // Asked with glIsVertexArray, not by provoking and draining a GL error: the host's pending
    // errors stay the host's.
    if (!g.IsVertexArray(vertexArray))
      return Error{"vertex array " + std::to_string(vertexArray) + " is not a VAO (GL_INVALID_OPERATION)"};
    GLint elements = 0, bytes = 0;
    {
      auto kept = gl::keepVertexArray(g);
      g.BindVertexArray(vertexArray);
      g.GetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &elements);
      if (elements) g.GetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &bytes);
    }
    if (!elements) return Error{"vertex array " + std::to_string(vertexArray) + " has no element buffer"};
    if (std::uint64_t(indexCount) * std::uint64_t(indexSize) > std::uint64_t(bytes))
      return Error{"vertex array " + std::to_string(vertexArray) + ": index count " + std::to_string(indexCount) + " x " +
                   std::to_string(indexSize) + " bytes runs past its element buffer (" + std::to_string(bytes) + " bytes)"};
  }
  return impl_->drawIndexed(vertexArray, indexCount, indexSize, model, impl_->hostDraw());
}

shading::FrameBlock Renderer::Impl::packFrame(const Mat4& model) const {
  shading::FrameBlock frame;
  shading::packFrame(frame, {camera, material, lights, config, context->info.maxTessGenLevel}, model);
  return frame;
}

void Renderer::Impl::uploadFrame(const shading::FrameBlock& frame) {
  const gl::Functions& g = gl();
  g.BindBuffer(GL_UNIFORM_BUFFER, frameBuffer.id());
  g.BufferData(GL_UNIFORM_BUFFER, sizeof frame, &frame, GL_STREAM_DRAW);
  g.BindBufferBase(GL_UNIFORM_BUFFER, config.uniformBinding, frameBuffer.id());
}

void Renderer::Impl::setPipelineState(GLuint program, GLuint vao) {
  const gl::Functions& g = gl();
  g.UseProgram(program);
  g.BindVertexArray(vao);
  g.Enable(GL_DEPTH_TEST);
  g.DepthFunc(GL_LESS);
  g.DepthMask(GL_TRUE);
  g.Disable(GL_BLEND);
  g.PolygonMode(GL_FRONT_AND_BACK, config.wireframe ? GL_LINE : GL_FILL);
  // Phong, Gouraud, mixed, quadratic and the conventional TES cull in the rasteriser, per
  // triangle (the geometry stages of mixed and quadratic only drop what it would certainly cull:
  // patch_filter.glsl, fdphongBackFacing). The paper's subdivision culls once per patch in the
  // control stage, by the same conservative test, and draws every generated triangle of a kept
  // patch: a rasteriser test there would drop the generated triangles that rounding flips
  // (measured: a crack pixel at lattice level 25 on the watertight test's torus).
  bool rasterCull = config.cullBackFaces && !material.twoSided &&
                    (config.mode != ShadingMode::Subdivision || config.conventional);
  rasterCull ? g.Enable(GL_CULL_FACE) : g.Disable(GL_CULL_FACE);
  if (material.baseColourTexture) {
    g.ActiveTexture(GL_TEXTURE0 + config.textureUnit);
    g.BindTexture(GL_TEXTURE_2D, material.baseColourTexture);
  }
}

// The draw calls: one for Phong and Gouraud, two for mixed mode (its per-vertex pass, bound, then
// `perPixelPass`), patch draws cut by the batch sizer for subdivision.
void Renderer::Impl::submit(std::uint32_t indexCount, int indexSize, GLuint perPixelPass) {
  const gl::Functions& g = gl();
  if (config.mode != ShadingMode::Subdivision) {
    g.DrawElements(GL_TRIANGLES, GLsizei(indexCount), indexType(indexSize), nullptr);
    stats.drawCalls = 1;
    if (config.mode == ShadingMode::Mixed) {
      g.UseProgram(perPixelPass);
      g.DrawElements(GL_TRIANGLES, GLsizei(indexCount), indexType(indexSize), nullptr);
      stats.drawCalls = 2;
    }
    return;
  }
  g.PatchParameteri(GL_PATCH_VERTICES, 3);
  // A host's vertex array has no clusters: every patch may reach the highest level.
  submitPatches({{0, indexCount / 3, shading::highestLevel(config, context->info)}}, indexSize);
}

// Patches of the bound element buffer, in draws sized by their ranges' level bounds (patchDraws).
void Renderer::Impl::submitPatches(const std::vector<shading::PatchRange>& ranges, int indexSize) {
  const gl::Functions& g = gl();
  for (auto [first, count] : shading::patchDraws(ranges, config, context->info, batches.budgetPatches(config, context->info))) {
    g.DrawElements(GL_PATCHES, GLsizei(count * 3), indexType(indexSize),
                   reinterpret_cast<const void*>(std::uintptr_t(first) * 3 * std::uintptr_t(indexSize)));
    ++stats.drawCalls;
  }
}

Status Renderer::Impl::drawIndexed(GLuint vao, std::uint32_t indexCount, int indexSize, const Mat4& model,
                                   const DrawRequest& request) {
  // A slot of its own for this draw's measurements; an old draw's results the host never read
  // still teach the batch sizer, if the GPU has them.
  if (std::optional<shading::MeasuredDraw> old = queries.advance()) learn(*old);
  stats = Stats{};
  if (indexCount == 0) return Status::success();
  Result<GLuint> prog = program(request);
  Result<GLuint> perPixel = prog && config.mode == ShadingMode::Mixed ? perPixelPassProgram(request) : Result<GLuint>(0u);
  takeProgramBuilds();
  if (!prog) return Error{prog.error()};
  if (!perPixel) return Error{perPixel.error()};

  gl::ErrorScope errors(*context, "draw");
  gl::StateGuard guard(gl(), config.uniformBinding, config.atomicCounterBinding, config.textureUnit,
                       context->info.atomicCounters);
  uploadFrame(packFrame(model));
  shading::Measurements measure;
  measure.counters = shading::usesPatchCounters(variant(request), context->info);
  measure.triangleCounters = shading::usesTriangleCounters(variant(request), context->info);
  measure.queries = request.collectStats;
  measure.invocations = measure.queries && context->info.pipelineStatistics && config.mode == ShadingMode::Subdivision;
  if (measure.counters || measure.triangleCounters) queries.bindCounters(config.atomicCounterBinding);
  setPipelineState(*prog, vao);

  queries.begin(measure);
  stats.patches = indexCount / 3;
  if (request.capture) gl().BeginTransformFeedback(GL_TRIANGLES);
  submit(indexCount, indexSize, *perPixel);
  if (request.capture) gl().EndTransformFeedback();
  if (!measure.counters && config.mode == ShadingMode::Subdivision) {
    stats.patchesSubdivided = stats.patches;  // no per-patch filtering in this variant
    stats.patchCountsMeasured = config.conventional;
  }
  queries.end(stats);
  if (std::string raised = errors.raised(); !raised.empty())
    return Error{std::string("draw (") + modeName(config.mode) + ") raised " + raised};
  return Status::success();
}

}  // namespace fdphong
