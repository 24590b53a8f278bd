// Subdivision mode, evaluation stage: one invocation per generated vertex. The vertex is formed
// by forward differences from the patch's first corner (paper Sec. II), or on a patch edge from the
// edge's endpoints (recovery), its normal renormalised, and it is lit: Gouraud at every generated
// vertex. In dual space (paper Sec. III.A) the clip position is carried like any other attribute, so
// no matrix is applied here. The conventional variant interpolates object-space attributes
// barycentrically and applies the full transforms per vertex.
#include "include/lighting.glsl"
#include "include/forward_difference.glsl"

#ifdef FDPHONG_PATTERN_LATTICE
layout(quads, equal_spacing, ccw) in;
#else
layout(triangles, equal_spacing, ccw) in;
#endif

in vec3 tPosition[];
in vec3 tNormal[];
in vec4 tClipPosition[];
in vec2 tTexCoord[];

#ifdef FDPHONG_CAPTURE
patch in ivec3 fdCaptureCorners;
#endif
#ifndef FDPHONG_CONVENTIONAL
patch in vec3 fdPositionDx;
patch in vec3 fdPositionDy;
patch in vec3 fdNormalDx;
patch in vec3 fdNormalDy;
patch in vec4 fdClipDx;
patch in vec4 fdClipDy;
patch in vec2 fdTexCoordDx;
patch in vec2 fdTexCoordDy;
patch in float fdLevel;
#endif

out vec3 vDiffuse;
out vec3 vSpecular;
out vec2 vTexCoord;
#ifdef FDPHONG_CAPTURE
out vec4 fdCaptureClip;      // transform feedback: the generated vertex as the rasteriser sees it
out vec3 fdCaptureEye;
out vec3 fdCaptureOuter;     // the levels the tessellator used, and which patch this is
out float fdCaptureInner;
flat out ivec3 fdCaptureCornerIds;  // the patch's corner vertex ids (its element-buffer indices)
#endif

struct FdphongVertex {
  vec3 position;
  vec3 normal;
  vec4 clip;
  vec2 texCoord;
};

#ifndef FDPHONG_CONVENTIONAL
FdphongVertex fdphongLattice(float i, float j) {
  FdphongVertex v;
  v.position = tPosition[0] + i * fdPositionDy + j * fdPositionDx;
  v.normal = tNormal[0] + i * fdNormalDy + j * fdNormalDx;
  v.clip = tClipPosition[0] + i * fdClipDy + j * fdClipDx;
  v.texCoord = tTexCoord[0] + i * fdTexCoordDy + j * fdTexCoordDx;
  return v;
}

// Step k of n along the edge from corner c0 to corner c1, walked in the canonical direction.
FdphongVertex fdphongEdge(int c0, int c1, int k, int n) {
  if (fdphongBefore(tClipPosition[c1], tClipPosition[c0])) {
    int t = c0; c0 = c1; c1 = t;
    k = n - k;
  }
  FdphongVertex v;
  v.position = fdphongEdgePoint(tPosition[c0], tPosition[c1], k, n);
  v.normal = fdphongEdgePoint(tNormal[c0], tNormal[c1], k, n);
  v.clip = fdphongEdgePoint(tClipPosition[c0], tClipPosition[c1], k, n);
  v.texCoord = fdphongEdgePoint(tTexCoord[c0], tTexCoord[c1], k, n);
  return v;
}
#endif

void main() {
  FdphongVertex v;
#ifdef FDPHONG_CONVENTIONAL
  vec3 b = gl_TessCoord;
  vec3 object = b.x * tPosition[0] + b.y * tPosition[1] + b.z * tPosition[2];
  v.position = fdphongEyePosition(object);
  v.normal = mat3(fdphongNormalMatrix) * (b.x * tNormal[0] + b.y * tNormal[1] + b.z * tNormal[2]);
  v.clip = fdphongClipPosition(v.position);
  v.texCoord = b.x * tTexCoord[0] + b.y * tTexCoord[1] + b.z * tTexCoord[2];
#elif defined(FDPHONG_PATTERN_LATTICE)
  // Quad-domain grid (a, b) folded onto the triangle lattice: row i = a, column j = min(a, b).
  int n = int(fdLevel + 0.5);
  int a = int(round(gl_TessCoord.x * fdLevel));
  int i = a;
  int j = min(int(round(gl_TessCoord.y * fdLevel)), a);
  v = fdphongLattice(float(i), float(j));
#ifdef FDPHONG_RECOVERY
  if (j == 0) v = fdphongEdge(0, 1, i, n);
  else if (i == n) v = fdphongEdge(1, 2, j, n);
  else if (i == j) v = fdphongEdge(0, 2, i, n);
#endif
#else
  // Native triangle domain: (u, v, w) weights corners 0, 1, 2; on the lattice i = L(v + w), j = Lw.
  vec3 c = gl_TessCoord;
  v = fdphongLattice((c.y + c.z) * fdLevel, c.z * fdLevel);
#ifdef FDPHONG_RECOVERY
  if (c.x == 0.0) {
    int n = int(round(gl_TessLevelOuter[0]));
    v = fdphongEdge(1, 2, int(round(c.z * float(n))), n);
  } else if (c.y == 0.0) {
    int n = int(round(gl_TessLevelOuter[1]));
    v = fdphongEdge(2, 0, int(round(c.x * float(n))), n);
  } else if (c.z == 0.0) {
    int n = int(round(gl_TessLevelOuter[2]));
    v = fdphongEdge(0, 1, int(round(c.y * float(n))), n);
  }
#endif
#endif

#if defined(FDPHONG_DUAL_SPACE) || defined(FDPHONG_CONVENTIONAL)
  gl_Position = v.clip;
#else
  gl_Position = fdphongClipPosition(v.position);  // single-space: project every vertex
#endif

#ifdef FDPHONG_PARITY_OFFSET
  // Watertightness test build (Khronos dEQP common-edge method): a position whose float bits have
  // odd parity moves FDPHONG_PARITY_OFFSET pixels to the right, so two patches that disagree by a
  // single bit on a shared vertex open a visible crack.
  uint bits = floatBitsToUint(gl_Position.x) ^ floatBitsToUint(gl_Position.y) ^ floatBitsToUint(gl_Position.w);
  if ((bitCount(bits) & 1) != 0) gl_Position.x += float(FDPHONG_PARITY_OFFSET) * 2.0 / fdphongViewport.z * gl_Position.w;
#endif

  // Attribute sharing (paper Sec. III.C): the texture coordinate is affine over the triangle, so it is
  // only carried to the rasteriser, never lit or renormalised.
  vTexCoord = v.texCoord;
  FdphongLit lit = fdphongLight(v.position, v.normal);
  vDiffuse = lit.diffuse;
  vSpecular = lit.specular;
#ifdef FDPHONG_CAPTURE
  fdCaptureClip = gl_Position;
  fdCaptureEye = v.position;
  fdCaptureOuter = vec3(gl_TessLevelOuter[0], gl_TessLevelOuter[1], gl_TessLevelOuter[2]);
  fdCaptureInner = gl_TessLevelInner[0];
  fdCaptureCornerIds = fdCaptureCorners;
#endif
}
