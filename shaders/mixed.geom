// Mixed mode (the paper's reference [11]), geometry stage: decides once per triangle whether it is
// shaded per pixel (Phong) or by its vertices (Gouraud), by the same conservative bound as the
// H-test of subdivision (levels.glsl): a triangle whose interior cannot show a specular term above
// Config::hTestThreshold is Gouraud-shaded. The triangles are drawn in two passes, one program each
// (FDPHONG_MIXED_PER_PIXEL 1 or 0), and each pass keeps only its own: on llvmpipe a branch in the
// fragment stage runs both of its sides, so one program choosing per triangle would light every
// pixel as Phong does. Back-facing and off-screen triangles are dropped first, as the control stage
// drops patches (patch_filter.glsl), so they cost no highlight test.
#include "include/patch_filter.glsl"

#ifndef FDPHONG_MIXED_PER_PIXEL
#error "FDPHONG_MIXED_PER_PIXEL (1: the per-pixel pass, 0: the per-vertex pass): build through fdphong's program assembly"
#endif

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 gEyePosition[];
in vec3 gEyeNormal[];
in vec3 gDiffuse[];
in vec3 gSpecular[];
in vec2 gTexCoord[];
in vec4 gClipPosition[];

#if FDPHONG_MIXED_PER_PIXEL
out vec3 vEyePosition;
out vec3 vEyeNormal;
#else
out vec3 vDiffuse;
out vec3 vSpecular;
#endif
out vec2 vTexCoord;

#ifdef FDPHONG_MIXED_STATS
// Offset 0: triangles shaded per pixel, 4: per vertex (each pass counts its own).
#ifndef FDPHONG_ATOMIC_COUNTER_BINDING
#define FDPHONG_ATOMIC_COUNTER_BINDING 0
#endif
#if FDPHONG_MIXED_PER_PIXEL
layout(binding = FDPHONG_ATOMIC_COUNTER_BINDING, offset = 0) uniform atomic_uint fdphongStatKept;
#else
layout(binding = FDPHONG_ATOMIC_COUNTER_BINDING, offset = 4) uniform atomic_uint fdphongStatKept;
#endif
#endif

void main() {
  if (fdphongCullKind(gClipPosition[0], gClipPosition[1], gClipPosition[2]) != FDPHONG_PATCH_SUBDIVIDED) return;
  bool perPixel = fdphongHTest(gEyePosition[0], gEyePosition[1], gEyePosition[2], gEyeNormal[0], gEyeNormal[1],
                               gEyeNormal[2]);
#ifdef FDPHONG_LIGHT_PER_PIXEL
  perPixel = true;  // Config::lightPerPixel: every triangle in the per-pixel pass
#endif
  if (perPixel != (FDPHONG_MIXED_PER_PIXEL != 0)) return;  // the other pass's triangle
#ifdef FDPHONG_MIXED_STATS
  atomicCounterIncrement(fdphongStatKept);
#endif
  for (int i = 0; i < 3; ++i) {
#if FDPHONG_MIXED_PER_PIXEL
    vEyePosition = gEyePosition[i];
    vEyeNormal = gEyeNormal[i];
#else
    vDiffuse = gDiffuse[i];
    vSpecular = gSpecular[i];
#endif
    vTexCoord = gTexCoord[i];
    gl_Position = gClipPosition[i];
    EmitVertex();
  }
  EndPrimitive();
}
