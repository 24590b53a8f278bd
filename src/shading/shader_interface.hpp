// The facts the shaders and the C++ side share, owned here and nowhere else: the light-type codes,
// the flag bits of fdphongCounts.z and the light count. The program assembly emits them as
// #defines ahead of every stage (interfaceDefines()), so shaders/ carries no copy of its own, and
// the C++ mirrors of the GLSL (glsl_as_cpp.hpp) take the same values from FDPHONG_SHADER_CONSTANTS.
#pragma once

#include <fdphong/scene_types.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fdphong::shading {

/// FdphongLight.position.w
enum LightCode : std::int32_t { kLightDirectional = 0, kLightPoint = 1, kLightSpot = 2 };

/// fdphongCounts.z
enum FrameFlags : std::int32_t { kFlagSrgb = 1, kFlagTwoSided = 2, kFlagTexture = 4, kFlagBlinn = 8 };

constexpr LightCode lightCode(LightType type) {
  return type == LightType::Directional ? kLightDirectional : type == LightType::Point ? kLightPoint : kLightSpot;
}

// X(GLSL name, C++ value): the one list of shared constants.
#define FDPHONG_SHADER_CONSTANTS(X)                                   \
  X(FDPHONG_MAX_LIGHTS, ::fdphong::kMaxLights)                        \
  X(FDPHONG_LIGHT_DIRECTIONAL, ::fdphong::shading::kLightDirectional) \
  X(FDPHONG_LIGHT_POINT, ::fdphong::shading::kLightPoint)             \
  X(FDPHONG_LIGHT_SPOT, ::fdphong::shading::kLightSpot)               \
  X(FDPHONG_FLAG_SRGB, ::fdphong::shading::kFlagSrgb)                 \
  X(FDPHONG_FLAG_TWO_SIDED, ::fdphong::shading::kFlagTwoSided)        \
  X(FDPHONG_FLAG_TEXTURE, ::fdphong::shading::kFlagTexture)           \
  X(FDPHONG_FLAG_BLINN, ::fdphong::shading::kFlagBlinn)

/// "FDPHONG_MAX_LIGHTS 16", "FDPHONG_LIGHT_DIRECTIONAL 0", ...: the defines every program gets.
/// Built once: describeVariant() runs on every draw.
inline const std::vector<std::string>& interfaceDefines() {
  static const std::vector<std::string> defines = [] {
    std::vector<std::string> d;
#define FDPHONG_EMIT_DEFINE(name, value) d.push_back(std::string(#name " ") + std::to_string(int(value)));
    FDPHONG_SHADER_CONSTANTS(FDPHONG_EMIT_DEFINE)
#undef FDPHONG_EMIT_DEFINE
    return d;
  }();
  return defines;
}

}  // namespace fdphong::shading
