// Subdivision mode, control stage: decide what the patch needs
// (patch_filter.glsl: culling, clipping, H-test, per-edge levels). Corners pass through unchanged;
// the evaluation stage forms the forward differences (paper Sec. II) from them and the inner level.
#include "include/patch_filter.glsl"

layout(vertices = 3) out;

in vec3 cPosition[];
in vec3 cNormal[];
in vec4 cClipPosition[];
#ifdef FDPHONG_CARRIES_TEXCOORD
in vec2 cTexCoord[];
#endif
#ifdef FDPHONG_CLUSTERS
in float cPlain[];
#endif

out vec3 tPosition[];
out vec3 tNormal[];
out vec4 tClipPosition[];
#ifdef FDPHONG_CARRIES_TEXCOORD
out vec2 tTexCoord[];
#endif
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
flat in int cVertexId[];
patch out ivec3 fdCaptureCorners;
#endif

void main() {
  int k = gl_InvocationID;
  tPosition[gl_InvocationID] = cPosition[gl_InvocationID];
  tNormal[gl_InvocationID] = cNormal[gl_InvocationID];
  tClipPosition[gl_InvocationID] = cClipPosition[gl_InvocationID];
#ifdef FDPHONG_CARRIES_TEXCOORD
  tTexCoord[gl_InvocationID] = cTexCoord[gl_InvocationID];
#endif

  // Spread over the three invocations (llvmpipe runs them as lanes of one SIMD call, so work left to
  // invocation 0 alone runs with one lane of four busy): every invocation makes the same culling
  // decision, invocation k computes the level of edge k, the one opposite corner k
  // (gl_TessLevelOuter[k]: edge 1-2, 2-0, 0-1) and what lights k, k + 3, ... ask of the interior,
  // and invocation 0 combines them once they are written. (Measured on llvmpipe 22.3: exchanging
  // them through gl_TessLevelOuter itself gave wrong levels; patch outputs of fdphong's own work.)
  int cullKind = fdphongCullKind(cClipPosition[0], cClipPosition[1], cClipPosition[2]);
  int a = k == 2 ? 0 : k + 1;
  int b = k == 0 ? 2 : k - 1;
#ifdef FDPHONG_CLUSTERS
  bool plain = cPlain[a] > 0.5 && cPlain[b] > 0.5;
#else
  bool plain = false;
#endif
  float edge = cullKind != FDPHONG_PATCH_SUBDIVIDED
                   ? 0.0
                   : fdphongPatchEdgeLevel(cPosition[a], cPosition[b], cNormal[a], cNormal[b], cClipPosition[a],
                                           cClipPosition[b], plain);
  fdEdgeLevels[k] = edge;
#ifdef FDPHONG_ADAPTIVE
  vec4 parts = vec4(0.0);
  vec3 atCentroid = vec3(0.0);
  // The interior's level is capped by its longest edge's screen size (fdphongTriangleLevelOfNeed):
  // where that leaves at most FDPHONG_SAMPLE_ABOVE segments, sampling cannot save enough to pay for
  // itself, and the bound decides (z = 1e30: no sample lowers it).
  if (cullKind == FDPHONG_PATCH_SUBDIVIDED) {
    if (fdphongTriangleScreenSegments(cPosition[0], cPosition[1], cPosition[2]) > FDPHONG_SAMPLE_ABOVE)
      fdphongSampledTriangleNeed(cPosition[0], cPosition[1], cPosition[2], cNormal[0], cNormal[1], cNormal[2], k, 3,
                                 parts, atCentroid);
    else
      parts = vec4(fdphongTriangleNeed(cPosition[0], cPosition[1], cPosition[2], cNormal[0], cNormal[1], cNormal[2], k, 3),
                   1e30, 0.0);
  }
  fdInteriorParts[k] = parts;
  fdInteriorCentroid[k] = atCentroid;
#elif defined(FDPHONG_HTEST)
  fdInteriorNeed[k] = cullKind != FDPHONG_PATCH_SUBDIVIDED
                          ? vec2(0.0)
                          : fdphongTriangleNeed(cPosition[0], cPosition[1], cPosition[2], cNormal[0], cNormal[1],
                                                cNormal[2], k, 3);
#endif
  barrier();
  if (k != 0) return;
#ifdef FDPHONG_CAPTURE
  fdCaptureCorners = ivec3(cVertexId[0], cVertexId[1], cVertexId[2]);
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
  float inner = cullKind != FDPHONG_PATCH_SUBDIVIDED ? 0.0 : fdphongInnerLevel(outer, need, cPosition[0], cPosition[1], cPosition[2]);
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
