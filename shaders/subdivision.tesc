// Subdivision mode, control stage: once per patch (invocation 0), decide what the patch needs
// (patch_filter.glsl: culling, clipping, H-test, per-edge levels) and set up the forward
// differences dx, dy of every attribute (paper Sec. II). Corners pass through unchanged.
#include "include/patch_filter.glsl"

layout(vertices = 3) out;

in vec3 cPosition[];
in vec3 cNormal[];
in vec4 cClipPosition[];
in vec2 cTexCoord[];
#ifdef FDPHONG_CLUSTERS
in float cPlain[];
#endif

out vec3 tPosition[];
out vec3 tNormal[];
out vec4 tClipPosition[];
out vec2 tTexCoord[];

#ifdef FDPHONG_CAPTURE
// Which triangle this is, as the indices of its corners: llvmpipe's gl_PrimitiveID for patches is
// not one number per patch (measured: about 340 distinct ids for 1000 patches), vertex ids are.
flat in int cVertexId[];
patch out ivec3 fdCaptureCorners;
#endif
patch out vec3 fdPositionDx;
patch out vec3 fdPositionDy;
patch out vec3 fdNormalDx;
patch out vec3 fdNormalDy;
patch out vec4 fdClipDx;
patch out vec4 fdClipDy;
patch out vec2 fdTexCoordDx;
patch out vec2 fdTexCoordDy;
patch out float fdLevel;

void main() {
  tPosition[gl_InvocationID] = cPosition[gl_InvocationID];
  tNormal[gl_InvocationID] = cNormal[gl_InvocationID];
  tClipPosition[gl_InvocationID] = cClipPosition[gl_InvocationID];
  tTexCoord[gl_InvocationID] = cTexCoord[gl_InvocationID];
  if (gl_InvocationID != 0) return;
#ifdef FDPHONG_CAPTURE
  fdCaptureCorners = ivec3(cVertexId[0], cVertexId[1], cVertexId[2]);
#endif

#ifdef FDPHONG_CLUSTERS
  vec3 plain = vec3(cPlain[0], cPlain[1], cPlain[2]);
#else
  vec3 plain = vec3(0.0);
#endif
  FdphongPatchDecision d = fdphongDecide(cPosition[0], cPosition[1], cPosition[2], cNormal[0], cNormal[1],
                                         cNormal[2], cClipPosition[0], cClipPosition[1], cClipPosition[2], plain);
  vec3 outer = d.outer;
  float inner = d.inner;

#ifdef FDPHONG_PATTERN_LATTICE
  // Quad domain folded onto the triangle: one level for every edge (the lattice needs it).
  float l = max(outer.x, max(outer.y, outer.z));
  gl_TessLevelOuter[0] = l; gl_TessLevelOuter[1] = l; gl_TessLevelOuter[2] = l; gl_TessLevelOuter[3] = l;
  gl_TessLevelInner[0] = l; gl_TessLevelInner[1] = l;
  inner = l;
#else
  gl_TessLevelOuter[0] = outer.x;  // edge corner 1 - corner 2 (u = 0)
  gl_TessLevelOuter[1] = outer.y;  // edge corner 2 - corner 0 (v = 0)
  gl_TessLevelOuter[2] = outer.z;  // edge corner 0 - corner 1 (w = 0)
  gl_TessLevelInner[0] = inner;
#endif

  // Forward differences: dy walks from Va to Vb, dx from Vb to Vc, in steps of 1/L.
  float L = max(inner, 1.0);
  float s = 1.0 / L;
  fdLevel = L;
  fdPositionDy = (cPosition[1] - cPosition[0]) * s;
  fdPositionDx = (cPosition[2] - cPosition[1]) * s;
  fdNormalDy = (cNormal[1] - cNormal[0]) * s;
  fdNormalDx = (cNormal[2] - cNormal[1]) * s;
  fdClipDy = (cClipPosition[1] - cClipPosition[0]) * s;
  fdClipDx = (cClipPosition[2] - cClipPosition[1]) * s;
  fdTexCoordDy = (cTexCoord[1] - cTexCoord[0]) * s;
  fdTexCoordDx = (cTexCoord[2] - cTexCoord[1]) * s;
}
