// The value types of the renderer's interface: names and parsing of the modes and patterns,
// Config::validate and Stats accumulation. No GL here.
#include <fdphong/renderer.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

namespace fdphong {

namespace {

template <typename E>
struct Named {
  E value;
  const char* name;
};
// One table per enum: the names the CLIs and logs use, and what parse accepts.
constexpr Named<ShadingMode> kModes[] = {{ShadingMode::Phong, "phong"},         {ShadingMode::Gouraud, "gouraud"},
                                         {ShadingMode::Subdivision, "subdiv"},  {ShadingMode::Mixed, "mixed"},
                                         {ShadingMode::Quadratic, "quadratic"}, {ShadingMode::Auto, "auto"}};
constexpr Named<TessellationPattern> kPatterns[] = {{TessellationPattern::Native, "native"},
                                                    {TessellationPattern::Lattice, "lattice"}};

template <typename E, std::size_t N>
const char* nameIn(const Named<E> (&table)[N], E value) {
  for (const Named<E>& n : table)
    if (n.value == value) return n.name;
  return "unknown";
}

template <typename E, std::size_t N>
Result<E> parseIn(const Named<E> (&table)[N], const std::string& name, const char* what, const char* choices) {
  for (const Named<E>& n : table)
    if (name == n.name) return n.value;
  return Error{std::string(what) + " \"" + name + "\": expected " + choices};
}

}  // namespace

const char* modeName(ShadingMode mode) { return nameIn(kModes, mode); }
const char* patternName(TessellationPattern p) { return nameIn(kPatterns, p); }
Result<ShadingMode> parseMode(const std::string& name) {
  return parseIn(kModes, name, "mode", "phong, gouraud, subdiv, mixed, quadratic or auto");
}
Result<TessellationPattern> parsePattern(const std::string& name) {
  return parseIn(kPatterns, name, "pattern", "native or lattice");
}

int maxTessellationLevel(const ContextInfo& info) {
  // GL 4.0 guarantees GL_MAX_TESS_GEN_LEVEL >= 64: the bound for a ContextInfo not read from a context.
  return info.maxTessGenLevel > 0 ? info.maxTessGenLevel : 64;
}

Status Config::validate(const ContextInfo& info) const {
  int maxTess = maxTessellationLevel(info);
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
  const auto positive = [](double v) { return v > 0.0 && v < 1e6; };
  if (!positive(costs.patchUs) || !positive(costs.generatedTriangleUs) || !positive(costs.pixelLightUs) ||
      !positive(costs.patchDrawUs))
    return Error{"cost model: patch " + std::to_string(costs.patchUs) + " us, generated triangle " +
                 std::to_string(costs.generatedTriangleUs) + " us, pixel-light " + std::to_string(costs.pixelLightUs) +
                 " us, patch draw " + std::to_string(costs.patchDrawUs) + " us: each must be above 0 and below 1e6"};
  if ((adaptive || mode == ShadingMode::Auto) && pattern == TessellationPattern::Lattice)
    return Error{"the lattice pattern needs one level for all edges; adaptive levels need the native pattern"};
  if (batchTriangleBudget < 0)
    return Error{"batch triangle budget " + std::to_string(batchTriangleBudget) + " is negative (0 = automatic)"};
  auto range = [](const char* what, std::uint32_t value, int limit) -> Status {
    if (limit > 0 && value >= std::uint32_t(limit))
      return Error{std::string(what) + " " + std::to_string(value) + " is out of range (0.." +
                   std::to_string(limit - 1) + ")"};
    return Status::success();
  };
  if (uniformBinding > 1000) return Error{"uniform binding " + std::to_string(uniformBinding) + " is implausible"};
  if (Status s = range("uniform binding", uniformBinding, info.maxUniformBufferBindings); !s) return s;
  if (Status s = range("atomic counter binding", atomicCounterBinding, info.maxAtomicCounterBufferBindings); !s)
    return s;
  if (Status s = range("texture unit", textureUnit, info.maxCombinedTextureImageUnits); !s) return s;
  if (Status s = range("position location", locations.position, info.maxVertexAttribs); !s) return s;
  if (Status s = range("normal location", locations.normal, info.maxVertexAttribs); !s) return s;
  if (Status s = range("texture coordinate location", locations.texCoord, info.maxVertexAttribs); !s) return s;
  if (Status s = range("plain-flag location", locations.plain, info.maxVertexAttribs); !s) return s;
  if (Status s = range("crease location", locations.creaseA, info.maxVertexAttribs); !s) return s;
  if (Status s = range("second crease location", locations.creaseB, info.maxVertexAttribs); !s) return s;
  if (Status s = range("crease key location", locations.creaseKey, info.maxVertexAttribs); !s) return s;
  const std::pair<const char*, std::uint32_t> named[] = {
      {"position", locations.position}, {"normal", locations.normal},  {"texture coordinate", locations.texCoord},
      {"plain-flag", locations.plain},  {"crease", locations.creaseA}, {"second crease", locations.creaseB},
      {"crease key", locations.creaseKey}};
  constexpr std::size_t kNamed = sizeof named / sizeof named[0];
  for (std::size_t a = 0; a < kNamed; ++a)
    for (std::size_t b = a + 1; b < kNamed; ++b)
      if (named[a].second == named[b].second)
        return Error{std::string(named[a].first) + " and " + named[b].first + " locations are both " +
                     std::to_string(named[a].second) + " (each attribute needs its own)"};
  return Status::success();
}

Stats& Stats::operator+=(const Stats& s) {
  using Count = std::uint64_t Stats::*;
  static constexpr Count kCounts[] = {
      &Stats::patches,           &Stats::patchesCulledBackFace, &Stats::patchesCulledFrustum,  &Stats::patchesWhole,
      &Stats::patchesSubdivided, &Stats::primitivesGenerated,   &Stats::evaluationInvocations, &Stats::drawCalls,
      &Stats::drawRanges,
      &Stats::programsBuilt,     &Stats::clustersCulled,        &Stats::clustersPlain,         &Stats::clustersPatch,
      &Stats::trianglesPerPixel, &Stats::trianglesPerVertex,    &Stats::clustersGouraud,       &Stats::clustersPhong,
      &Stats::clustersSubdiv};
  for (Count c : kCounts) this->*c += s.*c;
  programBuildMilliseconds += s.programBuildMilliseconds;
  patchCountsMeasured = s.patchCountsMeasured;
  invocationsMeasured = s.invocationsMeasured;
  gpuMilliseconds = s.gpuMilliseconds >= 0 && gpuMilliseconds >= 0 ? gpuMilliseconds + s.gpuMilliseconds : -1;
  return *this;
}

}  // namespace fdphong
