#include "shading/program_cache.hpp"

#include "gl/state_guard.hpp"
#include "shading/draw_path.hpp"
#include "shading/frame_block.hpp"
#include "shading/shader_interface.hpp"

#include <chrono>

namespace fdphong::shading {
namespace {

using Stages = std::vector<gl::StageSource>;

Stages stagesOf(DrawPath path) {
  switch (path) {
    case DrawPath::Phong: return {{GL_VERTEX_SHADER, "phong.vert"}, {GL_FRAGMENT_SHADER, "phong.frag"}};
    case DrawPath::Gouraud: return {{GL_VERTEX_SHADER, "gouraud.vert"}, {GL_FRAGMENT_SHADER, "colour.frag"}};
    case DrawPath::Mixed:
      return {{GL_VERTEX_SHADER, "mixed.vert"}, {GL_GEOMETRY_SHADER, "mixed.geom"}, {GL_FRAGMENT_SHADER, "mixed.frag"}};
    case DrawPath::Quadratic:
      return {{GL_VERTEX_SHADER, "quadratic.vert"},
              {GL_GEOMETRY_SHADER, "quadratic.geom"},
              {GL_FRAGMENT_SHADER, "quadratic.frag"}};
    case DrawPath::Subdivision: break;
    case DrawPath::Conventional:  // stages of its own: no forward differences, no filtering
      return {{GL_VERTEX_SHADER, "conventional.vert"},
              {GL_TESS_CONTROL_SHADER, "conventional.tesc"},
              {GL_TESS_EVALUATION_SHADER, "conventional.tese"},
              {GL_FRAGMENT_SHADER, "colour.frag"}};
  }
  return {{GL_VERTEX_SHADER, "subdivision.vert"},
          {GL_TESS_CONTROL_SHADER, "subdivision.tesc"},
          {GL_TESS_EVALUATION_SHADER, "subdivision.tese"},
          {GL_FRAGMENT_SHADER, "colour.frag"}};
}

// The paper's schemes and filters of a subdivision variant, each one #define.
void addSubdivisionDefines(gl::ProgramDescription& d, const VariantRequest& r, const ContextInfo& info) {
  const Config& c = r.config;
  d.name = std::string("subdivision (") + patternName(c.pattern) + (c.recovery ? ", recovery" : "") +
           (c.dualSpace ? ", dual space" : "") + ")";
  if (c.pattern == TessellationPattern::Lattice) d.defines.push_back("FDPHONG_PATTERN_LATTICE");
  if (c.recovery) d.defines.push_back("FDPHONG_RECOVERY");
  if (c.dualSpace) d.defines.push_back("FDPHONG_DUAL_SPACE");
  if (c.cullBackFaces && !r.material.twoSided) d.defines.push_back("FDPHONG_CULL");
  if (c.clip) d.defines.push_back("FDPHONG_CLIP");
  // The lattice takes one level for every edge of every patch: an H-test that left some patches
  // (or edges) at level 1 would open T-junctions against their neighbours. At uniform level 1
  // every edge is at level 1 anyway: the H-test could change nothing and would only cost its
  // light loops (their cost per patch: docs/benchmarks.md, "Forward-difference TES at least as fast").
  if (c.hTest && c.pattern == TessellationPattern::Native && (c.adaptive || c.level > 1))
    d.defines.push_back("FDPHONG_HTEST");
  if (c.adaptive) d.defines.push_back("FDPHONG_ADAPTIVE");
  if (usesPatchCounters(r, info)) {
    d.defines.push_back("FDPHONG_STATS");
    d.defines.push_back("FDPHONG_ATOMIC_COUNTER_BINDING " + std::to_string(c.atomicCounterBinding));
    d.glslVersion = 420;
    if (info.majorVersion * 10 + info.minorVersion < 42) d.extensions.push_back("GL_ARB_shader_atomic_counters");
  }
}

// Config::tintByPath's colour for the program drawing `mode` (GLSL).
const char* pathTint(ShadingMode mode) {
  switch (mode) {
    case ShadingMode::Phong: return "vec3(0.15, 0.35, 1.0)";
    case ShadingMode::Gouraud: return "vec3(0.1, 0.85, 0.2)";
    case ShadingMode::Mixed: return "vec3(0.7, 0.2, 0.9)";
    case ShadingMode::Quadratic: return "vec3(0.95, 0.85, 0.1)";
    case ShadingMode::Subdivision:
    case ShadingMode::Auto: break;
  }
  return "vec3(1.0, 0.2, 0.1)";
}

}  // namespace

std::vector<std::string> specialisationDefines(const Config& config, const Material& material,
                                               const std::vector<Light>& lights) {
  std::vector<std::size_t> order = packingOrder(lights);
  std::string set = "FDPHONG_LIGHT_SET(X)";
  for (std::size_t i = 0; i < order.size(); ++i) {
    LightShape shape = lightShape(lights[order[i]]);
    set += " X(" + std::to_string(i) + ", " + std::to_string(int(shape.code)) + ", " +
           (shape.attenuates ? "true" : "false") + ")";
  }
  return {"FDPHONG_FLAGS " + std::to_string(frameFlags(config, material)),
          "FDPHONG_LIGHT_COUNT " + std::to_string(order.size()), set};
}

bool usesPatchCounters(const VariantRequest& r, const ContextInfo& info) {
  return r.collectStats && info.atomicCounters && pathOf(r.config) == DrawPath::Subdivision;
}

bool usesTriangleCounters(const VariantRequest& r, const ContextInfo& info) {
  return r.collectStats && info.atomicCounters && pathOf(r.config) == DrawPath::Mixed;
}

gl::ProgramDescription describeVariant(const VariantRequest& r, const ContextInfo& info) {
  const Config& c = r.config;
  gl::ProgramDescription d;
  d.attributeLocations = {{"fdphongPosition", c.locations.position},
                          {"fdphongNormal", c.locations.normal},
                          {"fdphongTexCoord", c.locations.texCoord},
                          {"fdphongPlain", c.locations.plain},
                          {"fdphongCreaseA", c.locations.creaseA},
                          {"fdphongCreaseB", c.locations.creaseB},
                          {"fdphongCreaseKey", c.locations.creaseKey}};
  d.defines = interfaceDefines();
  if (c.specialise) {
    std::vector<std::string> special = specialisationDefines(c, r.material, r.lights);
    d.defines.insert(d.defines.end(), special.begin(), special.end());
  }
  d.defines.insert(d.defines.end(), c.extraDefines.begin(), c.extraDefines.end());
  if (c.tintByPath) d.defines.push_back(std::string("FDPHONG_TINT ") + pathTint(c.mode));
  const DrawPath path = pathOf(c);
  // Config::lightPerPixel: the Gouraud path becomes Phong's (the same base triangles), and a
  // tessellating path emits eye position and normal for phong.frag instead of a lit colour.
  // Mixed mode's per-pixel pass takes every triangle; quadratic's geometry stage hands phong.frag
  // the corners.
  const bool perPixel = c.lightPerPixel && !r.capture && path != DrawPath::Phong;
  d.stages = stagesOf(perPixel && path == DrawPath::Gouraud ? DrawPath::Phong : path);
  d.name = modeName(c.mode);
  if (perPixel && path != DrawPath::Gouraud) {
    if (path != DrawPath::Mixed) d.stages.back() = {GL_FRAGMENT_SHADER, "phong.frag"};
    d.defines.push_back("FDPHONG_LIGHT_PER_PIXEL");
  }
  if (perPixel) d.name += " (lit per pixel)";
  if (path == DrawPath::Mixed || path == DrawPath::Quadratic) {
    // Their geometry stage drops back-facing and off-screen triangles as the control stage drops
    // patches (before mixed mode's highlight test and quadratic mode's three midpoint lightings).
    if (c.cullBackFaces && !r.material.twoSided) d.defines.push_back("FDPHONG_CULL");
    if (c.clip) d.defines.push_back("FDPHONG_CLIP");
    if (path == DrawPath::Mixed) {
      d.defines.push_back(std::string("FDPHONG_MIXED_PER_PIXEL ") + (r.perPixelPass ? "1" : "0"));
      d.name += r.perPixelPass ? " (per-pixel pass)" : " (per-vertex pass)";
    }
    if (usesTriangleCounters(r, info)) {
      d.defines.push_back("FDPHONG_MIXED_STATS");
      d.defines.push_back("FDPHONG_ATOMIC_COUNTER_BINDING " + std::to_string(c.atomicCounterBinding));
      d.glslVersion = 420;
      if (info.majorVersion * 10 + info.minorVersion < 42) d.extensions.push_back("GL_ARB_shader_atomic_counters");
    }
  }
  if (!tessellates(path)) return d;
  if (r.capture) {
    d.defines.push_back("FDPHONG_CAPTURE");
    d.feedbackVaryings = {"fdCaptureClip",  "fdCaptureEye",   "vDiffuse",          "vSpecular",
                          "fdCaptureOuter", "fdCaptureInner", "fdCaptureCornerIds"};
  }
  if (path == DrawPath::Conventional) {
    d.name = "subdivision (conventional)";
    return d;
  }
  addSubdivisionDefines(d, r, info);
  if (r.clusters) {
    d.defines.push_back("FDPHONG_CLUSTERS");
    d.name += " (clusters)";
  }
  if (r.creases) {
    d.defines.push_back("FDPHONG_CREASES");
    d.name += " (creases)";
  }
  return d;
}

VariantKey variantKey(const VariantRequest& r, GLuint uniformBinding, GLuint textureUnit) {
  const Config& c = r.config;
  VariantKey k;
  std::uint64_t bits = 0;
  int at = 0;
  const auto put = [&](std::uint64_t value, int width) {
    bits |= value << at;
    at += width;
  };
  put(std::uint64_t(c.mode), 3);
  put(std::uint64_t(c.pattern), 2);
  put(c.conventional, 1);
  put(c.recovery, 1);
  put(c.dualSpace, 1);
  put(c.cullBackFaces && !r.material.twoSided, 1);
  put(c.clip, 1);
  put(c.hTest, 1);
  put(c.adaptive, 1);
  put(c.level > 1, 1);  // (the H-test's define at uniform level 1)
  put(c.tintByPath, 1);
  put(c.specialise, 1);
  put(r.capture, 1);
  put(r.collectStats, 1);
  put(r.clusters, 1);
  put(r.perPixelPass, 1);
  put(c.specialise ? std::uint64_t(frameFlags(c, r.material)) : 0, 4);
  put(c.atomicCounterBinding & 0xffffu, 16);
  put(r.creases, 1);
  put(c.locations.creaseA & 0xffu, 8);
  put(c.locations.creaseB & 0xffu, 8);
  put(c.locations.creaseKey & 0xffu, 8);  // 63 bits
  k.packed[0] = bits;
  k.packed[1] = std::uint64_t(c.locations.position & 0xffu) | std::uint64_t(c.locations.normal & 0xffu) << 8 |
                std::uint64_t(c.locations.texCoord & 0xffu) << 16 | std::uint64_t(c.locations.plain & 0xffu) << 24 |
                std::uint64_t(uniformBinding & 0xffffu) << 32 | std::uint64_t(textureUnit & 0xffffu) << 48;
  if (c.specialise) {  // the light-set shape: its count and 3 bits a light, in packing order
    const std::vector<std::size_t> order = packingOrder(r.lights);
    std::uint64_t lights = order.size();
    for (std::size_t i = 0; i < order.size(); ++i) {
      const LightShape shape = lightShape(r.lights[order[i]]);
      lights |= std::uint64_t(int(shape.code) | (shape.attenuates ? 4 : 0)) << (5 + 3 * i);
    }
    k.packed[2] = lights;  // 5 + 3 x 16 bits
  }
  k.packed[2] |= std::uint64_t(c.lightPerPixel) << 63;
  k.extraDefines = c.extraDefines;
  return k;
}
static_assert(kMaxLights <= 16, "the light-set shape packs 3 bits a light after a 5-bit count into 64 bits");

std::size_t VariantKeyHash::operator()(const VariantKey& k) const {
  std::size_t h = 0;
  const auto mix = [&](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
  for (std::uint64_t w : k.packed) mix(std::hash<std::uint64_t>{}(w));
  for (const std::string& s : k.extraDefines) mix(std::hash<std::string>{}(s));
  return h;
}

ProgramCache::ProgramCache(const Context::Impl& context, const std::string& shaderDirectory)
    : context_(&context), sources_(shaderDirectory) {}

void ProgramCache::clear() {
  byRequest_.clear();
  programs_.clear();
  failed_.clear();
}

void ProgramCache::setShaderDirectory(const std::string& directory) {
  sources_ = gl::ShaderSources(directory);
  clear();
}

std::string ProgramCache::keyOf(const gl::ProgramDescription& d, GLuint uniformBinding, GLuint textureUnit) {
  // Every field of the description goes in: whatever a description holds changes the program (a
  // key without the attribute locations once gave a setConfig that only moved them the program
  // linked with the old ones).
  std::string key = d.name + "|" + std::to_string(d.glslVersion);
  for (const gl::StageSource& s : d.stages) key += "|stage " + std::to_string(s.stage) + " " + s.path;
  for (const std::string& s : d.defines) key += "|" + s;
  for (const std::string& s : d.extensions) key += "|ext " + s;
  for (const auto& [name, location] : d.attributeLocations) key += "|at " + name + " " + std::to_string(location);
  for (const std::string& s : d.feedbackVaryings) key += "|out " + s;
  return key + "|ubo " + std::to_string(uniformBinding) + "|unit " + std::to_string(textureUnit);
}

Result<GLuint> ProgramCache::get(const VariantRequest& request, const ContextInfo& info, GLuint uniformBinding,
                                 GLuint textureUnit) {
  VariantKey key = variantKey(request, uniformBinding, textureUnit);
  if (auto found = byRequest_.find(key); found != byRequest_.end()) {
    found->second->second.lastUse = ++uses_;
    return found->second->second.program.id();
  }
  const gl::ProgramDescription d = describeVariant(request, info);
  Result<GLuint> program = get(d, uniformBinding, textureUnit);
  if (program) byRequest_.emplace(std::move(key), programs_.find(keyOf(d, uniformBinding, textureUnit)));
  return program;
}

Result<GLuint> ProgramCache::get(const gl::ProgramDescription& d, GLuint uniformBinding, GLuint textureUnit) {
  const std::string key = keyOf(d, uniformBinding, textureUnit);
  if (auto found = programs_.find(key); found != programs_.end()) {
    found->second.lastUse = ++uses_;
    return found->second.program.id();
  }
  if (auto failed = failed_.find(key); failed != failed_.end()) return Error{failed->second};
  auto start = std::chrono::steady_clock::now();
  Result<gl::Program> built = build(d, uniformBinding, textureUnit);
  buildMs_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ++built_;
  if (!built) {
    context_->log(LogLevel::Error, built.error());  // once: later draws return the same error quietly
    failed_.emplace(key, built.error());
    return Error{built.error()};
  }
  GLuint id = built->id();
  if (programs_.size() >= kCapacity) {
    auto oldest = programs_.begin();
    for (auto it = programs_.begin(); it != programs_.end(); ++it)
      if (it->second.lastUse < oldest->second.lastUse) oldest = it;
    byRequest_.clear();  // (its iterators into programs_ may name the one erased)
    programs_.erase(oldest);
  }
  programs_.emplace(key, Entry{std::move(built).value(), ++uses_});
  return id;
}

Result<gl::Program> ProgramCache::build(const gl::ProgramDescription& d, GLuint uniformBinding, GLuint textureUnit) {
  Result<gl::Program> built = gl::buildProgram(*context_, sources_, d);
  if (!built) return built;
  const gl::Functions& g = context_->gl;
  GLuint id = built->id();
  GLuint block = g.GetUniformBlockIndex(id, "FdphongFrame");
  if (block != GL_INVALID_INDEX) g.UniformBlockBinding(id, block, uniformBinding);
  GLint sampler = g.GetUniformLocation(id, "fdphongBaseColour");
  if (sampler >= 0) {
    auto kept = gl::keepProgram(g);
    g.UseProgram(id);
    g.Uniform1i(sampler, GLint(textureUnit));
  }
  return built;
}

}  // namespace fdphong::shading
