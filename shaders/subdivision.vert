// Subdivision mode, vertex stage: each corner of the base mesh is transformed once.
// Dual-space subdivision (paper Sec. III.A): the corner goes to eye space (for lighting) AND to clip
// space (for rasterisation) here, so no generated vertex is ever projected.
// (The conventional baseline has its own stages: conventional.vert, .tesc, .tese.)
#include "include/frame.glsl"

#include "include/attributes.glsl"

out vec3 cPosition;      // eye space
out vec3 cNormal;        // eye space
out vec4 cClipPosition;
#ifdef FDPHONG_CARRIES_TEXCOORD
out vec2 cTexCoord;
#endif
#ifdef FDPHONG_CAPTURE
flat out int cVertexId;
#endif
#ifdef FDPHONG_CLUSTERS
// 1 on every vertex of a cluster the renderer draws by the plain (Gouraud) path this frame
// (src/shading/clusters.hpp): the control stage keeps such a cluster's edges at level 1.
in float fdphongPlain;
out float cPlain;
#endif

void main() {
  cPosition = fdphongEyePosition(fdphongPosition);
  cNormal = fdphongEyeNormal();
  cClipPosition = fdphongClipPosition(cPosition);
#ifdef FDPHONG_CARRIES_TEXCOORD
  cTexCoord = fdphongTexCoord;
#endif
#ifdef FDPHONG_CAPTURE
  cVertexId = gl_VertexID;
#endif
#ifdef FDPHONG_CLUSTERS
  cPlain = fdphongPlain;
#endif
}
