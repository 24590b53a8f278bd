// Subdivision mode, control stage: decide what the patch needs
// (patch_filter.glsl: culling, clipping, H-test, per-edge levels). Corners pass through unchanged;
// the evaluation stage forms the forward differences (paper Sec. II) from them and the inner level.
#include "include/patch_filter.glsl"
#include "include/subdivision_corner.glsl"

layout(vertices = 3) out;

in FDPHONG_VERTEX_CORNER corner[];
out FDPHONG_PATCH_CORNER patchCorner[];
patch out float fdEdgeLevels[3];    // invocation k's edge level, for invocation 0
#ifdef FDPHONG_ADAPTIVE
patch out vec4 fdInteriorParts[3];     // invocation k's part of the interior's need (its lights,
patch out vec3 fdInteriorCentroid[3];  // sampled_needs.glsl)
#else
patch out vec2 fdInteriorNeed[3];      // invocation k's part of the interior's need (its lights)
#endif

#ifdef FDPHONG_CAPTURE
// Which triangle this is, as the indices of its corners: vertex ids are one number per patch, and
// llvmpipe's gl_PrimitiveID for patches is not (docs/benchmarks.md, "The compute pre-pass").
patch out ivec3 fdCaptureCorners;
#endif

#ifdef FDPHONG_CREASES
// The kind of the entry among e0, e1 toward the position `key` (0 none, 1 a crease of two sides,
// 2 of three or more), and its partner normal (`own` where none).
int fdphongCreaseToward(vec4 e0, vec4 e1, float key, vec3 own, out vec3 partner) {
  partner = own;
  if (abs(e0.w) == key + 1.0) { partner = e0.xyz; return e0.w > 0.0 ? 1 : 2; }
  if (abs(e1.w) == key + 1.0) { partner = e1.xyz; return e1.w > 0.0 ? 1 : 2; }
  return 0;
}
#endif

