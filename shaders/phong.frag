// Phong mode: the lighting function at every pixel, with the interpolated normal renormalised; in
// auto mode's clusters that light some lights per pixel (FDPHONG_SELECTED_LIGHTS), those lights,
// added to the others' interpolated vertex colours.
#include "include/lighting.glsl"
#include "include/output.glsl"

in vec3 vEyePosition;
in vec3 vEyeNormal;
in vec2 vTexCoord;
#ifdef FDPHONG_SELECTED_LIGHTS
in vec3 vDiffuse;
in vec3 vSpecular;
#endif

out vec4 fdphongColour;

void main() {
#ifdef FDPHONG_SELECTED_LIGHTS
  FdphongLit lit = fdphongLightPart(vEyePosition, vEyeNormal, true);
  lit.diffuse += vDiffuse;
  lit.specular += vSpecular;
#else
  FdphongLit lit = fdphongLight(vEyePosition, vEyeNormal);
#endif
  fdphongColour = fdphongCombine(lit.diffuse, lit.specular, vTexCoord);
}
