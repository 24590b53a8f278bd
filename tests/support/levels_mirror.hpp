// The CPU mirror of the control stage's decisions: shaders/include/levels.glsl compiled as C++
// with glm (whose types and functions follow GLSL), so the tests check the very code the GPU runs,
// not a re-implementation. Three variants: uniform with the H-test, adaptive with and without it.
//
// Set the "uniform block" below (as the renderer fills FdphongFrame), then call e.g.
// fdphong::mirror::adaptive::fdphongEdgeLevel(...).
#pragma once

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wfloat-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#endif
#include <glm/glm.hpp>

#include "shading/shader_interface.hpp"

namespace fdphong::mirror {
using namespace glm;
#define FDPHONG_MIRROR_CONSTANT(name, value) constexpr int name = value;
FDPHONG_SHADER_CONSTANTS(FDPHONG_MIRROR_CONSTANT)
#undef FDPHONG_MIRROR_CONSTANT

struct FdphongLight {
  vec4 position, direction, colour, attenuation;
};
inline mat4 fdphongProjection{1.0f};
inline vec4 fdphongViewport{0, 0, 1, 1};
inline vec4 fdphongDiffuse{0.6f, 0.6f, 0.6f, 1};
inline vec4 fdphongSpecular{0.8f, 0.8f, 0.8f, 64};
inline ivec4 fdphongCounts{0, 1, 0, 64};
inline vec4 fdphongTessParams{1.0f, 2.0f, 1.0f / 255.0f, 0};
inline FdphongLight fdphongLights[FDPHONG_MAX_LIGHTS];

// GLSL literals are float; C++'s are double: let mixed calls resolve as GLSL's would.
using glm::clamp;
using glm::max;
using glm::min;
inline vec3 operator*(double s, vec3 v) { return float(s) * v; }
inline vec3 operator*(vec3 v, double s) { return v * float(s); }
inline vec3 operator/(vec3 v, double s) { return v / float(s); }
inline float clamp(float x, double lo, double hi) { return glm::clamp(x, float(lo), float(hi)); }
inline float min(float a, double b) { return glm::min(a, float(b)); }
inline float max(float a, double b) { return glm::max(a, float(b)); }
inline float min(double a, float b) { return glm::min(float(a), b); }
inline float max(double a, float b) { return glm::max(float(a), b); }

#define FDPHONG_CPU_MIRROR
#define precise
#define in
#define out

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

#undef in
#undef out
#undef precise
}  // namespace fdphong::mirror

#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
