// Phong mode: per-pixel lighting (the reference). The vertex stage only transforms; in auto mode's
// clusters that light some lights per pixel (FDPHONG_SELECTED_LIGHTS) it also lights the others.
#include "include/frame.glsl"

#include "include/attributes.glsl"
#ifdef FDPHONG_SELECTED_LIGHTS
#include "include/lighting.glsl"

out vec3 vDiffuse;
out vec3 vSpecular;
#endif

out vec3 vEyePosition;
out vec3 vEyeNormal;
out vec2 vTexCoord;

void main() {
  vEyePosition = fdphongEyePosition(fdphongPosition);
  vEyeNormal = fdphongEyeNormal();
#ifdef FDPHONG_SELECTED_LIGHTS
  FdphongLit perVertex = fdphongLightPart(vEyePosition, vEyeNormal, false);
  vDiffuse = perVertex.diffuse;
  vSpecular = perVertex.specular;
#endif
  vTexCoord = fdphongTexCoord;
  gl_Position = fdphongClipPosition(vEyePosition);
}
