// The Renderer: a thin composition of the shading units. The program cache picks and builds the
// variant (program_cache.cpp), the frame block carries camera, material and lights
// (frame_block.cpp), the batch sizer cuts patch draws (batching.cpp) and the statistics queries
// measure them (statistics_queries.cpp); capture() is in capture.cpp. Shaders live in shaders/.
#include "shading/renderer_impl.hpp"

#include "gl/state_guard.hpp"
#include "shading/auto_mode.hpp"
#include "shading/frame_block.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>

namespace fdphong {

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

std::uint64_t Renderer::Impl::nextConfigGeneration() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

Result<Renderer> Renderer::create(const Context& context, const Config& config) {
  if (Status valid = config.validate(context.info()); !valid) return Error{valid.error()};
  auto impl = std::make_unique<Impl>();
  impl->context = &context.impl();
  impl->userConfig = config;
  impl->config = drawingConfig(config);
  impl->configGeneration = Impl::nextConfigGeneration();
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
  impl_->configGeneration = Impl::nextConfigGeneration();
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

void Renderer::beginFrame() {
  impl_->autoPrice.endFrame();
  impl_->queries.beginFrame();
}

const FrameStats& Renderer::frameStats() const {
  for (const shading::MeasuredDraw& draw : impl_->queries.poll()) impl_->learn(draw);
  return impl_->queries.frameStats();
}

Status Renderer::setLights(const std::vector<Light>& lights) {
  if (lights.size() > std::size_t(kMaxLights))
    return Error{std::to_string(lights.size()) + " lights given; at most " + std::to_string(kMaxLights) +
                 " are supported"};
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const Light& l = lights[i];
    // the fields three a line (kept as laid out):
    // clang-format off
    const std::pair<const char*, float> values[] = {
        {"position.x", l.position.x}, {"position.y", l.position.y}, {"position.z", l.position.z},
        {"direction.x", l.direction.x}, {"direction.y", l.direction.y}, {"direction.z", l.direction.z},
        {"colour.r", l.colour.x}, {"colour.g", l.colour.y}, {"colour.b", l.colour.z}, {"intensity", l.intensity},
        {"constantAttenuation", l.constantAttenuation}, {"linearAttenuation", l.linearAttenuation},
        {"quadraticAttenuation", l.quadraticAttenuation}, {"spotInnerDegrees", l.spotInnerDegrees},
        {"spotOuterDegrees", l.spotOuterDegrees}};
    // clang-format on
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
  // one colour a line (kept as laid out):
  // clang-format off
  const std::pair<const char*, float> values[] = {
      {"ambient.r", material.ambient.x}, {"ambient.g", material.ambient.y}, {"ambient.b", material.ambient.z},
      {"diffuse.r", material.diffuse.x}, {"diffuse.g", material.diffuse.y}, {"diffuse.b", material.diffuse.z},
      {"specular.r", material.specular.x}, {"specular.g", material.specular.y}, {"specular.b", material.specular.z}};
  // clang-format on
  for (auto& [name, v] : values)
    if (!std::isfinite(v))
      return Error{std::string("material ") + name + " is " + std::to_string(v) + " (must be finite)"};
  impl_->material = material;
  if (Status ready = impl_->prepare(); !ready) return ready;
  return Status::success();
}

void Renderer::setCamera(const Camera& camera) { impl_->camera = camera; }

// A draw reads top-down: its statistics slot, a plan of everything it will issue (the cluster tier's,
// or the whole index buffer's), then the one skeleton that issues it (draw_execute.cpp).
Status Renderer::draw(const Mesh& mesh, const Mat4& model) {
  Impl& impl = *impl_;
  impl.beginDraw();
  if (impl.clustered(*mesh.impl_)) return impl.execute(impl.planClustered(*mesh.impl_, model));
  DrawRequest request = impl.hostDraw();
  request.creases = mesh.impl_->creased;
  return impl.execute(impl.planIndexed(mesh.vertexArray(), mesh.indexCount(), 4, model, request));
}

Status Renderer::drawVertexArray(std::uint32_t vertexArray, std::uint32_t indexCount, int indexSize,
                                 const Mat4& model) {
  if (indexCount % 3 != 0)
    return Error{"index count " + std::to_string(indexCount) +
                 " is not a multiple of 3: fdphong draws triangle lists only"};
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
      return Error{"vertex array " + std::to_string(vertexArray) + ": index count " + std::to_string(indexCount) +
                   " x " + std::to_string(indexSize) + " bytes runs past its element buffer (" + std::to_string(bytes) +
                   " bytes)"};
  }
  return impl_->drawIndexed(vertexArray, indexCount, indexSize, model, impl_->hostDraw());
}

Status Renderer::Impl::drawIndexed(GLuint vao, std::uint32_t indexCount, int indexSize, const Mat4& model,
                                   const DrawRequest& request) {
  beginDraw();
  return execute(planIndexed(vao, indexCount, indexSize, model, request));
}

Result<shading::DrawPlan> Renderer::Impl::planIndexed(GLuint vao, std::uint32_t indexCount, int indexSize,
                                                      const Mat4& model, const DrawRequest& request) {
  shading::DrawPlan plan;
  if (indexCount == 0) return plan;
  const shading::DrawPath path = shading::pathOf(config);
  Result<GLuint> prog = program(request);
  if (!prog) return Error{prog.error()};
  const std::uint32_t triangles = indexCount / 3;
  const bool cull = config.cullBackFaces && !material.twoSided && shading::rasteriserCulls(path);
  if (shading::tessellates(path)) {
    // A host's vertex array has no clusters: every patch may reach the highest level.
    plan.steps.push_back({*prog, true, cull,
                          shading::patchDraws({{0, triangles, shading::highestLevel(config, context->info)}}, config,
                                              context->info, batches.budgetPatches(config, context->info))});
  } else {
    plan.steps.push_back({*prog, false, cull, {{0, triangles}}});
  }
  if (path == shading::DrawPath::Mixed) {  // its per-vertex pass, then its per-pixel pass
    Result<GLuint> perPixel = perPixelPassProgram(request);
    if (!perPixel) return Error{perPixel.error()};
    if (config.lightPerPixel)  // the per-pixel pass takes every triangle: no per-vertex pass
      plan.steps.back().program = *perPixel;
    else
      plan.steps.push_back({*perPixel, false, cull, {{0, triangles}}});
  }
  plan.vertexArray = vao;
  plan.indexSize = indexSize;
  plan.frame = packFrame(model);
  plan.capture = request.capture;
  plan.what = modeName(config.mode);
  plan.measure.counters = shading::usesPatchCounters(variant(request), context->info);
  plan.measure.triangleCounters = shading::usesTriangleCounters(variant(request), context->info);
  plan.measure.queries = request.collectStats;
  plan.measure.invocations = plan.measure.queries && context->info.pipelineStatistics && shading::tessellates(path);
  plan.stats.patches = triangles;
  if (!plan.measure.counters && shading::tessellates(path)) {
    plan.stats.patchesSubdivided = triangles;  // no per-patch filtering in this variant
    plan.stats.patchCountsMeasured = path == shading::DrawPath::Conventional;
  }
  return plan;
}

}  // namespace fdphong
