// The one lighting function of fdphong. Phong (lighting per pixel), Gouraud (per base vertex) and
// subdivision (per generated vertex) all call fdphongLight(); they differ only in where it runs.
//
// Lighting is in eye space, linear RGB. The result is split in two so that a base-colour texture,
// which must be sampled per pixel, is applied the same way in every mode (fdphongCombine in
// output.glsl): colour = texture * lit.diffuse + lit.specular.
//
// Specialisation (shaders/README.md): fdphong's program assembly emits FDPHONG_LIGHT_SET(X), one
// X(index, type code, attenuates) per light, and FDPHONG_FLAGS. Then every light is its own
// straight-line code with constant type and attenuation, and the flag tests are constants: the
// compiler keeps only what this light set needs. Without them (a host using the GLSL alone, the
// CPU mirror) the same function runs on the block's light count, types and flags.

#include "frame.glsl"

struct FdphongLit {
  vec3 diffuse;   // ambient + sum of diffuse terms, before the base-colour texture
  vec3 specular;  // sum of specular terms
};

// Adds light i's terms at eye-space point p with unit normal n and unit direction to the eye v.
// With `type` and `attenuates` constant (a specialised program), only this light's kind of code
// is left: a point light without attenuation has no divide by its attenuation polynomial and no
// type test. The arithmetic is the same, in the same order, in every variant, so a specialised
// program's image is bit-identical to the general one's.
FdphongLit fdphongAddLight(FdphongLit lit, int i, int type, bool attenuates, vec3 p, vec3 n, vec3 v) {
  vec3 l;
  float factor = 1.0;
  if (type == FDPHONG_LIGHT_DIRECTIONAL) {
    l = -fdphongLights[i].direction.xyz;
  } else {
    vec3 toLight = fdphongLights[i].position.xyz - p;
    float d = length(toLight);
    l = d > 0.0 ? toLight / d : vec3(0.0, 0.0, 1.0);
    if (attenuates) {
      float k = fdphongLights[i].attenuation.x + d * (fdphongLights[i].attenuation.y + d * fdphongLights[i].attenuation.z);
      factor = k > 0.0 ? 1.0 / k : 1.0;
    }
    if (type == FDPHONG_LIGHT_SPOT) {
      // smooth falloff from the inner cone (colour.w) to the outer cone (direction.w)
      float outer = fdphongLights[i].direction.w;
      factor *= smoothstep(outer, max(fdphongLights[i].colour.w, outer + 1e-4), dot(-l, fdphongLights[i].direction.xyz));
    }
  }
  float ndotl = dot(n, l);
  if (ndotl > 0.0 && factor > 0.0) {  // a light behind the surface (or outside its cone) gives nothing
    vec3 colour = fdphongLights[i].colour.rgb * factor;
    lit.diffuse += colour * fdphongDiffuse.rgb * ndotl;
    float s;
    if (FDPHONG_HAS(FDPHONG_FLAG_BLINN)) {
      vec3 h = normalize(l + v);
      s = max(dot(n, h), 0.0);
    } else {
      vec3 r = reflect(-l, n);  // Phong reflection, as in the paper
      s = max(dot(r, v), 0.0);
    }
    lit.specular += colour * fdphongSpecular.rgb * pow(s, fdphongSpecular.a);
  }
  return lit;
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
  if (FDPHONG_HAS(FDPHONG_FLAG_TWO_SIDED) && dot(n, v) < 0.0) n = -n;
#ifdef FDPHONG_LIGHT_SET
#define FDPHONG_ADD_LIGHT(i, type, attenuates) lit = fdphongAddLight(lit, i, type, attenuates, p, n, v);
  FDPHONG_LIGHT_SET(FDPHONG_ADD_LIGHT)
#undef FDPHONG_ADD_LIGHT
#else
  int count = FDPHONG_LIGHTS_USED;
  for (int i = 0; i < count; ++i) {
    // every light attenuates here: (1, 0, 0), a light without, gives a factor of exactly 1
    lit = fdphongAddLight(lit, i, int(fdphongLights[i].position.w + 0.5), true, p, n, v);
  }
#endif
  return lit;
}
