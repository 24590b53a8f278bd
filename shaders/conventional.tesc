// Conventional tessellation, control stage: every patch at the uniform level, nothing filtered
// (no culling, clipping or H-test) and nothing set up for the evaluation stage.
#include "include/frame.glsl"

layout(vertices = 3) out;

in vec3 cObjectPosition[];
in vec3 cObjectNormal[];
in vec2 cTexCoord[];

out vec3 tObjectPosition[];
out vec3 tObjectNormal[];
out vec2 tTexCoord[];

#ifdef FDPHONG_CAPTURE
flat in int cVertexId[];
patch out ivec3 fdCaptureCorners;  // which triangle this is (see subdivision.tesc)
#endif

void main() {
  tObjectPosition[gl_InvocationID] = cObjectPosition[gl_InvocationID];
  tObjectNormal[gl_InvocationID] = cObjectNormal[gl_InvocationID];
  tTexCoord[gl_InvocationID] = cTexCoord[gl_InvocationID];
  if (gl_InvocationID != 0) return;
#ifdef FDPHONG_CAPTURE
  fdCaptureCorners = ivec3(cVertexId[0], cVertexId[1], cVertexId[2]);
#endif
  float level = float(fdphongCounts.y);
  gl_TessLevelOuter[0] = level;
  gl_TessLevelOuter[1] = level;
  gl_TessLevelOuter[2] = level;
  gl_TessLevelInner[0] = level;
}
