// Quadratic mode, geometry stage: samples the three edge midpoints, at 0.5 * (pa + pb) with the
// mean of the edge's two normals (fdphongSampleAt renormalises it), and hands the fragment stage
// the quadratic through the six samples. With barycentrics b and corner values c_i, midpoint
// values m_ij, the quadratic is
//     f = sum_i c_i b_i + sum_{i<j} b_i b_j (4 m_ij - 2 (c_i + c_j)):
// the linear (Gouraud) interpolation of the corners plus one bulge per edge. So the corners' values
// are interpolated as Gouraud's colours are, and only the bulges are per triangle (flat). On an
// edge the third barycentric is 0, so f there depends on that edge's two corners and its midpoint
// alone; the midpoint is sampled from 0.5 * (pa + pb) and na + nb, the same bits whichever of the
// two triangles computes them (addition commutes exactly), so two triangles sharing an edge agree
// along it (tests/gl/rivals_test.cpp measures it). Back-facing and off-screen triangles are dropped
// first, as the control stage drops patches (patch_filter.glsl).
#include "include/patch_filter.glsl"
#include "include/quadratic.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in FDPHONG_QUADRATIC_CORNER corner[];

out vec2 vTexCoord;
#ifdef FDPHONG_LIGHT_PER_PIXEL
// Config::lightPerPixel: the same triangles for phong.frag, with what it lights per pixel.
out vec3 vEyePosition;
out vec3 vEyeNormal;

void main() {
  if (fdphongCullKind(corner[0].clip, corner[1].clip, corner[2].clip) != FDPHONG_PATCH_SUBDIVIDED) return;
  for (int i = 0; i < 3; ++i) {
    vTexCoord = corner[i].texCoord;
    vEyePosition = corner[i].position;
    vEyeNormal = corner[i].normal;
    gl_Position = corner[i].clip;
    EmitVertex();
  }
  EndPrimitive();
}
#else
out vec3 vBarycentric;
out vec3 vDiffuse;
out float vCosine[FDPHONG_QUADRATIC_LIGHTS];
out float vFactor[FDPHONG_QUADRATIC_LIGHTS];
flat out vec3 vBulgeDiffuse[3];                           // edges 0-1, 1-2, 2-0
flat out float vBulgeCosine[3 * FDPHONG_QUADRATIC_LIGHTS];  // light k of edge e at 3 k + e

void main() {
  if (fdphongCullKind(corner[0].clip, corner[1].clip, corner[2].clip) != FDPHONG_PATCH_SUBDIVIDED) return;
  vec3 bulgeDiffuse[3];
  float bulgeCosine[3 * FDPHONG_QUADRATIC_LIGHTS];
  for (int e = 0; e < 3; ++e) {
    int a = e, b = e == 2 ? 0 : e + 1;
    FdphongSample m = fdphongSampleAt(0.5 * (corner[a].position + corner[b].position), corner[a].normal + corner[b].normal);
    bulgeDiffuse[e] = 4.0 * m.diffuse - 2.0 * (corner[a].diffuse + corner[b].diffuse);
    for (int k = 0; k < FDPHONG_QUADRATIC_LIGHTS; ++k)
      bulgeCosine[3 * k + e] = 4.0 * m.cosine[k] - 2.0 * (corner[a].cosine[k] + corner[b].cosine[k]);
  }
  for (int i = 0; i < 3; ++i) {
    vTexCoord = corner[i].texCoord;
    vBarycentric = vec3(i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0);
    vDiffuse = corner[i].diffuse;
    vCosine = corner[i].cosine;
    vFactor = corner[i].factor;
    vBulgeDiffuse = bulgeDiffuse;
    vBulgeCosine = bulgeCosine;
    gl_Position = corner[i].clip;
    EmitVertex();
  }
  EndPrimitive();
}
#endif  // FDPHONG_LIGHT_PER_PIXEL
