// The draw path of every mode: program selection, the per-draw uniform block, batching of patch
// draws, statistics. Shaders live in shaders/; this file decides which variant runs and feeds it.
#include <fdphong/renderer.hpp>

#include "gl/context_impl.hpp"
#include "gl/handle.hpp"
#include "gl/program.hpp"
#include "gl/state_guard.hpp"
#include "shading/frame_block.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

namespace fdphong {

const char* modeName(ShadingMode mode) {
  switch (mode) {
    case ShadingMode::Phong: return "phong";
    case ShadingMode::Gouraud: return "gouraud";
    case ShadingMode::Subdivision: return "subdiv";
  }
  return "unknown";
}

const char* patternName(TessellationPattern p) { return p == TessellationPattern::Native ? "native" : "lattice"; }

Result<ShadingMode> parseMode(const std::string& name) {
  for (ShadingMode m : {ShadingMode::Phong, ShadingMode::Gouraud, ShadingMode::Subdivision})
    if (name == modeName(m)) return m;
  return Error{"mode \"" + name + "\": expected phong, gouraud or subdiv"};
}

Result<TessellationPattern> parsePattern(const std::string& name) {
  for (TessellationPattern p : {TessellationPattern::Native, TessellationPattern::Lattice})
    if (name == patternName(p)) return p;
  return Error{"pattern \"" + name + "\": expected native or lattice"};
}

Status Config::validate(const ContextInfo& info) const {
  int maxTess = info.maxTessGenLevel > 0 ? info.maxTessGenLevel : 64;
  if (level < 1 || level > maxTess)
    return Error{"level " + std::to_string(level) + " is out of range (1.." + std::to_string(maxTess) + ")"};
  if (maxLevel < 1 || maxLevel > maxTess)
    return Error{"max level " + std::to_string(maxLevel) + " is out of range (1.." + std::to_string(maxTess) + ")"};
  if (!(errorTarget > 0.0f && errorTarget <= 255.0f))
    return Error{"error target " + std::to_string(errorTarget) + " is out of range (0..255, in 1/255 units)"};
  if (!(pixelsPerEdge >= 0.5f && pixelsPerEdge <= 4096.0f))
    return Error{"pixels per edge " + std::to_string(pixelsPerEdge) + " is out of range (0.5..4096)"};
  if (!(hTestThreshold >= 0.0f && hTestThreshold < 1.0f))
    return Error{"H-test threshold " + std::to_string(hTestThreshold) + " is out of range (0..1)"};
  if (adaptive && pattern == TessellationPattern::Lattice)
    return Error{"the lattice pattern needs one level for all edges; adaptive levels need the native pattern"};
  if (batchTriangleBudget < 0)
    return Error{"batch triangle budget " + std::to_string(batchTriangleBudget) + " is negative (0 = automatic)"};
  auto range = [](const char* what, std::uint32_t value, int limit) -> Status {
    if (limit > 0 && value >= std::uint32_t(limit))
      return Error{std::string(what) + " " + std::to_string(value) + " is out of range (0.." + std::to_string(limit - 1) + ")"};
    return Status::success();
  };
  if (uniformBinding > 1000) return Error{"uniform binding " + std::to_string(uniformBinding) + " is implausible"};
  if (Status s = range("uniform binding", uniformBinding, info.maxUniformBufferBindings); !s) return s;
  if (Status s = range("atomic counter binding", atomicCounterBinding, info.maxAtomicCounterBufferBindings); !s) return s;
  if (Status s = range("texture unit", textureUnit, info.maxCombinedTextureImageUnits); !s) return s;
  if (Status s = range("position location", locations.position, info.maxVertexAttribs); !s) return s;
  if (Status s = range("normal location", locations.normal, info.maxVertexAttribs); !s) return s;
  if (Status s = range("texture coordinate location", locations.texCoord, info.maxVertexAttribs); !s) return s;
  return Status::success();
}

Stats& Stats::operator+=(const Stats& s) {
  patches += s.patches;
  patchesCulledBackFace += s.patchesCulledBackFace;
  patchesCulledFrustum += s.patchesCulledFrustum;
  patchesWhole += s.patchesWhole;
  patchesSubdivided += s.patchesSubdivided;
  primitivesGenerated += s.primitivesGenerated;
  evaluationInvocations += s.evaluationInvocations;
  drawCalls += s.drawCalls;
  patchCountsMeasured = s.patchCountsMeasured;
  invocationsMeasured = s.invocationsMeasured;
  gpuMilliseconds = s.gpuMilliseconds >= 0 && gpuMilliseconds >= 0 ? gpuMilliseconds + s.gpuMilliseconds : -1;
  return *this;
}

struct Renderer::Impl {
  const Context::Impl* context = nullptr;
  Config config;
  gl::ShaderSources sources;
  std::vector<Light> lights;
  Material material;
  Camera camera;
  Stats stats;
  std::map<std::string, gl::Program> programs;
  std::map<std::string, std::string> failedPrograms;  // key -> error: not recompiled on every draw
  gl::Buffer frameBuffer;
  gl::Buffer counterBuffer;
  gl::Query primitivesQuery, invocationsQuery, timeQuery;
  double lastTrianglesPerPatch = 0;  // measured, for batching adaptive levels

