// C++ mirror of the std140 block FdphongFrame in shaders/include/frame.glsl, and the one packing of
// a draw's camera, material, lights and levels into it. The static_asserts pin the offsets
// documented in shaders/README.md.
#pragma once

#include <fdphong/renderer.hpp>

#include "shading/shader_interface.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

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
  float normalMatrix[16];
  float viewport[4];
  float ambient[4];
  float diffuse[4];
  float specular[4];
  std::int32_t counts[4];
  float tessParams[4];
  FrameLight lights[kMaxLights];
};

static_assert(offsetof(FrameBlock, viewport) == 192);
static_assert(offsetof(FrameBlock, ambient) == 208);
static_assert(offsetof(FrameBlock, specular) == 240);
static_assert(offsetof(FrameBlock, counts) == 256);
static_assert(offsetof(FrameBlock, tessParams) == 272);
static_assert(offsetof(FrameBlock, lights) == 288);
static_assert(sizeof(FrameLight) == 64);
static_assert(sizeof(FrameBlock) == 288 + 64 * kMaxLights);

/// The flag bits of fdphongCounts.z for a draw (FDPHONG_FLAGS in a specialised program).
std::int32_t frameFlags(const Config& config, const Material& material);

/// Whether a light's intensity depends on distance: a point or spot light with a linear or
/// quadratic term. One with only a constant term is packed with the constant folded into its colour.
bool attenuates(const Light& light);

/// What a specialised program fixes of a light (FDPHONG_LIGHT_SET): its type and attenuation.
struct LightShape {
  LightCode code;
  bool attenuates;
  bool operator==(const LightShape& o) const { return code == o.code && attenuates == o.attenuates; }
};
LightShape lightShape(const Light& light);

/// The order lights are packed in: grouped by shape (stable within a shape), so light sets of the
/// same shapes in any order share one specialised program. At most kMaxLights entries.
std::vector<std::size_t> packingOrder(const std::vector<Light>& lights);

/// A light moved to eye space by `view`, as FdphongLight: position.w the type code, direction.w and
/// colour.w the cosines of the outer and inner cone, colour scaled by the intensity (and by
/// 1 / constant when it does not attenuate; attenuation is then (1, 0, 0)).
FrameLight packLight(const Light& light, const Mat4& view);

/// What one draw needs besides the mesh: everything packed into the block.
struct FrameInputs {
  const Camera& camera;
  const Material& material;
  const std::vector<Light>& lights;
  const Config& config;
  int maxTessGenLevel;
};

/// Fills `block` for a draw with `model`, the lights in packingOrder(). Matrices are composed in double (Mat4) and rounded to
/// float last, so a camera's and an object's large translations cancel before rounding.
void packFrame(FrameBlock& block, const FrameInputs& inputs, const Mat4& model);

}  // namespace fdphong::shading
