#include "shading/frame_block.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fdphong::shading {
namespace {

void put(float* out, Vec3 v, float w) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
  out[3] = w;
}

void put(float* out, const Mat4& m) {
  for (int i = 0; i < 16; ++i) out[i] = float(m.m[i]);
}

}  // namespace

std::int32_t frameFlags(const Config& config, const Material& material) {
  std::int32_t flags = 0;
  if (config.srgbOutput) flags |= kFlagSrgb;
  if (material.twoSided) flags |= kFlagTwoSided;
  if (material.baseColourTexture) flags |= kFlagTexture;
  if (config.reflection == ReflectionModel::BlinnPhong) flags |= kFlagBlinn;
  return flags;
}

bool attenuates(const Light& l) {
  return l.type != LightType::Directional && (l.linearAttenuation != 0.0f || l.quadraticAttenuation != 0.0f);
}

LightShape lightShape(const Light& l) { return {lightCode(l.type), attenuates(l)}; }

std::vector<std::size_t> packingOrder(const std::vector<Light>& lights) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < lights.size() && i < std::size_t(kMaxLights); ++i) order.push_back(i);
  auto rank = [&](std::size_t i) {
    LightShape s = lightShape(lights[i]);
    return int(s.code) * 2 + int(s.attenuates);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
  return order;
}

FrameLight packLight(const Light& l, const Mat4& view) {
  const float degrees = 3.14159265358979f / 180.0f;
  Vec4 p = view * Vec4{l.position.x, l.position.y, l.position.z, 1};
  Vec4 d = view * Vec4{l.direction.x, l.direction.y, l.direction.z, 0};
  FrameLight out;
  put(out.position, Vec3{p.x, p.y, p.z}, float(lightCode(l.type)));
  put(out.direction, normalize(Vec3{d.x, d.y, d.z}), std::cos(l.spotOuterDegrees * degrees));
  Vec3 colour = l.colour * l.intensity;
  Vec3 attenuation{l.constantAttenuation, l.linearAttenuation, l.quadraticAttenuation};
  if (l.type != LightType::Directional && !attenuates(l)) {
    // 1 / constant for every point: folded into the colour, so the shader divides nothing
    if (l.constantAttenuation > 0.0f) colour = colour * (1.0f / l.constantAttenuation);
    attenuation = Vec3{1, 0, 0};
  }
  put(out.colour, colour, std::cos(l.spotInnerDegrees * degrees));
  put(out.attenuation, attenuation, 0);
  return out;
}

void packFrame(FrameBlock& f, const FrameInputs& in, const Mat4& model) {
  std::memset(&f, 0, sizeof f);
  Mat4 modelView = in.camera.view * model;
  Mat4 normal = transpose(inverse(modelView));
  for (int c = 0; c < 4; ++c) normal(3, c) = normal(c, 3) = 0;
  normal(3, 3) = 1;
  put(f.modelView, modelView);
  put(f.projection, in.camera.projection);
  put(f.normalMatrix, normal);
  f.viewport[2] = float(in.camera.viewportWidth);
  f.viewport[3] = float(in.camera.viewportHeight);
  put(f.ambient, in.material.ambient, 1);
  put(f.diffuse, in.material.diffuse, 1);
  put(f.specular, in.material.specular, in.material.shininess);
  f.counts[0] = std::int32_t(std::min<std::size_t>(in.lights.size(), kMaxLights));
  f.counts[1] = in.config.level;
  f.counts[2] = frameFlags(in.config, in.material);
  f.counts[3] = std::min(in.config.maxLevel, in.maxTessGenLevel);
  f.tessParams[0] = in.config.pixelsPerEdge;
  f.tessParams[1] = in.config.errorTarget;
  f.tessParams[2] = in.config.hTestThreshold;
  std::vector<std::size_t> order = packingOrder(in.lights);
  for (std::size_t i = 0; i < order.size(); ++i) f.lights[i] = packLight(in.lights[order[i]], in.camera.view);
}

}  // namespace fdphong::shading
