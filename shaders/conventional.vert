// Conventional tessellation (the baseline fdphong is measured against, Config::conventional), vertex
// stage: the corners pass on in object space, untransformed; the evaluation stage transforms every
// generated vertex, as a textbook tessellation shader does.

#include "include/attributes.glsl"

out vec3 cObjectPosition;
out vec3 cObjectNormal;
out vec2 cTexCoord;
#ifdef FDPHONG_CAPTURE
flat out int cVertexId;
#endif

void main() {
  cObjectPosition = fdphongPosition;
  cObjectNormal = fdphongNormal;
  cTexCoord = fdphongTexCoord;
#ifdef FDPHONG_CAPTURE
  cVertexId = gl_VertexID;
#endif
}
