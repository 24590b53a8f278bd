#include "cpu_lighting.hpp"

#include <algorithm>
#include <cmath>

#include "shading/glsl_as_cpp.hpp"

#include "shading/frame_block.hpp"

namespace fdphong::bench {
namespace glsl {
using namespace fdphong::glsl_as_cpp;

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
}  // namespace glsl
}  // namespace fdphong::bench

#include "shading/glsl_as_cpp_end.hpp"

namespace fdphong::bench {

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