  const gl::Functions& gl() const { return context->gl; }

  bool statsCounters() const {
    return config.collectStats && context->info.atomicCounters && config.mode == ShadingMode::Subdivision &&
           !config.conventional;
  }

  bool capturing = false;  // building/using the transform-feedback variant

  gl::ProgramDescription describe() const {
    gl::ProgramDescription d;
    d.attributeLocations = {{"fdphongPosition", config.locations.position},
                            {"fdphongNormal", config.locations.normal},
                            {"fdphongTexCoord", config.locations.texCoord}};
    d.defines = config.extraDefines;
    switch (config.mode) {
      case ShadingMode::Phong:
        d.name = "phong";
        d.stages = {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong.frag"}};
        break;
      case ShadingMode::Gouraud:
        d.name = "gouraud";
        d.stages = {{GL_VERTEX_SHADER, "gouraud.vert"}, {GL_FRAGMENT_SHADER, "colour.frag"}};
        break;
      case ShadingMode::Subdivision: {
        d.stages = {{GL_VERTEX_SHADER, "subdivision.vert"},
                    {GL_TESS_CONTROL_SHADER, "subdivision.tesc"},
                    {GL_TESS_EVALUATION_SHADER, "subdivision.tese"},
                    {GL_FRAGMENT_SHADER, "colour.frag"}};
        if (capturing) {
          d.defines.push_back("FDPHONG_CAPTURE");
          d.feedbackVaryings = {"fdCaptureClip", "fdCaptureEye", "vDiffuse", "vSpecular", "fdCaptureOuter",
                                "fdCaptureInner", "fdCaptureCornerIds"};
        }
        if (config.conventional) {
          d.name = "subdivision (conventional)";
          d.stages = {{GL_VERTEX_SHADER, "conventional.vert"},
                      {GL_TESS_CONTROL_SHADER, "conventional.tesc"},
                      {GL_TESS_EVALUATION_SHADER, "conventional.tese"},
                      {GL_FRAGMENT_SHADER, "colour.frag"}};
          break;
        }
        d.name = std::string("subdivision (") + patternName(config.pattern) + (config.recovery ? ", recovery" : "") +
                 (config.dualSpace ? ", dual space" : "") + ")";
        if (config.pattern == TessellationPattern::Lattice) d.defines.push_back("FDPHONG_PATTERN_LATTICE");
        if (config.recovery) d.defines.push_back("FDPHONG_RECOVERY");
        if (config.dualSpace) d.defines.push_back("FDPHONG_DUAL_SPACE");
        if (config.cullBackFaces && !material.twoSided) d.defines.push_back("FDPHONG_CULL");
        if (config.clip) d.defines.push_back("FDPHONG_CLIP");
        // The lattice takes one level for every edge of every patch: an H-test that left some
        // patches (or edges) at level 1 would open T-junctions against their neighbours.
        // At uniform level 1 every edge is at level 1 anyway: the H-test could change nothing and
        // would only cost its light loops (measured 2.2-2.6 us per patch on llvmpipe).
        if (config.hTest && config.pattern == TessellationPattern::Native && (config.adaptive || config.level > 1))
          d.defines.push_back("FDPHONG_HTEST");
        if (config.adaptive) d.defines.push_back("FDPHONG_ADAPTIVE");
        if (statsCounters()) {
          d.defines.push_back("FDPHONG_STATS");
          d.defines.push_back("FDPHONG_ATOMIC_COUNTER_BINDING " + std::to_string(config.atomicCounterBinding));
          d.glslVersion = 420;
          if (context->info.majorVersion * 10 + context->info.minorVersion < 42)
            d.extensions.push_back("GL_ARB_shader_atomic_counters");
        }
        break;
      }
    }
    return d;
  }

  static std::string keyOf(const gl::ProgramDescription& d) {
    std::string key = d.name + "|" + std::to_string(d.glslVersion) + (d.feedbackVaryings.empty() ? "" : "|capture");
    for (auto& s : d.defines) key += "|" + s;
    return key;
  }

  Result<GLuint> program() {
    gl::ProgramDescription d = describe();
    std::string key = keyOf(d) + "|ubo " + std::to_string(config.uniformBinding) + "|unit " + std::to_string(config.textureUnit);
    auto found = programs.find(key);
    if (found != programs.end()) return found->second.id();
    if (auto failed = failedPrograms.find(key); failed != failedPrograms.end()) return Error{failed->second};
    Result<gl::Program> built = gl::buildProgram(*context, sources, d);
    if (!built) {
      context->log(LogLevel::Error, built.error());  // once: later draws return the same error quietly
      failedPrograms.emplace(key, built.error());
      return Error{built.error()};
    }
    const gl::Functions& g = gl();
    GLuint id = built->id();
    GLuint block = g.GetUniformBlockIndex(id, "FdphongFrame");
    if (block != GL_INVALID_INDEX) g.UniformBlockBinding(id, block, config.uniformBinding);
    GLint previous = 0;
    g.GetIntegerv(GL_CURRENT_PROGRAM, &previous);
    g.UseProgram(id);
    GLint sampler = g.GetUniformLocation(id, "fdphongBaseColour");
    if (sampler >= 0) g.Uniform1i(sampler, GLint(config.textureUnit));
    g.UseProgram(GLuint(previous));
    programs.emplace(key, std::move(built).value());
    return id;
  }

  void fillFrame(shading::FrameBlock& f, const Mat4& model) const {
    std::memset(&f, 0, sizeof f);
    // Composed in double (Mat4 is double): a camera's and an object's large translations cancel
    // here, before the product is rounded to float for the GPU.
    Mat4 modelView = camera.view * model;
    Mat4 mvp = camera.projection * modelView;
    Mat4 normal = transpose(inverse(modelView));
    for (int c = 0; c < 4; ++c) normal(3, c) = normal(c, 3) = 0;
    normal(3, 3) = 1;
    auto toFloat = [](float* out, const Mat4& m) {
      for (int i = 0; i < 16; ++i) out[i] = float(m.m[i]);
    };
    toFloat(f.modelView, modelView);
    toFloat(f.projection, camera.projection);
    toFloat(f.modelViewProjection, mvp);
    toFloat(f.normalMatrix, normal);
    f.viewport[2] = float(camera.viewportWidth);
    f.viewport[3] = float(camera.viewportHeight);
    auto put3 = [](float* out, Vec3 v, float w) { out[0] = v.x; out[1] = v.y; out[2] = v.z; out[3] = w; };
    put3(f.ambient, material.ambient, 1);
    put3(f.diffuse, material.diffuse, 1);
    put3(f.specular, material.specular, material.shininess);
    std::int32_t flags = 0;
    if (config.srgbOutput) flags |= shading::kFlagSrgb;
    if (material.twoSided) flags |= shading::kFlagTwoSided;
    if (material.baseColourTexture) flags |= shading::kFlagTexture;
    if (config.reflection == ReflectionModel::BlinnPhong) flags |= shading::kFlagBlinn;
    f.counts[0] = std::int32_t(lights.size());
    f.counts[1] = config.level;
    f.counts[2] = flags;
    f.counts[3] = std::min(config.maxLevel, context->info.maxTessGenLevel);
    f.tessParams[0] = config.pixelsPerEdge;
    f.tessParams[1] = config.errorTarget;
    f.tessParams[2] = config.hTestThreshold;
    const float degrees = 3.14159265358979f / 180.0f;
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const Light& l = lights[i];
      shading::FrameLight& out = f.lights[i];
      Vec4 p = camera.view * Vec4{l.position.x, l.position.y, l.position.z, 1};
      Vec4 d = camera.view * Vec4{l.direction.x, l.direction.y, l.direction.z, 0};
      Vec3 dir = normalize(Vec3{d.x, d.y, d.z});
      float type = l.type == LightType::Directional ? 0.f : l.type == LightType::Point ? 1.f : 2.f;
      put3(out.position, Vec3{p.x, p.y, p.z}, type);
      put3(out.direction, dir, std::cos(l.spotOuterDegrees * degrees));
      put3(out.colour, l.colour * l.intensity, std::cos(l.spotInnerDegrees * degrees));
      put3(out.attenuation, Vec3{l.constantAttenuation, l.linearAttenuation, l.quadraticAttenuation}, 0);
    }
  }

