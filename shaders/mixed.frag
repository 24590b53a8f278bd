// Mixed mode, fragment stage: the lighting function per pixel in the per-pixel pass, the vertices'
// interpolated colour in the per-vertex pass (mixed.geom keeps each pass's triangles).
#include "include/lighting.glsl"
#include "include/output.glsl"

#if FDPHONG_MIXED_PER_PIXEL
in vec3 vEyePosition;
in vec3 vEyeNormal;
#else
in vec3 vDiffuse;
in vec3 vSpecular;
#endif
in vec2 vTexCoord;

out vec4 fdphongColour;

void main() {
#if FDPHONG_MIXED_PER_PIXEL
  FdphongLit lit = fdphongLight(vEyePosition, vEyeNormal);
  fdphongColour = fdphongCombine(lit.diffuse, lit.specular, vTexCoord);
#else
  fdphongColour = fdphongCombine(vDiffuse, vSpecular, vTexCoord);
#endif
}