void main() {
  int k = gl_InvocationID;
  patchCorner[gl_InvocationID].position = corner[k].position;
  patchCorner[gl_InvocationID].normal = corner[k].normal;
  patchCorner[gl_InvocationID].clip = corner[k].clip;
#ifdef FDPHONG_CARRIES_TEXCOORD
  patchCorner[gl_InvocationID].texCoord = corner[k].texCoord;
#endif

  // Spread over the three invocations (llvmpipe runs them as lanes of one SIMD call, so work left to
  // invocation 0 alone runs with one lane of four busy): every invocation makes the same culling
  // decision, invocation k computes the level of edge k, the one opposite corner k
  // (gl_TessLevelOuter[k]: edge 1-2, 2-0, 0-1) and what lights k, k + 3, ... ask of the interior,
  // and invocation 0 combines them once they are written. (Measured on llvmpipe 22.3: exchanging
  // them through gl_TessLevelOuter itself gave wrong levels; patch outputs of fdphong's own work.)
  vec3 p0 = corner[0].position, p1 = corner[1].position, p2 = corner[2].position;
  vec3 n0 = corner[0].normal, n1 = corner[1].normal, n2 = corner[2].normal;
  int cullKind = fdphongCullKind(corner[0].clip, corner[1].clip, corner[2].clip);
  int a = k == 2 ? 0 : k + 1;
  int b = k == 0 ? 2 : k - 1;
#ifdef FDPHONG_CLUSTERS
  // The flag byte (src/shading/clusters.hpp): 0x80 the vertex of a cluster drawn whole.
  bool plain = corner[a].plain > 0.5 && corner[b].plain > 0.5;
#else
  bool plain = false;
#endif
#ifdef FDPHONG_CREASES
  // A crease (each end holds an entry toward the other): both sides take the larger of their two
  // levels, computed by each from the same values; with three or more sides level 1. (A side drawn
  // whole flags the other side's vertices too: cluster_draw.cpp.)
  vec3 partnerA, partnerB;
  int kindA = fdphongCreaseToward(corner[a].creaseA, corner[a].creaseB, corner[b].creaseKey, corner[a].normal, partnerA);
  int kindB = fdphongCreaseToward(corner[b].creaseA, corner[b].creaseB, corner[a].creaseKey, corner[b].normal, partnerB);
  bool crease = kindA > 0 && kindB > 0;
  plain = plain || (crease && (kindA == 2 || kindB == 2));
#endif
  float edge = cullKind != FDPHONG_PATCH_SUBDIVIDED
                   ? 0.0
                   : fdphongPatchEdgeLevel(corner[a].position, corner[b].position, corner[a].normal,
                                           corner[b].normal, corner[a].clip, corner[b].clip, plain);
#ifdef FDPHONG_CREASES
  // (Not where the own level already reaches the partner's ceiling: the partner's side then
  // computes the same maximum, its own level being at most that ceiling.)
  if (crease && cullKind == FDPHONG_PATCH_SUBDIVIDED && !plain &&
      edge < fdphongEdgeLevelCeiling(corner[a].position, corner[b].position, partnerA, partnerB, corner[a].clip,
                                     corner[b].clip))
    edge = max(edge, fdphongPatchEdgeLevel(corner[a].position, corner[b].position, partnerA, partnerB,
                                           corner[a].clip, corner[b].clip, false));
#endif
  fdEdgeLevels[k] = edge;
#ifdef FDPHONG_ADAPTIVE
  vec4 parts = vec4(0.0);
  vec3 atCentroid = vec3(0.0);
  // The interior's level is capped by its longest edge's screen size (fdphongTriangleLevelOfNeed):
  // where that leaves at most FDPHONG_SAMPLE_ABOVE segments, sampling cannot save enough to pay for
  // itself, and the bound decides (z = 1e30: no sample lowers it).
  if (cullKind == FDPHONG_PATCH_SUBDIVIDED) {
    if (fdphongTriangleScreenSegments(p0, p1, p2) > FDPHONG_SAMPLE_ABOVE)
      fdphongSampledTriangleNeed(p0, p1, p2, n0, n1, n2, k, 3, parts, atCentroid);
    else
      parts = vec4(fdphongTriangleNeed(p0, p1, p2, n0, n1, n2, k, 3), 1e30, 0.0);
  }
  fdInteriorParts[k] = parts;
  fdInteriorCentroid[k] = atCentroid;
#elif defined(FDPHONG_HTEST)
  fdInteriorNeed[k] = cullKind != FDPHONG_PATCH_SUBDIVIDED ? vec2(0.0) : fdphongTriangleNeed(p0, p1, p2, n0, n1, n2, k, 3);
#endif
  barrier();
  if (k != 0) return;
#ifdef FDPHONG_CAPTURE
  fdCaptureCorners = ivec3(corner[0].vertexId, corner[1].vertexId, corner[2].vertexId);
#endif

  vec3 outer = vec3(fdEdgeLevels[0], fdEdgeLevels[1], fdEdgeLevels[2]);
#ifdef FDPHONG_ADAPTIVE
  float need = fdphongSampledInteriorNeed(fdInteriorParts[0], fdInteriorParts[1], fdInteriorParts[2],
                                          fdInteriorCentroid[0], fdInteriorCentroid[1], fdInteriorCentroid[2]);
#elif defined(FDPHONG_HTEST)
  float need = fdphongInteriorNeed(fdInteriorNeed[0], fdInteriorNeed[1], fdInteriorNeed[2]);
#else
  float need = 0.0;
#endif
  float inner = cullKind != FDPHONG_PATCH_SUBDIVIDED ? 0.0 : fdphongInnerLevel(outer, need, p0, p1, p2);
  fdphongCountPatch(cullKind, outer, inner);
#ifdef FDPHONG_PATTERN_LATTICE
  // Quad domain folded onto the triangle: one level for every edge (the lattice needs it).
  float l = max(outer.x, max(outer.y, outer.z));
  gl_TessLevelOuter[0] = l; gl_TessLevelOuter[1] = l; gl_TessLevelOuter[2] = l; gl_TessLevelOuter[3] = l;
  gl_TessLevelInner[0] = l; gl_TessLevelInner[1] = l;
#else
  gl_TessLevelOuter[0] = outer.x;
  gl_TessLevelOuter[1] = outer.y;
  gl_TessLevelOuter[2] = outer.z;
  gl_TessLevelInner[0] = inner;
#endif
}
