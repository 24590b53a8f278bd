// C++ mirror of the std140 block FdphongFrame in shaders/include/frame.glsl. The static_asserts
// pin the offsets documented in shaders/README.md.
#pragma once

#include <fdphong/renderer.hpp>

#include <cstddef>
#include <cstdint>

namespace fdphong::shading {

struct alignas(16) FrameLight {
  float position[4];
  float direction[4];
  float colour[4];
  float attenuation[4];
};

struct alignas(16) FrameBlock {
  float modelView[16];
  float projection[16];
  float modelViewProjection[16];
  float normalMatrix[16];
  float viewport[4];
  float ambient[4];
  float diffuse[4];
  float specular[4];
  std::int32_t counts[4];
  float tessParams[4];
  FrameLight lights[kMaxLights];
};

static_assert(offsetof(FrameBlock, viewport) == 256);
static_assert(offsetof(FrameBlock, ambient) == 272);
static_assert(offsetof(FrameBlock, specular) == 304);
static_assert(offsetof(FrameBlock, counts) == 320);
static_assert(offsetof(FrameBlock, tessParams) == 336);
static_assert(offsetof(FrameBlock, lights) == 352);
static_assert(sizeof(FrameLight) == 64);
static_assert(sizeof(FrameBlock) == 352 + 64 * kMaxLights);

enum FrameFlags : std::int32_t { kFlagSrgb = 1, kFlagTwoSided = 2, kFlagTexture = 4, kFlagBlinn = 8 };

}  // namespace fdphong::shading
