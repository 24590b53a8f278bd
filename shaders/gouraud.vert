// Gouraud mode: the lighting function at each vertex of the base mesh.
#include "include/lighting.glsl"

#include "include/attributes.glsl"

out vec3 vDiffuse;
out vec3 vSpecular;
out vec2 vTexCoord;

void main() {
  vec3 p = fdphongEyePosition(fdphongPosition);
  FdphongLit lit = fdphongVertexColour(fdphongLight(p, fdphongEyeNormal()));
  vDiffuse = lit.diffuse;
  vSpecular = lit.specular;
  vTexCoord = fdphongTexCoord;
  gl_Position = fdphongTestOffset(fdphongClipPosition(p));
}
