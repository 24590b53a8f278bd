// The one lighting function of fdphong. Phong (lighting per pixel), Gouraud (per base vertex) and
// subdivision (per generated vertex) all call fdphongLight(); they differ only in where it runs.
//
// Lighting is in eye space, linear RGB. The result is split in two so that a base-colour texture,
// which must be sampled per pixel, is applied the same way in every mode (fdphongCombine in
// output.glsl): colour = texture * lit.diffuse + lit.specular.

#include "frame.glsl"

struct FdphongLit {
  vec3 diffuse;   // ambient + sum of diffuse terms, before the base-colour texture
  vec3 specular;  // sum of specular terms
};

// Attenuation and cone factor of light `i` at eye-space point `p`; `l` is the unit vector to the light.
float fdphongLightFactor(int i, vec3 p, out vec3 l) {
  FdphongLight light = fdphongLights[i];
  int type = int(light.position.w + 0.5);
  if (type == FDPHONG_LIGHT_DIRECTIONAL) {
    l = -light.direction.xyz;
    return 1.0;
  }
  vec3 toLight = light.position.xyz - p;
  float d = length(toLight);
  l = d > 0.0 ? toLight / d : vec3(0.0, 0.0, 1.0);
  float k = light.attenuation.x + d * (light.attenuation.y + d * light.attenuation.z);
  float factor = k > 0.0 ? 1.0 / k : 1.0;
  if (type == FDPHONG_LIGHT_SPOT) {
    float c = dot(-l, light.direction.xyz);
    // smooth falloff from the inner cone (colour.w) to the outer cone (direction.w)
    factor *= smoothstep(light.direction.w, max(light.colour.w, light.direction.w + 1e-4), c);
  }
  return factor;
}

// Lights eye-space point `p` with normal `n` (need not be unit; a zero normal gets ambient only).
FdphongLit fdphongLight(vec3 p, vec3 n) {
  FdphongLit lit;
  lit.diffuse = fdphongAmbient.rgb;
  lit.specular = vec3(0.0);
  float nn = dot(n, n);
  if (!(nn > 1e-30)) return lit;  // zero or NaN normal: ambient only, never NaN
  n *= inversesqrt(nn);
  float pp = dot(p, p);
  vec3 v = pp > 0.0 ? -p * inversesqrt(pp) : vec3(0.0, 0.0, 1.0);  // to the eye
  if ((fdphongCounts.z & FDPHONG_FLAG_TWO_SIDED) != 0 && dot(n, v) < 0.0) n = -n;
  float shininess = fdphongSpecular.a;
  bool blinn = (fdphongCounts.z & FDPHONG_FLAG_BLINN) != 0;
  int count = min(fdphongCounts.x, FDPHONG_MAX_LIGHTS);
  for (int i = 0; i < count; ++i) {
    vec3 l;
    float factor = fdphongLightFactor(i, p, l);
    float ndotl = dot(n, l);
    if (ndotl <= 0.0 || factor <= 0.0) continue;
    vec3 colour = fdphongLights[i].colour.rgb * factor;
    lit.diffuse += colour * fdphongDiffuse.rgb * ndotl;
    float s;
    if (blinn) {
      vec3 h = normalize(l + v);
      s = max(dot(n, h), 0.0);
    } else {
      vec3 r = reflect(-l, n);  // Phong reflection, as in the paper
      s = max(dot(r, v), 0.0);
    }
    lit.specular += colour * fdphongSpecular.rgb * pow(s, shininess);
  }
  return lit;
}