  // The highest level any edge or interior of this variant can get.
  int highestLevel() const {
    int cap = context->info.maxTessGenLevel > 0 ? context->info.maxTessGenLevel : 64;
    return std::min(config.adaptive ? config.maxLevel : config.level, cap);
  }

  // Vertices the tessellator generates for one patch with every level at `level`: the native
  // triangle domain's concentric rings (3h(h+1)+1 for L = 2h, 3(h+1)^2 for L = 2h+1), or the
  // quad domain's (L+1)^2 grid. Lower outer levels only remove vertices.
  std::uint32_t verticesPerPatch(int level) const {
    std::uint32_t l = std::uint32_t(std::max(level, 1));
    if (config.pattern == TessellationPattern::Lattice && !config.conventional) return (l + 1) * (l + 1);
    std::uint32_t h = l / 2;
    return l % 2 == 0 ? 3 * h * (h + 1) + 1 : 3 * (h + 1) * (h + 1);
  }

  std::uint32_t patchesPerBatch() const {
    std::uint32_t limit = 0;  // 0: no limit
    if (std::uint32_t run = context->info.maxTessellatedVerticesPerRun; run > 0) {
      // Mesa's draw module (llvmpipe, softpipe) keeps the evaluation stage's output connectivity
      // in 16-bit indices (draw_tess.c: `uint16_t *elts`, one array for all the patches of one
      // run of the stage, each patch's vertices padded to a multiple of 4). A run whose patches
      // generate more than 65536 vertices wraps those indices: its triangles connect the wrong
      // vertices and whole wedges of the mesh vanish. The draw module cuts a draw into runs of at
      // most 1024 indices (341 patches) but no smaller, so fdphong keeps every draw under the
      // limit for the worst case: every patch at the highest level the variant allows. Whether a
      // patch will be culled or left whole is only known on the GPU, so it cannot count here.
      std::uint32_t perPatch = (verticesPerPatch(highestLevel()) + 3) / 4 * 4;
      limit = std::max<std::uint32_t>(1, run / perPatch);
    }
    int budget = config.batchTriangleBudget;
    if (budget == 0) budget = context->info.softwareRenderer ? 32768 : 0;
    if (budget == 0) return limit;  // no batching beyond the driver's limit
    double level = config.level;
    double perPatch = config.pattern == TessellationPattern::Lattice ? 2 * level * level : 1.5 * level * level;
    if (lastTrianglesPerPatch > 0) perPatch = std::max(lastTrianglesPerPatch, 1.0);  // measured last draw
    auto byBudget = std::uint32_t(std::min(double(1u << 30), std::max(1.0, double(budget) / std::max(perPatch, 1.0))));
    return limit ? std::min(limit, byBudget) : byBudget;
  }

