// Which program a draw runs, and the programs built so far. describeVariant() turns what is fixed
// for a draw (the configuration, the material's flags, the shape of the light set, a capture) into
// the stage files and #defines of one variant; ProgramCache builds each variant once and keeps it
// under a key made of everything that went into it.
//
// Specialisation (Config::specialise): the light count, each light's type and attenuation, the
// reflection model, two-sidedness, texture and sRGB output become constants of the program. Only
// the shape of the light set selects a variant; positions, directions, colours and the material's
// colours stay in the uniform block, so moving or recolouring lights never compiles anything.
#pragma once

#include "gl/program.hpp"

#include <fdphong/renderer.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace fdphong::shading {

/// What one draw asks of the program.
struct VariantRequest {
  const Config& config;
  const Material& material;  ///< two-sided (no culling in the control stage), texture
  const std::vector<Light>& lights;  ///< their shapes, in the packing order (frame_block.hpp)
  bool capture = false;  ///< the transform-feedback variant of Renderer::capture
  bool collectStats = false;
  bool clusters = false;  ///< subdivision: the cluster tier's patch variant (plain flags)
  bool perPixelPass = false;  ///< mixed mode: the per-pixel pass (else the per-vertex one)
  bool creases = false;  ///< subdivision: the mesh's crease attributes (creases.hpp)
};

/// The specialisation #defines of a draw: FDPHONG_FLAGS, FDPHONG_LIGHT_COUNT, FDPHONG_LIGHT_SET(X).
std::vector<std::string> specialisationDefines(const Config& config, const Material& material,
                                               const std::vector<Light>& lights);

/// Whether the variant counts its patch decisions in atomic counters.
bool usesPatchCounters(const VariantRequest& request, const ContextInfo& info);
/// Whether the variant counts mixed mode's per-pixel and per-vertex triangles in atomic counters.
bool usesTriangleCounters(const VariantRequest& request, const ContextInfo& info);

gl::ProgramDescription describeVariant(const VariantRequest& request, const ContextInfo& info);

/// Everything of a request (and the bindings) that describeVariant reads, packed into a few words:
/// the cache finds a program by it without building the description's strings. Fields a variant
/// does not read are left out where that is cheap to know (the light-set shape and the material's
/// flags unless specialised), so requests that differ only in them share a key.
struct VariantKey {
  std::array<std::uint64_t, 3> packed{};
  std::vector<std::string> extraDefines;  ///< Config::extraDefines (test builds; normally empty)
  bool operator==(const VariantKey& o) const { return packed == o.packed && extraDefines == o.extraDefines; }
};
VariantKey variantKey(const VariantRequest& request, GLuint uniformBinding, GLuint textureUnit);
struct VariantKeyHash {
  std::size_t operator()(const VariantKey& k) const;
};

class ProgramCache {
 public:
  ProgramCache() = default;
  ProgramCache(const Context::Impl& context, const std::string& shaderDirectory);

  /// The program of `description`, built on first use with FdphongFrame at `uniformBinding` and
  /// the base-colour sampler on `textureUnit`. A build that failed is not retried (its error is
  /// returned again, logged once) until clear().
  Result<GLuint> get(const gl::ProgramDescription& description, GLuint uniformBinding, GLuint textureUnit);
  /// The program of `request`: found by its packed key (variantKey), described and built on a miss.
  Result<GLuint> get(const VariantRequest& request, const ContextInfo& info, GLuint uniformBinding, GLuint textureUnit);
  void clear();
  std::size_t size() const { return programs_.size(); }
  /// Programs built so far and the wall time their compile and link took (ms), over the cache's life.
  std::uint64_t built() const { return built_; }
  double buildMilliseconds() const { return buildMs_; }
  /// Most programs kept; the least recently used goes first.
  static constexpr std::size_t kCapacity = 64;
  /// The cache's key of a description: every field of it, and the bindings.
  static std::string keyOf(const gl::ProgramDescription& description, GLuint uniformBinding, GLuint textureUnit);
  /// New sources (another shader directory): clears.
  void setShaderDirectory(const std::string& directory);

 private:
  Result<gl::Program> build(const gl::ProgramDescription& description, GLuint uniformBinding, GLuint textureUnit);

  const Context::Impl* context_ = nullptr;
  gl::ShaderSources sources_;
  struct Entry {
    gl::Program program;
    std::uint64_t lastUse = 0;
  };
  std::map<std::string, Entry> programs_;
  /// Packed keys of requests seen, to their program; cleared whenever a program goes.
  std::unordered_map<VariantKey, std::map<std::string, Entry>::iterator, VariantKeyHash> byRequest_;
  std::map<std::string, std::string> failed_;
  std::uint64_t uses_ = 0, built_ = 0;
  double buildMs_ = 0;
};

}  // namespace fdphong::shading
