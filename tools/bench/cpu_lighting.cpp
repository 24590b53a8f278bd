#include "cpu_lighting.hpp"

#include <algorithm>
#include <cmath>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wfloat-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#endif
#include <glm/glm.hpp>

#include "shading/frame_block.hpp"

namespace fdphong::bench {
namespace glsl {
using namespace glm;
#define FDPHONG_MIRROR_CONSTANT(name, value) constexpr int name = value;
FDPHONG_SHADER_CONSTANTS(FDPHONG_MIRROR_CONSTANT)
#undef FDPHONG_MIRROR_CONSTANT

// A vec4 of the uniform block with the swizzles lighting.glsl reads (glm has no member swizzles
// without compiler extensions): set() keeps them consistent.
struct UniformVec4 {
  vec3 xyz{0.0f}, rgb{0.0f};
  float x = 0, y = 0, z = 0, w = 0, a = 0;
  void set(float x0, float y0, float z0, float w0) {
    x = x0; y = y0; z = z0; w = a = w0;
    xyz = rgb = vec3(x0, y0, z0);
  }
};

// GLSL literals are float, C++'s double: let mixed calls resolve as GLSL's do.
inline float clamp(float v, double lo, double hi) { return glm::clamp(v, float(lo), float(hi)); }
inline float min(float a, double b) { return glm::min(a, float(b)); }
inline float max(float a, double b) { return glm::max(a, float(b)); }
inline float max(double a, float b) { return glm::max(float(a), b); }
inline int min(int a, int b) { return a < b ? a : b; }

#define FDPHONG_CPU_MIRROR
// Member functions see the "uniforms" as members: each CpuLighting has its own block.
struct Block {
  struct FdphongLight {
    UniformVec4 position, direction, colour, attenuation;
  };
  UniformVec4 fdphongAmbient, fdphongDiffuse, fdphongSpecular;
  ivec4 fdphongCounts{0, 1, 0, 64};
  FdphongLight fdphongLights[FDPHONG_MAX_LIGHTS];

#include "lighting.glsl"
};
#undef FDPHONG_CPU_MIRROR
}  // namespace glsl

struct CpuLighting::Shader {
  glsl::Block block;
};

CpuLighting::CpuLighting() : shader_(std::make_unique<Shader>()) {}
CpuLighting::~CpuLighting() = default;
CpuLighting::CpuLighting(CpuLighting&&) noexcept = default;
CpuLighting& CpuLighting::operator=(CpuLighting&&) noexcept = default;

void CpuLighting::setLights(const std::vector<Light>& lights, const Mat4& view) {
  glsl::Block& b = shader_->block;
  std::size_t count = std::min<std::size_t>(lights.size(), std::size_t(kMaxLights));
  b.fdphongCounts.x = int(count);
  for (std::size_t i = 0; i < count; ++i) {
    // The renderer's own packing, so the CPU peer lights exactly what the GPU lights.
    const shading::FrameLight packed = shading::packLight(lights[i], view);
    auto& out = b.fdphongLights[i];
    auto set = [](glsl::UniformVec4& v, const float* f) { v.set(f[0], f[1], f[2], f[3]); };
    set(out.position, packed.position);
    set(out.direction, packed.direction);
    set(out.colour, packed.colour);
    set(out.attenuation, packed.attenuation);
  }
}

void CpuLighting::setMaterial(const Material& m, ReflectionModel reflection) {
  glsl::Block& b = shader_->block;
  b.fdphongAmbient.set(m.ambient.x, m.ambient.y, m.ambient.z, 1);
  b.fdphongDiffuse.set(m.diffuse.x, m.diffuse.y, m.diffuse.z, 1);
  b.fdphongSpecular.set(m.specular.x, m.specular.y, m.specular.z, m.shininess);
  int flags = 0;
  if (m.twoSided) flags |= shading::kFlagTwoSided;
  if (reflection == ReflectionModel::BlinnPhong) flags |= shading::kFlagBlinn;
  b.fdphongCounts.z = flags;
}

LitColour CpuLighting::light(const float p[3], const float n[3]) const {
  glsl::Block::FdphongLit lit = shader_->block.fdphongLight(glm::vec3(p[0], p[1], p[2]), glm::vec3(n[0], n[1], n[2]));
  return LitColour{{lit.diffuse.x, lit.diffuse.y, lit.diffuse.z}, {lit.specular.x, lit.specular.y, lit.specular.z}};
}

}  // namespace fdphong::bench

#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
