// Subdivision mode, evaluation stage: one invocation per generated vertex. The vertex is formed
// by forward differences from the patch's first corner (paper Sec. II), or on a patch edge from the
// edge's endpoints (recovery), its normal renormalised, and it is lit: Gouraud at every generated
// vertex. In dual space (paper Sec. III.A) the clip position is carried like any other attribute, so
// no matrix is applied here. The end of the stage (rasteriser, lighting, capture) is emit_vertex.glsl.
#include "include/emit_vertex.glsl"
#include "include/forward_difference.glsl"
#include "include/subdivision_corner.glsl"

#ifdef FDPHONG_PATTERN_LATTICE
layout(quads, equal_spacing, ccw) in;
#else
layout(triangles, equal_spacing, ccw) in;
#endif

in FDPHONG_PATCH_CORNER patchCorner[];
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
  // Corner 0, then i steps along 0 -> 1 and j along 1 -> 2, for each attribute.
#define FDPHONG_LATTICE(m) (patchCorner[0].m + i * ((patchCorner[1].m - patchCorner[0].m) * s) + j * ((patchCorner[2].m - patchCorner[1].m) * s))
  v.position = FDPHONG_LATTICE(position);
  v.normal = FDPHONG_LATTICE(normal);
  v.clip = FDPHONG_LATTICE(clip);
#ifdef FDPHONG_CARRIES_TEXCOORD
  v.texCoord = FDPHONG_LATTICE(texCoord);
#else
  v.texCoord = vec2(0.0);
#endif
#undef FDPHONG_LATTICE
  return v;
}

// Step k of n along the edge from corner c0 to corner c1, walked in the canonical direction.
FdphongVertex fdphongEdge(int c0, int c1, int k, int n) {
  if (fdphongBefore(patchCorner[c1].clip, patchCorner[c0].clip)) {
    int t = c0; c0 = c1; c1 = t;
    k = n - k;
  }
  FdphongVertex v;
  v.position = fdphongEdgePoint(patchCorner[c0].position, patchCorner[c1].position, k, n);
  v.normal = fdphongEdgePoint(patchCorner[c0].normal, patchCorner[c1].normal, k, n);
  v.clip = fdphongEdgePoint(patchCorner[c0].clip, patchCorner[c1].clip, k, n);
#ifdef FDPHONG_CARRIES_TEXCOORD
  v.texCoord = fdphongEdgePoint(patchCorner[c0].texCoord, patchCorner[c1].texCoord, k, n);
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
