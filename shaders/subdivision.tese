// Subdivision mode, evaluation stage: one invocation per generated vertex. The vertex is formed
// by forward differences from the patch's first corner (paper Sec. II), or on a patch edge from the
// edge's endpoints (recovery), its normal renormalised, and it is lit: Gouraud at every generated
// vertex. In dual space (paper Sec. III.A) the clip position is carried like any other attribute, so
// no matrix is applied here. The end of the stage (rasteriser, lighting, capture) is emit_vertex.glsl.
#include "include/emit_vertex.glsl"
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

patch in vec3 fdPositionDx;
patch in vec3 fdPositionDy;
patch in vec3 fdNormalDx;
patch in vec3 fdNormalDy;
patch in vec4 fdClipDx;
patch in vec4 fdClipDy;
patch in vec2 fdTexCoordDx;
patch in vec2 fdTexCoordDy;
patch in float fdLevel;

struct FdphongVertex {
  vec3 position;
  vec3 normal;
  vec4 clip;
  vec2 texCoord;
};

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

void main() {
  FdphongVertex v;
#ifdef FDPHONG_PATTERN_LATTICE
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

#ifdef FDPHONG_DUAL_SPACE
  vec4 clip = v.clip;
#else
  vec4 clip = fdphongClipPosition(v.position);  // single-space: project every vertex
#endif
  fdphongEmitVertex(clip, v.position, v.normal, v.texCoord);
}
