// fdphong/scene_types.hpp: the values a scene hands the renderer - lights, materials, the camera.
// Plain data with no GL: the loaders (fdphong::io) produce them without including the renderer.
#pragma once

#include <fdphong/math.hpp>

#include <cstdint>

namespace fdphong {

enum class LightType { Directional, Point, Spot };

/// A light in world space (transformed to eye space with the camera's view at draw time).
struct Light {
  LightType type = LightType::Point;
  Vec3 position{0, 0, 10};  ///< point and spot
  Vec3 direction{0, 0, -1};  ///< directional and spot: the way the light travels
  Vec3 colour{1, 1, 1};
  float intensity = 1.0f;
  float constantAttenuation = 1.0f;  ///< point and spot: 1 / (c + l d + q d^2)
  float linearAttenuation = 0.0f;
  float quadraticAttenuation = 0.0f;
  float spotInnerDegrees = 20.0f;  ///< full intensity inside this half-angle
  float spotOuterDegrees = 30.0f;  ///< nothing outside this half-angle
};

constexpr int kMaxLights = 16;

struct Material {
  Vec3 ambient{0.05f, 0.05f, 0.05f};  ///< already multiplied by the scene's ambient light
  Vec3 diffuse{0.6f, 0.6f, 0.6f};
  Vec3 specular{0.8f, 0.8f, 0.8f};
  float shininess = 64.0f;  ///< 1 .. 1024
  bool twoSided = false;  ///< no back-face culling; back faces lit with the flipped normal
  std::uint32_t baseColourTexture = 0;  ///< GL texture name (host-owned or fdphong::Texture::id()), 0 = none
};

struct Camera {
  Mat4 view;  ///< world -> eye
  Mat4 projection;  ///< eye -> clip
  int viewportWidth = 1;  ///< pixels, for screen-space levels and tests
  int viewportHeight = 1;
};

}  // namespace fdphong
