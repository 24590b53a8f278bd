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
#ifdef FDPHONG_CARRIES_TEXCOORD
in vec2 tTexCoord[];
#endif
// The lattice's level: the inner level the control stage chose (at least 1, a whole patch's).
float fdphongLevel() { return max(gl_TessLevelInner[0], 1.0); }

struct FdphongVertex {
  vec3 position;
  vec3 normal;
  vec4 clip;
  vec2 texCoord;
};

// The forward differences dy (Va to Vb) and dx (Vb to Vc), in steps of 1/L, are formed here from
// the corners rather than passed from the control stage: on llvmpipe every per-patch output is
// copied per patch into and out of the tessellator, which costs more than these few operations per
// generated vertex (docs/benchmarks.md, "A slimmer patch path").
FdphongVertex fdphongLattice(float i, float j) {
  float s = 1.0 / fdphongLevel();
  FdphongVertex v;
  v.position = tPosition[0] + i * ((tPosition[1] - tPosition[0]) * s) + j * ((tPosition[2] - tPosition[1]) * s);
  v.normal = tNormal[0] + i * ((tNormal[1] - tNormal[0]) * s) + j * ((tNormal[2] - tNormal[1]) * s);
  v.clip = tClipPosition[0] + i * ((tClipPosition[1] - tClipPosition[0]) * s) +
           j * ((tClipPosition[2] - tClipPosition[1]) * s);
#ifdef FDPHONG_CARRIES_TEXCOORD
  v.texCoord = tTexCoord[0] + i * ((tTexCoord[1] - tTexCoord[0]) * s) + j * ((tTexCoord[2] - tTexCoord[1]) * s);
#else
  v.texCoord = vec2(0.0);
#endif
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
#ifdef FDPHONG_CARRIES_TEXCOORD
  v.texCoord = fdphongEdgePoint(tTexCoord[c0], tTexCoord[c1], k, n);
#else
  v.texCoord = vec2(0.0);
#endif
  return v;
}

void main() {
  FdphongVertex v;
#ifdef FDPHONG_PATTERN_LATTICE
  // Quad-domain grid (a, b) folded onto the triangle lattice: row i = a, column j = min(a, b).
  float level = fdphongLevel();
  int n = int(level + 0.5);
  int a = int(round(gl_TessCoord.x * level));
  int i = a;
  int j = min(int(round(gl_TessCoord.y * level)), a);
  v = fdphongLattice(float(i), float(j));
#ifdef FDPHONG_RECOVERY
  if (j == 0) v = fdphongEdge(0, 1, i, n);
  else if (i == n) v = fdphongEdge(1, 2, j, n);
  else if (i == j) v = fdphongEdge(0, 2, i, n);
#endif
#else
  // Native triangle domain: (u, v, w) weights corners 0, 1, 2; on the lattice i = L(v + w), j = Lw.
  vec3 c = gl_TessCoord;
  float level = fdphongLevel();
  v = fdphongLattice((c.y + c.z) * level, c.z * level);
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
