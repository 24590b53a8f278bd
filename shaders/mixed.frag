// Mixed mode, fragment stage: the lighting function per pixel on the triangles that may hold a
// highlight, the vertices' interpolated colour on the others (mixed.geom decides).
#include "include/lighting.glsl"
#include "include/output.glsl"

in vec3 vEyePosition;
in vec3 vEyeNormal;
in vec3 vDiffuse;
in vec3 vSpecular;
in vec2 vTexCoord;
flat in int vPerPixel;

out vec4 fdphongColour;

void main() {
  if (vPerPixel != 0) {
    FdphongLit lit = fdphongLight(vEyePosition, vEyeNormal);
    fdphongColour = fdphongCombine(lit.diffuse, lit.specular, vTexCoord);
  } else {
    fdphongColour = fdphongCombine(vDiffuse, vSpecular, vTexCoord);
  }
}
