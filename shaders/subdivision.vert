// Subdivision mode, vertex stage: each corner of the base mesh is transformed once.
// Dual-space subdivision (paper Sec. III.A): the corner goes to eye space (for lighting) AND to clip
// space (for rasterisation) here, so no generated vertex is ever projected.
// The conventional variant (FDPHONG_CONVENTIONAL) passes object-space attributes instead and
// leaves every transform to the evaluation stage, as a textbook tessellation shader does.
#include "include/frame.glsl"

in vec3 fdphongPosition;
in vec3 fdphongNormal;
in vec2 fdphongTexCoord;

out vec3 cPosition;      // eye space (object space in the conventional variant)
out vec3 cNormal;        // eye space (object space in the conventional variant)
out vec4 cClipPosition;
out vec2 cTexCoord;
#ifdef FDPHONG_CAPTURE
flat out int cVertexId;
#endif

void main() {
#ifdef FDPHONG_CONVENTIONAL
  cPosition = fdphongPosition;
  cNormal = fdphongNormal;
  cClipPosition = fdphongClipPosition(fdphongEyePosition(fdphongPosition));  // for nothing but symmetry
#else
  cPosition = fdphongEyePosition(fdphongPosition);
  cNormal = mat3(fdphongNormalMatrix) * fdphongNormal;
  cClipPosition = fdphongClipPosition(cPosition);
#endif
  cTexCoord = fdphongTexCoord;
#ifdef FDPHONG_CAPTURE
  cVertexId = gl_VertexID;
#endif
}
