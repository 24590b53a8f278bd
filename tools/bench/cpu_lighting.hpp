// The lighting of the CPU recursive peer: fdphong's one GLSL lighting function
// (shaders/include/lighting.glsl) compiled as C++ with glm, fed the same eye-space uniforms the
// renderer puts in FdphongFrame. So the CPU peer and the tessellation stages light a vertex with
// the very same code, and their images differ only where the vertices differ.
#pragma once

#include <fdphong/renderer.hpp>

#include <memory>
#include <vector>

namespace fdphong::bench {

struct LitColour {
  float diffuse[3];
  float specular[3];
};

class CpuLighting {
 public:
  CpuLighting();
  ~CpuLighting();
  CpuLighting(CpuLighting&&) noexcept;
  CpuLighting& operator=(CpuLighting&&) noexcept;

  /// Lights (world space) to eye space with `view`, as Renderer::setLights + the frame block do.
  void setLights(const std::vector<Light>& lights, const Mat4& view);
  void setMaterial(const Material& material, ReflectionModel reflection);
  /// Lights eye-space point p with normal n (need not be unit).
  LitColour light(const float p[3], const float n[3]) const;

  struct Shader;

 private:
  std::unique_ptr<Shader> shader_;
};

}  // namespace fdphong::bench
