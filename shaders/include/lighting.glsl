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
// compiler keeps only what this light set needs. The arithmetic is the same in every variant, in
// the same order, so a specialised program renders the general one's image bit for bit. Without them (a host using the GLSL alone, the
// CPU mirror) the same function runs on the block's light count, types and flags.

#include "frame.glsl"

struct FdphongLit {
  vec3 diffuse;   // ambient + sum of diffuse terms, before the base-colour texture
  vec3 specular;  // sum of specular terms
};

// Light i at eye-space point p with unit normal n, unit direction to the eye v and nv = N.V: its
// attenuation and cone factor, N.L, and (where N.L > 0) the cosine the shininess raises, R.V or
// N.H. With `type` and `attenuates` constant (a specialised program) only this light's kind of code
// is left: a point light without attenuation costs one inversesqrt, no square root, no divide.
struct FdphongTerm {
  float factor;  // attenuation x spot cone
  float nl;      // N.L; <= 0: the light is behind the surface and gives nothing
  float s;       // R.V (Phong) or N.H (Blinn-Phong), where nl > 0; else 0
};

FdphongTerm fdphongLightTerm(int i, int type, bool attenuates, vec3 p, vec3 n, vec3 v, float nv) {
  FdphongTerm t;
  vec3 l;
  t.factor = 1.0;
  if (type == FDPHONG_LIGHT_DIRECTIONAL) {
    l = -fdphongLights[i].direction.xyz;
  } else {
    vec3 toLight = fdphongLights[i].position.xyz - p;
    float dd = dot(toLight, toLight);
    float inverse = inversesqrt(dd);
    l = dd > 0.0 ? toLight * inverse : vec3(0.0, 0.0, 1.0);
    if (attenuates) {
      float d = dd > 0.0 ? dd * inverse : 0.0;
      vec3 a = fdphongLights[i].attenuation.xyz;
      float k = a.x + d * (a.y + d * a.z);
      t.factor = k > 0.0 ? 1.0 / k : 1.0;
    }
    if (type == FDPHONG_LIGHT_SPOT) {
      // smooth falloff from the inner cone (colour.w) to the outer cone (direction.w)
      float outer = fdphongLights[i].direction.w;
      t.factor *= smoothstep(outer, max(fdphongLights[i].colour.w, outer + 1e-4), -dot(l, fdphongLights[i].direction.xyz));
    }
  }
  t.nl = dot(n, l);
  t.s = 0.0;
  if (t.nl > 0.0) {
    if (FDPHONG_HAS(FDPHONG_FLAG_BLINN)) {
      vec3 h = l + v;  // N.H, H = normalize(L + V): the normalisation is one scalar
      t.s = (t.nl + nv) * inversesqrt(max(dot(h, h), 1e-30));
    } else {
      t.s = 2.0 * t.nl * nv - dot(l, v);  // R.V, R = reflect(-L, N): the paper's Phong term
    }
  }
  return t;
}

// Adds light i's intensities at p (fdphongLightTerm's arguments): the sums of colour x factor x N.L
// and of colour x factor x (R.V)^shininess, to which the material's diffuse and specular colours
// are applied once, after the last light.
FdphongLit fdphongAddLight(FdphongLit sum, int i, int type, bool attenuates, vec3 p, vec3 n, vec3 v, float nv) {
  FdphongTerm t = fdphongLightTerm(i, type, attenuates, p, n, v, nv);
  if (t.nl > 0.0) {  // a light behind the surface gives nothing
    vec3 colour = fdphongLights[i].colour.rgb * t.factor;
    sum.diffuse += colour * t.nl;
    sum.specular += colour * pow(max(t.s, 0.0), fdphongSpecular.a);
  }
  return sum;
}

// FDPHONG_FOR_EACH_LIGHT(APPLY): APPLY(index, type code, attenuates) once per light, each
// expanding to one statement. In a specialised program: FDPHONG_LIGHT_SET's constants. Otherwise a
// loop over the block's lights, reading each one's type and whether it attenuates (fdphong packs a
// light without attenuation as (1, 0, 0), its constant folded into the colour).
#ifdef FDPHONG_LIGHT_SET
#define FDPHONG_FOR_EACH_LIGHT(APPLY) FDPHONG_LIGHT_SET(APPLY)
#else
#define FDPHONG_FOR_EACH_LIGHT(APPLY) for (int fdphongLightIndex = 0; fdphongLightIndex < FDPHONG_LIGHTS_USED; ++fdphongLightIndex) APPLY(fdphongLightIndex, int(fdphongLights[fdphongLightIndex].position.w + 0.5), fdphongLights[fdphongLightIndex].attenuation.xyz != vec3(1.0, 0.0, 0.0))
#endif

// The unit normal, the unit direction to the eye and N.V at eye-space point p with normal n (need
// not be unit), the normal turned towards the eye for a two-sided material. A zero or NaN normal
// makes every N.L zero or NaN, which adds no light: ambient only, never NaN, and no early return
// (a branch around the whole light loop).
struct FdphongView {
  vec3 n, v;
  float nv;
};

FdphongView fdphongViewAt(vec3 p, vec3 n) {
  FdphongView s;
  s.n = n * inversesqrt(max(dot(n, n), 1e-30));
  float pp = dot(p, p);
  s.v = pp > 0.0 ? -p * inversesqrt(pp) : vec3(0.0, 0.0, 1.0);  // to the eye
  s.nv = dot(s.n, s.v);
  if (FDPHONG_HAS(FDPHONG_FLAG_TWO_SIDED) && s.nv < 0.0) {
    s.n = -s.n;
    s.nv = -s.nv;
  }
  return s;
}

// Lights eye-space point `p` with normal `n` (need not be unit; a zero normal gets ambient only).
FdphongLit fdphongLight(vec3 p, vec3 n) {
  FdphongLit lit;
  lit.diffuse = fdphongAmbient.rgb;
  lit.specular = vec3(0.0);
  FdphongView view = fdphongViewAt(p, n);
  n = view.n;
  vec3 v = view.v;
  float nv = view.nv;
  FdphongLit sum;
  sum.diffuse = vec3(0.0);
  sum.specular = vec3(0.0);
#define FDPHONG_ADD_LIGHT(i, type, attenuates) sum = fdphongAddLight(sum, i, type, attenuates, p, n, v, nv);
  FDPHONG_FOR_EACH_LIGHT(FDPHONG_ADD_LIGHT)
#undef FDPHONG_ADD_LIGHT
  lit.diffuse += sum.diffuse * fdphongDiffuse.rgb;
  lit.specular = sum.specular * fdphongSpecular.rgb;
  return lit;
}

// What a vertex stage hands the rasteriser (Gouraud, and subdivision's generated vertices). Without
// a base-colour texture nothing multiplies the diffuse term alone, so the two terms are added here
// and interpolated as one colour: in a specialised program the specular output is the constant 0,
// which the linker removes, leaving one varying instead of two. (Capture keeps them apart.)
FdphongLit fdphongVertexColour(FdphongLit lit) {
#ifndef FDPHONG_CAPTURE
  if (!FDPHONG_HAS(FDPHONG_FLAG_TEXTURE)) {
    lit.diffuse += lit.specular;
    lit.specular = vec3(0.0);
  }
#endif
  return lit;
}
