// Subdivision mode, vertex stage: each corner of the base mesh is transformed once.
// Dual-space subdivision (paper Sec. III.A): the corner goes to eye space (for lighting) AND to clip
// space (for rasterisation) here, so no generated vertex is ever projected.
// (The conventional baseline has its own stages: conventional.vert, .tesc, .tese.)
#include "include/frame.glsl"

#include "include/attributes.glsl"
#include "include/subdivision_corner.glsl"

out FDPHONG_VERTEX_CORNER corner;
#ifdef FDPHONG_CLUSTERS
// 1 on every vertex of a cluster the renderer draws by the plain (Gouraud) path this frame
// (src/shading/clusters.hpp): the control stage keeps such a cluster's edges at level 1.
in float fdphongPlain;
#endif
#ifdef FDPHONG_CREASES
// The vertex's crease entries (src/shading/creases.hpp): xyz the other side's normal here, w the
// other end's position key + 1 (negative: three or more sides; 0: no entry); its position's key.
in vec4 fdphongCreaseA;
in vec4 fdphongCreaseB;
in float fdphongCreaseKey;
#endif

void main() {
  corner.position = fdphongEyePosition(fdphongPosition);
  corner.normal = fdphongEyeNormal();
  corner.clip = fdphongClipPosition(corner.position);
#ifdef FDPHONG_CARRIES_TEXCOORD
  corner.texCoord = fdphongTexCoord;
#endif
#ifdef FDPHONG_CAPTURE
  corner.vertexId = gl_VertexID;
#endif
#ifdef FDPHONG_CLUSTERS
  corner.plain = fdphongPlain;
#endif
#ifdef FDPHONG_CREASES
  corner.creaseA = vec4(fdphongEyeNormalOf(fdphongCreaseA.xyz), fdphongCreaseA.w);
  corner.creaseB = vec4(fdphongEyeNormalOf(fdphongCreaseB.xyz), fdphongCreaseB.w);
  corner.creaseKey = fdphongCreaseKey;
#endif
}
