// Phong mode: the lighting function at every pixel, with the interpolated normal renormalised.
#include "include/lighting.glsl"
#include "include/output.glsl"

in vec3 vEyePosition;
in vec3 vEyeNormal;
in vec2 vTexCoord;

out vec4 fdphongColour;

void main() {
  FdphongLit lit = fdphongLight(vEyePosition, vEyeNormal);
  fdphongColour = fdphongCombine(lit.diffuse, lit.specular, vTexCoord);
}