  Status drawIndexed(GLuint vao, std::uint32_t indexCount, int indexSize, const Mat4& model);
  gl::Buffer captureBuffer;

  struct Pending {
    bool queries = false, invocations = false, counters = false;
  } pending;

  // Reads the last draw's query results and patch counters into `stats`. With wait false (before
  // the next draw) results the GPU has not produced yet are dropped instead of waited for.
  void resolve(bool wait = true) {
    if (!pending.queries && !pending.invocations && !pending.counters) return;
    const gl::Functions& g = gl();
    if (!wait && pending.queries) {
      GLuint64 available = 0;
      g.GetQueryObjectui64v(primitivesQuery.id(), GL_QUERY_RESULT_AVAILABLE, &available);
      if (!available) {
        pending = Pending{};
        return;
      }
    }
    if (pending.queries) {
      GLuint64 value = 0;
      g.GetQueryObjectui64v(primitivesQuery.id(), GL_QUERY_RESULT, &value);
      stats.primitivesGenerated = value;
      g.GetQueryObjectui64v(timeQuery.id(), GL_QUERY_RESULT, &value);
      stats.gpuMilliseconds = double(value) * 1e-6;
    }
    if (pending.invocations) {
      GLuint64 value = 0;
      g.GetQueryObjectui64v(invocationsQuery.id(), GL_QUERY_RESULT, &value);
      stats.evaluationInvocations = value;
      stats.invocationsMeasured = true;
    }
    if (pending.counters) {
      GLint previous = 0;
      g.GetIntegerv(GL_ATOMIC_COUNTER_BUFFER_BINDING, &previous);
      g.BindBuffer(GL_ATOMIC_COUNTER_BUFFER, counterBuffer.id());
      GLuint values[4] = {};
      if (g.MemoryBarrier) g.MemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT);
      g.GetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof values, values);
      g.BindBuffer(GL_ATOMIC_COUNTER_BUFFER, GLuint(previous));
      stats.patchesCulledBackFace = values[0];
      stats.patchesCulledFrustum = values[1];
      stats.patchesWhole = values[2];
      stats.patchesSubdivided = values[3];
      stats.patchCountsMeasured = true;
    }
    if (pending.queries && stats.patches > 0 && config.mode == ShadingMode::Subdivision) {
      // Triangles per patch for sizing the next draws. With the patch counters, per *subdivided*
      // patch: subdivided patches cluster in the index buffer (a highlight, a band of slivers), so a
      // draw may hold nothing else, and an average over culled and whole patches would let such a
      // draw grow far past the budget (measured, fdphong-render, a 3 x 512 sliver lathe at 128x128,
      // 535 of 2048 patches subdivided: 12.9 s -> 4.6 s a frame at level 64, 725 -> 289 ms at 16;
      // llvmpipe's cost per draw is superlinear in what it generates).
      if (pending.counters && stats.patchesSubdivided > 0)
        lastTrianglesPerPatch =
            double(stats.primitivesGenerated - std::min<std::uint64_t>(stats.patchesWhole, stats.primitivesGenerated)) /
            double(stats.patchesSubdivided);
      else if (pending.counters)
        lastTrianglesPerPatch = 1;  // every patch culled or whole
      else
        lastTrianglesPerPatch = double(stats.primitivesGenerated) / double(stats.patches);
    }
    pending = Pending{};
  }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<Renderer> Renderer::create(const Context& context, const Config& config) {
  if (Status valid = config.validate(context.info()); !valid) return Error{valid.error()};
  auto impl = std::make_unique<Impl>();
  impl->context = &context.impl();
  impl->config = config;
  impl->sources = gl::ShaderSources(config.shaderDirectory);
  const gl::Functions& gl = context.impl().gl;
  impl->frameBuffer = gl::Buffer::create(gl);
  impl->counterBuffer = gl::Buffer::create(gl);
  impl->primitivesQuery = gl::Query::create(gl);
  impl->invocationsQuery = gl::Query::create(gl);
  impl->timeQuery = gl::Query::create(gl);
  Result<GLuint> program = impl->program();
  if (!program) return Error{program.error()};
  return Renderer(std::move(impl));
}

