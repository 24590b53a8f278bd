// The glTF loader's material mapping: metallic-roughness to the Phong material fdphong shades with.
#include "gltf_fields.hpp"

#include <algorithm>
#include <cmath>

namespace fdphong::io::detail {
namespace {

float clampf(double v, float lo, float hi) {
  if (!std::isfinite(v)) return lo;
  return float(std::min(double(hi), std::max(double(lo), v)));
}

}  // namespace

Material phongFromPbr(const tinygltf::Material& m) {
  const auto& pbr = m.pbrMetallicRoughness;
  Vec3 base{0.8f, 0.8f, 0.8f};
  if (pbr.baseColorFactor.size() >= 3)
    base = {clampf(pbr.baseColorFactor[0], 0, 1), clampf(pbr.baseColorFactor[1], 0, 1),
            clampf(pbr.baseColorFactor[2], 0, 1)};
  float metallic = clampf(pbr.metallicFactor, 0, 1);
  float roughness = clampf(pbr.roughnessFactor, 0, 1);
  Material out;
  out.diffuse = base * (1.0f - metallic);
  float dielectric = 0.04f + 0.46f * (1.0f - roughness);  // 0.04 (rough) .. 0.5 (mirror-smooth)
  out.specular = Vec3{dielectric, dielectric, dielectric} * (1.0f - metallic) + base * metallic;
  out.ambient = base * 0.05f;
  float alpha = std::max(roughness * roughness, 1e-3f);
  out.shininess = clampf(2.0 / double(alpha * alpha) - 2.0, 1.0f, 1024.0f);
  out.twoSided = m.doubleSided;
  return out;
}

}  // namespace fdphong::io::detail
