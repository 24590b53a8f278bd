// Mixed mode, vertex stage: what the geometry stage's highlight test and the per-pixel pass need
// (eye-space position and normal), and in the per-vertex pass the vertex lit as in Gouraud mode.
#include "include/lighting.glsl"

#include "include/attributes.glsl"

out vec3 gEyePosition;
out vec3 gEyeNormal;
out vec3 gDiffuse;
out vec3 gSpecular;
out vec2 gTexCoord;
out vec4 gClipPosition;

void main() {
  vec3 p = fdphongEyePosition(fdphongPosition);
  vec3 n = fdphongEyeNormal();
  gEyePosition = p;
  gEyeNormal = n;
#if FDPHONG_MIXED_PER_PIXEL
  gDiffuse = vec3(0.0);  // the per-pixel pass lights its pixels, not its vertices
  gSpecular = vec3(0.0);
#else
  FdphongLit lit = fdphongVertexColour(fdphongLight(p, n));
  gDiffuse = lit.diffuse;
  gSpecular = lit.specular;
#endif
  gTexCoord = fdphongTexCoord;
  gClipPosition = fdphongTestOffset(fdphongClipPosition(p));
  gl_Position = gClipPosition;
}