Status Renderer::setConfig(const Config& config) {
  if (Status valid = config.validate(impl_->context->info); !valid) return valid;
  bool newSources = config.shaderDirectory != impl_->config.shaderDirectory;
  const Config& o = impl_->config;
  // The measured triangles per patch (batch sizing) stays valid unless the levels can change.
  bool sameLevels = o.mode == config.mode && o.level == config.level && o.adaptive == config.adaptive &&
                    o.pattern == config.pattern && o.hTest == config.hTest && o.errorTarget == config.errorTarget &&
                    o.pixelsPerEdge == config.pixelsPerEdge && o.maxLevel == config.maxLevel &&
                    o.conventional == config.conventional;
  if (!sameLevels) impl_->lastTrianglesPerPatch = 0;
  impl_->config = config;
  if (newSources) {
    impl_->sources = gl::ShaderSources(config.shaderDirectory);
    impl_->programs.clear();
    impl_->failedPrograms.clear();
  }
  Result<GLuint> program = impl_->program();
  if (!program) return Error{program.error()};
  return Status::success();
}

const Config& Renderer::config() const { return impl_->config; }

Status Renderer::reloadShaders() {
  impl_->programs.clear();
  impl_->failedPrograms.clear();
  Result<GLuint> program = impl_->program();
  if (!program) return Error{program.error()};
  return Status::success();
}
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
  return Status::success();
}

