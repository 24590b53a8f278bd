// The CPU mirror of the control stage's decisions: shaders/include/levels.glsl compiled as C++
// with glm (whose types and functions follow GLSL), so the tests check the very code the GPU runs,
// not a re-implementation. Three variants: uniform with the H-test, adaptive with and without it.
//
// Set the "uniform block" below (as the renderer fills FdphongFrame), then call e.g.
// fdphong::mirror::adaptive::fdphongEdgeLevel(...).
#pragma once

#include "shading/glsl_as_cpp.hpp"

namespace fdphong::mirror {
using namespace fdphong::glsl_as_cpp;

struct FdphongLight {
  UniformVec4 position, direction, colour, attenuation;
};
inline mat4 fdphongProjection{1.0f};
inline vec4 fdphongViewport{0, 0, 1, 1};
inline UniformVec4 fdphongDiffuse{vec4(0.6f, 0.6f, 0.6f, 1)};
inline UniformVec4 fdphongSpecular{vec4(0.8f, 0.8f, 0.8f, 64)};
inline ivec4 fdphongCounts{0, 1, 0, 64};
inline vec4 fdphongTessParams{1.0f, 2.0f, 1.0f / 255.0f, 0};
inline FdphongLight fdphongLights[FDPHONG_MAX_LIGHTS];

namespace uniform_htest {
#define FDPHONG_HTEST
#include "../../shaders/include/levels.glsl"
#undef FDPHONG_HTEST
}  // namespace uniform_htest

namespace adaptive {
#define FDPHONG_ADAPTIVE
#define FDPHONG_HTEST
#include "../../shaders/include/levels.glsl"
#undef FDPHONG_HTEST
#undef FDPHONG_ADAPTIVE
}  // namespace adaptive

namespace adaptive_no_htest {
#define FDPHONG_ADAPTIVE
#include "../../shaders/include/levels.glsl"
#undef FDPHONG_ADAPTIVE
}  // namespace adaptive_no_htest

}  // namespace fdphong::mirror

#include "shading/glsl_as_cpp_end.hpp"
