// Writes the shader stages of every variant the renderer can build, so glslangValidator can check
// each one offline, with no GL context. Usage: fdphong_shader_variants OUTDIR
//
// The variants are not listed here: every request the renderer can make (each mode, each switch
// of its stages at both values, the specialised light-set shapes and material flags, the capture,
// statistics, cluster-tier and mixed-pass variants, on a GL 4.6 context and on a GL 4.1 one whose
// atomic counters are an extension) goes through shading::describeVariant, the description the
// program cache builds from, and each of its stages through gl::assembleStage, the text the driver
// gets. A stage is written once per distinct text that can matter: two requests whose assembled
// stage differs only in #defines the stage never reads (directly or through another define it
// reads) compile alike, so only the first is written. OUTDIR/variants.txt lists every request and
// the file that validates each of its stages.
#include "gl/program.hpp"
#include "shading/program_cache.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <unordered_map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace fdphong;

namespace {

const char* extension(GLenum stage) {
  switch (stage) {
    case GL_VERTEX_SHADER: return "vert";
    case GL_TESS_CONTROL_SHADER: return "tesc";
    case GL_TESS_EVALUATION_SHADER: return "tese";
    case GL_GEOMETRY_SHADER: return "geom";
    case GL_FRAGMENT_SHADER: return "frag";
    default: return nullptr;
  }
}

std::set<std::string> identifiers(const std::string& text) {
  std::set<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    if (std::isalpha(static_cast<unsigned char>(text[i])) || text[i] == '_') {
      std::size_t end = i;
      while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
      out.insert(text.substr(i, end - i));
      i = end;
    } else {
      ++i;
    }
  }
  return out;
}

std::string macroName(const std::string& define) {
  std::size_t end = 0;
  while (end < define.size() && (std::isalnum(static_cast<unsigned char>(define[end])) || define[end] == '_')) ++end;
  return define.substr(0, end);
}

// What of `description` can change the compiled `stage` (assembled as `text`): the version, the
// extensions, and the defines its body reads, with the defines those read, to a fixed point.
std::string relevantKey(const gl::ProgramDescription& description, const gl::StageSource& stage,
                        const std::string& text) {
  std::size_t body = 0;
  for (std::size_t line = 0; line < 1 + description.extensions.size() + description.defines.size(); ++line)
    body = text.find('\n', body) + 1;
  std::set<std::string> read = identifiers(text.substr(body));
  std::set<std::string> kept;
  for (bool grew = true; grew;) {
    grew = false;
    for (const std::string& d : description.defines)
      if (!kept.count(d) && read.count(macroName(d))) {
        kept.insert(d);
        for (const std::string& id : identifiers(d)) read.insert(id);
        grew = true;
      }
  }
  std::string key = stage.path + "|" + std::to_string(description.glslVersion);
  for (const std::string& e : description.extensions) key += "|+" + e;
  for (const std::string& d : kept) key += "|" + d;
  return key;
}

std::string fileStem(const std::string& name, std::size_t number) {
  std::string stem = std::to_string(number) + "-";
  for (char c : name) stem += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return stem;
}

// Light sets of every shape the specialisation emits: none, one point light, one of each type and
// attenuation, and the most a frame takes.
std::vector<std::vector<Light>> lightSets() {
  std::vector<Light> shapes(5);
  shapes[0].type = LightType::Directional;
  shapes[2].linearAttenuation = 0.1f;
  shapes[3].type = shapes[4].type = LightType::Spot;
  shapes[4].quadraticAttenuation = 0.1f;
  std::vector<Light> most;
  for (int i = 0; i < kMaxLights; ++i) most.push_back(shapes[std::size_t(i % 5)]);
  return {{}, {shapes[1]}, shapes, most};
}

struct Request {
  std::string name;
  Config config;
  Material material;
  std::vector<Light> lights;
  bool capture = false, collectStats = false, clusters = false, perPixelPass = false;
};