void Renderer::setCamera(const Camera& camera) { impl_->camera = camera; }

Status Renderer::draw(const Mesh& mesh, const Mat4& model) {
  return impl_->drawIndexed(mesh.vertexArray(), mesh.indexCount(), 4, model);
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
    GLint previous = 0, elements = 0, bytes = 0;
    g.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &previous);
    g.BindVertexArray(vertexArray);
    g.GetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &elements);
    if (elements) g.GetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &bytes);
    g.BindVertexArray(GLuint(previous));
    if (!elements) return Error{"vertex array " + std::to_string(vertexArray) + " has no element buffer"};
    if (std::uint64_t(indexCount) * std::uint64_t(indexSize) > std::uint64_t(bytes))
      return Error{"vertex array " + std::to_string(vertexArray) + ": index count " + std::to_string(indexCount) + " x " +
                   std::to_string(indexSize) + " bytes runs past its element buffer (" + std::to_string(bytes) + " bytes)"};
  }
  return impl_->drawIndexed(vertexArray, indexCount, indexSize, model);
}

Status Renderer::Impl::drawIndexed(GLuint vao, std::uint32_t indexCount, int indexSize, const Mat4& model) {
  const gl::Functions& g = gl();
  resolve(false);  // the previous draw's results if they are in, before its queries are reused
  stats = Stats{};
  if (indexCount == 0) return Status::success();
  Result<GLuint> prog = program();
  if (!prog) return Error{prog.error()};

  gl::StateGuard guard(g, config.uniformBinding, config.atomicCounterBinding, config.textureUnit);
  while (g.GetError() != GL_NO_ERROR) {
  }

  shading::FrameBlock frame;
  fillFrame(frame, model);
  g.BindBuffer(GL_UNIFORM_BUFFER, frameBuffer.id());
  g.BufferData(GL_UNIFORM_BUFFER, sizeof frame, &frame, GL_STREAM_DRAW);
  g.BindBufferBase(GL_UNIFORM_BUFFER, config.uniformBinding, frameBuffer.id());

  bool counters = statsCounters();
  if (counters) {
    const GLuint zero[4] = {0, 0, 0, 0};
    g.BindBuffer(GL_ATOMIC_COUNTER_BUFFER, counterBuffer.id());
    g.BufferData(GL_ATOMIC_COUNTER_BUFFER, sizeof zero, zero, GL_STREAM_READ);
    g.BindBufferBase(GL_ATOMIC_COUNTER_BUFFER, config.atomicCounterBinding, counterBuffer.id());
  }

  g.UseProgram(*prog);
  g.BindVertexArray(vao);
  g.Enable(GL_DEPTH_TEST);
  g.DepthFunc(GL_LESS);
  g.DepthMask(GL_TRUE);
  g.Disable(GL_BLEND);
  g.PolygonMode(GL_FRONT_AND_BACK, config.wireframe ? GL_LINE : GL_FILL);
  // Phong, Gouraud and the conventional TES cull in the rasteriser, per triangle; the paper's
  // subdivision culls once per patch in the control stage, so the rasteriser test is off there.
  bool rasterCull = config.cullBackFaces && !material.twoSided &&
                    (config.mode != ShadingMode::Subdivision || config.conventional);
  rasterCull ? g.Enable(GL_CULL_FACE) : g.Disable(GL_CULL_FACE);
  if (material.baseColourTexture) {
    g.ActiveTexture(GL_TEXTURE0 + config.textureUnit);
    g.BindTexture(GL_TEXTURE_2D, material.baseColourTexture);
  }

  bool queries = config.collectStats;
  bool invocations = queries && context->info.pipelineStatistics && config.mode == ShadingMode::Subdivision;
  if (queries) {
    g.BeginQuery(GL_PRIMITIVES_GENERATED, primitivesQuery.id());
    g.BeginQuery(GL_TIME_ELAPSED, timeQuery.id());
  }
  if (invocations) g.BeginQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB, invocationsQuery.id());

  GLenum type = indexSize == 4 ? GL_UNSIGNED_INT : indexSize == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE;
  stats.patches = indexCount / 3;
  if (capturing) g.BeginTransformFeedback(GL_TRIANGLES);
  if (config.mode != ShadingMode::Subdivision) {
    g.DrawElements(GL_TRIANGLES, GLsizei(indexCount), type, nullptr);
    stats.drawCalls = 1;
  } else {
    g.PatchParameteri(GL_PATCH_VERTICES, 3);
    std::uint32_t perBatch = patchesPerBatch();
    std::uint32_t patches = indexCount / 3;
    if (perBatch == 0) perBatch = patches;
    for (std::uint32_t first = 0; first < patches; first += perBatch) {
      std::uint32_t n = std::min(perBatch, patches - first);
      g.DrawElements(GL_PATCHES, GLsizei(n * 3), type,
                     reinterpret_cast<const void*>(std::uintptr_t(first) * 3 * std::uintptr_t(indexSize)));
      ++stats.drawCalls;
    }
  }

  if (capturing) g.EndTransformFeedback();
  if (invocations) g.EndQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB);
  if (queries) {
    g.EndQuery(GL_TIME_ELAPSED);
    g.EndQuery(GL_PRIMITIVES_GENERATED);
  }
  if (!counters && config.mode == ShadingMode::Subdivision) {
    stats.patchesSubdivided = stats.patches;  // no per-patch filtering in this variant
    stats.patchCountsMeasured = config.conventional;
  }
  // The results are read when asked for (stats()) or before the next draw, so a host that never
  // looks at them never waits for the GPU here.
  pending = {queries, invocations, counters};
  if (std::string errors = context->drainErrors(); !errors.empty())
    return Error{std::string("draw (") + modeName(config.mode) + ") raised " + errors};
  return Status::success();
}

