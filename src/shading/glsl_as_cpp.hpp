// Compiling fdphong's GLSL snippets (shaders/include/*.glsl) as C++ with glm, whose types and
// functions follow GLSL's: the CPU mirror of the control stage (tests/support/levels_mirror.hpp)
// and the bench's CPU lighting (tools/bench/cpu_lighting.cpp) run the very text the GPU compiles.
// The library compiles the control stage's level functions this way too (shading/patch_levels.cpp).
//
// Use:
//   #include "shading/glsl_as_cpp.hpp"      // quietens the conversion warnings, defines the keywords
//   namespace x {
//   using namespace fdphong::glsl_as_cpp;
//   ... the uniform block's names ...
//   #include "some.glsl"
//   }
//   #include "shading/glsl_as_cpp_end.hpp"  // undefines them, restores the warnings
//
// `precise` and `in` mean nothing more in C++ than plain values and are defined away. `out` and
// `inout` parameters are not: a snippet that has them is rewritten first (`out T x` -> `T& x`, see
// tools/bench/CMakeLists.txt), so such a parameter left in fails to compile instead of silently
// becoming a copy. FDPHONG_CPU_MIRROR tells frame.glsl to leave the uniform block to the includer.

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wfloat-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#endif

#ifndef FDPHONG_GLSL_AS_CPP_DECLARED
#define FDPHONG_GLSL_AS_CPP_DECLARED
#include <glm/glm.hpp>

#include "shading/shader_interface.hpp"

namespace fdphong::glsl_as_cpp {
using namespace glm;

// The shared constants (FDPHONG_MAX_LIGHTS, FDPHONG_LIGHT_*, FDPHONG_FLAG_*), which the program
// assembly emits as #defines for the GPU, from the same list.
#define FDPHONG_GLSL_CONSTANT(name, value) constexpr int name = value;
FDPHONG_SHADER_CONSTANTS(FDPHONG_GLSL_CONSTANT)
#undef FDPHONG_GLSL_CONSTANT

// GLSL literals are float, C++'s double: mixed calls resolve to float, as GLSL's do. The
// using-declarations keep glm's own overloads beside these (an overload here would hide them).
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

// A vec4 of the uniform block with the member swizzles the snippets read (glm has none without
// compiler extensions); set() keeps them consistent.
struct UniformVec4 {
  vec3 xyz{0.0f}, rgb{0.0f};
  float x = 0, y = 0, z = 0, w = 0, r = 0, g = 0, b = 0, a = 0;
  void set(float x0, float y0, float z0, float w0) {
    x = r = x0;
    y = g = y0;
    z = b = z0;
    w = a = w0;
    xyz = rgb = vec3(x0, y0, z0);
  }
  UniformVec4() = default;
  UniformVec4(vec4 v) { set(v.x, v.y, v.z, v.w); }  // NOLINT: implicit, as a GLSL vec4 assignment
};
}  // namespace fdphong::glsl_as_cpp
#endif  // FDPHONG_GLSL_AS_CPP_DECLARED

// After glm, which must not see them.
#define FDPHONG_CPU_MIRROR
#define precise
#define in
