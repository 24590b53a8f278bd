// Phong mode: per-pixel lighting (the reference). The vertex stage only transforms.
#include "include/frame.glsl"

in vec3 fdphongPosition;
in vec3 fdphongNormal;
in vec2 fdphongTexCoord;

out vec3 vEyePosition;
out vec3 vEyeNormal;
out vec2 vTexCoord;

void main() {
  vEyePosition = fdphongEyePosition(fdphongPosition);
  vEyeNormal = mat3(fdphongNormalMatrix) * fdphongNormal;
  vTexCoord = fdphongTexCoord;
  gl_Position = fdphongClipPosition(vEyePosition);
}
