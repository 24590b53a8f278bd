// Mixed mode (the paper's reference [11]), geometry stage: decides once per triangle whether it is
// shaded per pixel (Phong) or by its vertices (Gouraud), by the same conservative bound as the
// H-test of subdivision (levels.glsl): a triangle whose interior cannot show a specular term above
// Config::hTestThreshold is Gouraud-shaded. Back-facing and off-screen triangles are dropped first,
// as the control stage drops patches (patch_filter.glsl), so they cost no highlight test.
#include "include/patch_filter.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 gEyePosition[];
in vec3 gEyeNormal[];
in vec3 gDiffuse[];
in vec3 gSpecular[];
in vec2 gTexCoord[];
in vec4 gClipPosition[];

out vec3 vEyePosition;
out vec3 vEyeNormal;
out vec3 vDiffuse;
out vec3 vSpecular;
out vec2 vTexCoord;
flat out int vPerPixel;

#ifdef FDPHONG_MIXED_STATS
#ifndef FDPHONG_ATOMIC_COUNTER_BINDING
#define FDPHONG_ATOMIC_COUNTER_BINDING 0
#endif
layout(binding = FDPHONG_ATOMIC_COUNTER_BINDING, offset = 0) uniform atomic_uint fdphongStatPerPixel;
layout(binding = FDPHONG_ATOMIC_COUNTER_BINDING, offset = 4) uniform atomic_uint fdphongStatPerVertex;
#endif

void main() {
  if (fdphongCullKind(gClipPosition[0], gClipPosition[1], gClipPosition[2]) != FDPHONG_PATCH_SUBDIVIDED) return;
  bool perPixel = fdphongHTest(gEyePosition[0], gEyePosition[1], gEyePosition[2], gEyeNormal[0], gEyeNormal[1],
                               gEyeNormal[2]);
#ifdef FDPHONG_MIXED_STATS
  if (perPixel) atomicCounterIncrement(fdphongStatPerPixel);
  else atomicCounterIncrement(fdphongStatPerVertex);
#endif
  for (int i = 0; i < 3; ++i) {
    vEyePosition = gEyePosition[i];
    vEyeNormal = gEyeNormal[i];
    vDiffuse = gDiffuse[i];
    vSpecular = gSpecular[i];
    vTexCoord = gTexCoord[i];
    vPerPixel = perPixel ? 1 : 0;
    gl_Position = gClipPosition[i];
    EmitVertex();
  }
  EndPrimitive();
}
