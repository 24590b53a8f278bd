// Quadratic mode, fragment stage: the quadratic of quadratic.geom for the diffuse light and for
// each light's cosine, then the cosine's shininess power and the light's colour (quadratic.glsl).
#include "include/quadratic.glsl"
#include "include/output.glsl"

in vec2 vTexCoord;
in vec3 vBarycentric;
in vec3 vDiffuse;
in float vCosine[FDPHONG_QUADRATIC_LIGHTS];
in float vFactor[FDPHONG_QUADRATIC_LIGHTS];
flat in vec3 vBulgeDiffuse[3];
flat in float vBulgeCosine[3 * FDPHONG_QUADRATIC_LIGHTS];

out vec4 fdphongColour;

void main() {
  vec3 b = vBarycentric;
  vec3 w = vec3(b.x * b.y, b.y * b.z, b.z * b.x);  // the weights of edges 0-1, 1-2, 2-0
  // The quadratic can undershoot between its samples: no negative light.
  vec3 diffuse = max(vDiffuse + w.x * vBulgeDiffuse[0] + w.y * vBulgeDiffuse[1] + w.z * vBulgeDiffuse[2], vec3(0.0));
  vec3 specular = vec3(0.0);
  int count = FDPHONG_LIGHTS_USED;
  for (int k = 0; k < count; ++k) {
    float c = vCosine[k] + w.x * vBulgeCosine[3 * k] + w.y * vBulgeCosine[3 * k + 1] + w.z * vBulgeCosine[3 * k + 2];
    specular += fdphongLights[k].colour.rgb * vFactor[k] * pow(clamp(c, 0.0, 1.0), fdphongSpecular.a);
  }
  fdphongColour = fdphongCombine(diffuse, specular * fdphongSpecular.rgb, vTexCoord);
}