// Every request of the renderer, through `emit`. The switches of one mode are taken in every
// combination; the specialisation (light-set shape, reflection, two-sided, texture, sRGB) in every
// combination with each mode's default switches, and with its switches' extremes.
void everyRequest(const std::function<void(const Request&)>& emit) {
  const std::vector<std::vector<Light>> sets = lightSets();
  auto specialised = [&](Request r) {
    r.config.specialise = false;
    emit(r);
    r.config.specialise = true;
    for (std::size_t s = 0; s < sets.size(); ++s)
      for (int flags = 0; flags < 2; ++flags) {
        Request v = r;
        v.name += "-lights" + std::to_string(sets[s].size()) + (flags ? "-flags" : "");
        v.lights = sets[s];
        v.config.reflection = flags ? ReflectionModel::BlinnPhong : ReflectionModel::Phong;
        v.config.srgbOutput = flags != 0;
        v.material.twoSided = flags != 0;
        v.material.baseColourTexture = flags ? 1u : 0u;
        emit(v);
      }
  };
  // Per-pixel and per-vertex modes: culling, clipping and statistics (their counters) at both values.
  const std::pair<const char*, ShadingMode> simple[] = {{"phong", ShadingMode::Phong},
                                                        {"gouraud", ShadingMode::Gouraud},
                                                        {"mixed", ShadingMode::Mixed},
                                                        {"quadratic", ShadingMode::Quadratic}};
  for (const auto& [name, mode] : simple)
    for (int bits = 0; bits < 16; ++bits) {
      if (mode != ShadingMode::Mixed && (bits & 8)) continue;  // the per-pixel pass is mixed mode's
      Request r;
      r.name = std::string(name) + "-" + std::to_string(bits);
      r.config.mode = mode;
      r.config.cullBackFaces = bits & 1;
      r.config.clip = bits & 2;
      r.collectStats = bits & 4;
      r.perPixelPass = bits & 8;
      if (bits == 0 || bits == 7 || bits == 15)
        specialised(r);
      else
        emit(r);
    }
  // Test builds (Config::extraDefines): the parity offset of the crack tests and the NaN marker.
  Request marked;
  marked.name = "phong-marked";
  marked.config.mode = ShadingMode::Phong;
  marked.config.extraDefines = {"FDPHONG_MARK_NONFINITE"};
  emit(marked);
  // The conventional baseline: its own stages, with capture and the test build.
  for (int bits = 0; bits < 8; ++bits) {
    Request r;
    r.name = "conventional-" + std::to_string(bits);
    r.config.conventional = true;
    r.capture = bits & 1;
    r.collectStats = bits & 2;
    if (bits & 4) r.config.extraDefines = {"FDPHONG_PARITY_OFFSET 3", "FDPHONG_MARK_NONFINITE"};
    if (bits == 0)
      specialised(r);
    else
      emit(r);
  }
  // The paper's subdivision: every combination of its switches.
  for (int bits = 0; bits < 1024; ++bits) {
    const bool lattice = bits & 1, adaptive = bits & 128;
    if (lattice && adaptive) continue;  // refused by Config
    Request r;
    r.name = "subdivision-" + std::to_string(bits);
    r.config.pattern = lattice ? TessellationPattern::Lattice : TessellationPattern::Native;
    r.config.recovery = bits & 2;
    r.config.dualSpace = bits & 4;
    r.config.cullBackFaces = bits & 8;
    r.config.clip = bits & 16;
    r.collectStats = bits & 32;
    r.config.hTest = bits & 64;
    r.config.adaptive = adaptive;
    r.clusters = bits & 256;
    r.capture = bits & 512;
    r.config.level = 4;
    if (bits == 0 || bits == (1024 - 1 - 128))
      specialised(r);
    else
      emit(r);
  }
  // Bindings and attribute locations a host moved (they change the program, and its key).
  for (ShadingMode mode : {ShadingMode::Phong, ShadingMode::Subdivision, ShadingMode::Mixed}) {
    Request r;
    r.name = std::string("moved-") + modeName(mode);
    r.config.mode = mode;
    r.config.locations = {5, 6, 7, 4};
    r.config.uniformBinding = 3;
    r.config.textureUnit = 2;
    r.collectStats = true;
    emit(r);
  }
  // Config::lightPerPixel: the Gouraud path as Phong's, the tessellating paths into phong.frag.
  for (ShadingMode mode : {ShadingMode::Mixed, ShadingMode::Quadratic}) {  // mixed: its per-pixel pass alone
    Request r;
    r.name = std::string("lit-per-pixel-") + modeName(mode);
    r.config.lightPerPixel = true;
    r.config.mode = mode;
    r.perPixelPass = mode == ShadingMode::Mixed;
    emit(r);
  }
  for (int bits = 0; bits < 8; ++bits) {
    Request r;
    r.name = "lit-per-pixel-" + std::to_string(bits);
    r.config.lightPerPixel = true;
    r.config.mode = bits == 0 ? ShadingMode::Gouraud : ShadingMode::Subdivision;
    r.config.conventional = bits == 1;
    r.config.adaptive = bits & 2;
    r.config.pattern = bits == 4 ? TessellationPattern::Lattice : TessellationPattern::Native;
    r.clusters = bits & 1;
    r.collectStats = true;
    if (bits == 2)
      specialised(r);
    else
      emit(r);
  }
  Request testBuild;
  testBuild.name = "subdivision-test-build";
  testBuild.capture = true;
  testBuild.config.extraDefines = {"FDPHONG_PARITY_OFFSET 3", "FDPHONG_MARK_NONFINITE"};
  emit(testBuild);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 2;
  }
  const std::string out = argv[1];
  std::filesystem::create_directories(out);
  gl::ShaderSources sources;
  // A GL 4.6 context, and a GL 4.1 one with ARB_shader_atomic_counters (the #extension path).
  ContextInfo modern, older;
  modern.majorVersion = 4;
  modern.minorVersion = 6;
  modern.atomicCounters = true;
  older = modern;
  older.minorVersion = 1;
  std::map<std::string, std::string> written;  // relevant key -> file
  // The program cache finds programs by the packed key: two requests with one key must have one
  // description (else the cache would hand one of them the other's program).
  std::unordered_map<shading::VariantKey, std::string, shading::VariantKeyHash> byKey[2];
  std::ostringstream manifest;
  std::size_t requests = 0;
  bool failed = false;
  everyRequest([&](const Request& request) {
    for (const ContextInfo* info : {&modern, &older}) {
      if (failed) return;
      if (info == &older && !request.collectStats) continue;  // the context changes only the counters' path
      shading::VariantRequest v{request.config, request.material, request.lights};
      v.capture = request.capture;
      v.collectStats = request.collectStats;
      v.clusters = request.clusters;
      v.perPixelPass = request.perPixelPass;
      const gl::ProgramDescription d = shading::describeVariant(v, *info);
      const std::string name = request.name + (info == &older ? "-gl41" : "");
      const GLuint binding = request.config.uniformBinding, unit = request.config.textureUnit;
      auto [known, newKey] = byKey[info == &older].emplace(shading::variantKey(v, binding, unit),
                                                           shading::ProgramCache::keyOf(d, binding, unit));
      if (!newKey && known->second != shading::ProgramCache::keyOf(d, binding, unit)) {
        std::fprintf(stderr, "%s: its packed variant key is another request's, whose description differs:\n%s\n%s\n",
                     name.c_str(), known->second.c_str(), shading::ProgramCache::keyOf(d, binding, unit).c_str());
        failed = true;
        return;
      }
      manifest << name << " (" << d.name << "):";
      ++requests;
      for (const gl::StageSource& stage : d.stages) {
        const char* ext = extension(stage.stage);
        auto assembled = gl::assembleStage(sources, d, stage);
        if (!ext || !assembled) {
          std::fprintf(stderr, "%s: %s\n", name.c_str(),
                       assembled ? ("stage of unknown type in " + stage.path).c_str() : assembled.error().c_str());
          failed = true;
          return;
        }
        const std::string key = relevantKey(d, stage, assembled->text);
        auto [at, fresh] = written.emplace(key, fileStem(name, written.size()) + "." + ext);
        if (fresh) std::ofstream(out + "/" + at->second) << assembled->text;
        manifest << " " << at->second;
      }
      manifest << "\n";
    }
  });
  if (failed) return 1;
  std::ofstream(out + "/variants.txt") << manifest.str();
  std::printf("%zu stage files for %zu variant requests written to %s\n", written.size(), requests, out.c_str());
  return 0;
}