Result<std::vector<Renderer::CapturedVertex>> Renderer::capture(const Mesh& mesh, const Mat4& model) {
  Impl& impl = *impl_;
  if (impl.config.mode != ShadingMode::Subdivision) return Error{"capture() needs the subdivision mode"};
  const gl::Functions& g = impl.gl();
  GLint previousFeedback = 0;
  g.GetIntegeri_v(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 0, &previousFeedback);
  GLboolean discard = g.IsEnabled(GL_RASTERIZER_DISCARD);
  g.Enable(GL_RASTERIZER_DISCARD);
  struct Restore {
    const gl::Functions& g;
    GLint feedback;
    GLboolean discard;
    Impl& impl;
    ~Restore() {
      g.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLuint(feedback));
      discard ? g.Enable(GL_RASTERIZER_DISCARD) : g.Disable(GL_RASTERIZER_DISCARD);
      impl.capturing = false;
    }
  } restore{g, previousFeedback, discard, impl};

  // Pass 1 counts the triangles (so the buffer is sized exactly), pass 2 captures them.
  bool collect = impl.config.collectStats;
  impl.config.collectStats = true;
  Status counted = impl.drawIndexed(mesh.vertexArray(), mesh.indexCount(), 4, model);
  impl.config.collectStats = collect;
  if (!counted) return Error{counted.error()};
  impl.resolve();
  std::uint64_t triangles = impl.stats.primitivesGenerated;
  std::vector<CapturedVertex> out(std::size_t(triangles) * 3);
  if (triangles == 0) return out;
  static_assert(sizeof(CapturedVertex) == 20 * sizeof(float), "captured vertex layout: vec4, 4 x vec3, float, ivec3");
  if (!impl.captureBuffer) impl.captureBuffer = gl::Buffer::create(g);
  g.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, impl.captureBuffer.id());
  g.BufferData(GL_TRANSFORM_FEEDBACK_BUFFER, GLsizeiptr(out.size() * sizeof(CapturedVertex)), nullptr, GL_STREAM_READ);
  g.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, impl.captureBuffer.id());
  impl.capturing = true;
  // drawIndexed binds the capture variant and brackets its draws with Begin/EndTransformFeedback.
  Status drawn = impl.drawIndexed(mesh.vertexArray(), mesh.indexCount(), 4, model);
  if (!drawn) return Error{drawn.error()};
  impl.resolve();
  if (impl.stats.primitivesGenerated != triangles)
    return Error{"capture: the two passes generated different triangle counts"};
  g.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, impl.captureBuffer.id());
  g.GetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(out.size() * sizeof(CapturedVertex)), out.data());
  if (std::string errors = impl.context->drainErrors(); !errors.empty()) return Error{"capture raised " + errors};
  return out;
}

}  // namespace fdphong
