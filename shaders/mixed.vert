// Mixed mode, vertex stage: the vertex lit as in Gouraud mode, and what the geometry stage and
// the per-pixel path need of it (eye-space position and normal: the highlight test, and the
// lighting of the triangles shaded per pixel).
#include "include/lighting.glsl"

in vec3 fdphongPosition;
in vec3 fdphongNormal;
in vec2 fdphongTexCoord;

out vec3 gEyePosition;
out vec3 gEyeNormal;
out vec3 gDiffuse;
out vec3 gSpecular;
out vec2 gTexCoord;
out vec4 gClipPosition;

void main() {
  vec3 p = fdphongEyePosition(fdphongPosition);
  vec3 n = mat3(fdphongNormalMatrix) * fdphongNormal;
  FdphongLit lit = fdphongVertexColour(fdphongLight(p, n));
  gEyePosition = p;
  gEyeNormal = n;
  gDiffuse = lit.diffuse;
  gSpecular = lit.specular;
  gTexCoord = fdphongTexCoord;
  gClipPosition = fdphongTestOffset(fdphongClipPosition(p));
  gl_Position = gClipPosition;
}
