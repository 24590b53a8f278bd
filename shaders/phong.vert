// Phong mode: per-pixel lighting (the reference). The vertex stage only transforms.
#include "include/frame.glsl"

#include "include/attributes.glsl"

out vec3 vEyePosition;
out vec3 vEyeNormal;
out vec2 vTexCoord;

void main() {
  vEyePosition = fdphongEyePosition(fdphongPosition);
  vEyeNormal = fdphongEyeNormal();
  vTexCoord = fdphongTexCoord;
  gl_Position = fdphongClipPosition(vEyePosition);
}
