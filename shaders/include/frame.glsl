// The per-draw uniform block every fdphong stage sees. std140; the C++ mirror is
// src/shading/frame_block.hpp and the byte layout is documented in shaders/README.md.
// Bound at the binding point Config::uniformBinding (default 0).

// FDPHONG_MAX_LIGHTS, FDPHONG_LIGHT_* (FdphongLight.position.w) and FDPHONG_FLAG_* (bits of
// fdphongCounts.z) are emitted by the program assembly from src/shading/shader_interface.hpp, the
// one place they are defined.
#if !defined(FDPHONG_CPU_MIRROR) && (!defined(FDPHONG_MAX_LIGHTS) || !defined(FDPHONG_FLAG_BLINN))
#error "FDPHONG_MAX_LIGHTS / FDPHONG_FLAG_*: build this stage through fdphong's program assembly"
#endif

// What a draw fixes, as constants when the program is specialised for it (FDPHONG_FLAGS and
// FDPHONG_LIGHT_COUNT emitted by the program assembly, see shaders/README.md), else read from the
// block: FDPHONG_HAS(FDPHONG_FLAG_BLINN), FDPHONG_LIGHTS_USED.
#ifndef FDPHONG_HAS
#ifdef FDPHONG_FLAGS
#define FDPHONG_HAS(flag) ((FDPHONG_FLAGS & (flag)) != 0)
#else
#define FDPHONG_HAS(flag) ((fdphongCounts.z & (flag)) != 0)
#endif
#ifdef FDPHONG_LIGHT_COUNT
#define FDPHONG_LIGHTS_USED FDPHONG_LIGHT_COUNT
#else
#define FDPHONG_LIGHTS_USED min(fdphongCounts.x, FDPHONG_MAX_LIGHTS)
#endif
#endif

// Whether the subdivision stages carry texture coordinates from the corners to the rasteriser: not
// in a program specialised for an untextured material (one varying less to copy per patch and per
// generated vertex). A preprocessor test, so the declarations go too.
#if !defined(FDPHONG_FLAGS) || (FDPHONG_FLAGS & FDPHONG_FLAG_TEXTURE) != 0
#define FDPHONG_CARRIES_TEXCOORD
#endif

// The CPU mirror (tests/unit/core/levels_mirror_test.cpp) compiles the control-stage snippets as
// C++ with glm and supplies these declarations itself.
#ifndef FDPHONG_CPU_MIRROR
struct FdphongLight {
  vec4 position;     // eye space; w = type (0 directional, 1 point, 2 spot)
  vec4 direction;    // eye space, unit, the way the light points (directional, spot); w = cos outer cone
  vec4 colour;       // rgb = colour * intensity; w = cos inner cone
  vec4 attenuation;  // x constant, y linear, z quadratic (point, spot)
};

layout(std140) uniform FdphongFrame {
  mat4 fdphongModelView;
  mat4 fdphongProjection;
  mat4 fdphongNormalMatrix;      // inverse transpose of the model-view's upper 3x3, in a mat4
  vec4 fdphongViewport;          // x, y, width, height in pixels
  vec4 fdphongAmbient;           // material ambient * scene ambient, rgb
  vec4 fdphongDiffuse;           // material diffuse, rgb
  vec4 fdphongSpecular;          // rgb = material specular, a = shininess (1..1024)
  ivec4 fdphongCounts;           // x = lights, y = uniform level, z = flags, w = max level
  vec4 fdphongTessParams;        // x = pixels per generated edge, y = error target (1/255 units),
                                 // z = H-test threshold, w = unused
  FdphongLight fdphongLights[FDPHONG_MAX_LIGHTS];
};

// The one expression every mode and stage uses to place a vertex: object -> eye by the model-view,
// eye -> clip by the projection, never the pre-multiplied model-view-projection, and `precise` so
// no stage fuses or reorders it differently. So a subdivision patch at level 1 covers exactly
// Gouraud's and Phong's pixels, and a corner shared by a subdivided and an undivided triangle is
// bit-identical in both. (With a translation of 1e6 in the model and the view the product
// model-view-projection would round differently from projection * (model-view * p), so the block
// has none.)
vec3 fdphongEyePosition(vec3 objectPosition) {
  precise vec4 eye = fdphongModelView * vec4(objectPosition, 1.0);
  return eye.xyz;
}
vec4 fdphongClipPosition(vec3 eyePosition) {
  precise vec4 clip = fdphongProjection * vec4(eyePosition, 1.0);
  return clip;
}

// The rasteriser position of a vertex that may be shared with another patch or another path
// (evaluation stages, and Gouraud, which draws the cluster tier's plain clusters).
// FDPHONG_PARITY_OFFSET (watertightness test build, Khronos dEQP common-edge method): a position
// whose float bits have odd parity moves FDPHONG_PARITY_OFFSET pixels to the right, so two
// patches (or a patch and a plain triangle) that disagree by a single bit on a shared vertex open a
// visible crack.
vec4 fdphongTestOffset(vec4 clip) {
#ifdef FDPHONG_PARITY_OFFSET
  uint bits = floatBitsToUint(clip.x) ^ floatBitsToUint(clip.y) ^ floatBitsToUint(clip.w);
  if ((bitCount(bits) & 1) != 0) clip.x += float(FDPHONG_PARITY_OFFSET) * 2.0 / fdphongViewport.z * clip.w;
#endif
  return clip;
}
#endif  // FDPHONG_CPU_MIRROR
