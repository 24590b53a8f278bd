// Quadratic mode (the paper's references [8][9]): what is sampled at a triangle's corners and edge
// midpoints and interpolated quadratically between them. The diffuse light (ambient + the sum of
// the lights' diffuse terms) is one smooth function and is interpolated as it is, as Gouraud does
// linearly. The specular light is not: cos^shininess over a triangle larger than its highlight
// cannot be fitted by six values, so (as Barrera, Hast and Bengtsson do for the specular term) each
// light's cosine - R.V, or N.H with Blinn-Phong, which varies slowly - is interpolated, and the
// shininess power and the light's colour are applied per pixel, with its attenuation interpolated
// linearly. The terms come from the one lighting function (fdphongLightTerm, lighting.glsl).
#include "lighting.glsl"

// Lights carried per sample: the light count of a specialised program, else the most there can be.
#ifdef FDPHONG_LIGHT_COUNT
#define FDPHONG_QUADRATIC_LIGHTS (FDPHONG_LIGHT_COUNT > 0 ? FDPHONG_LIGHT_COUNT : 1)
#else
#define FDPHONG_QUADRATIC_LIGHTS FDPHONG_MAX_LIGHTS
#endif

// A triangle corner as quadratic.vert hands it to quadratic.geom: eye-space position and normal
// (not normalised: the midpoint takes the mean of two), clip position, texture coordinate, and the
// corner's sample (FdphongSample's members).
#define FDPHONG_QUADRATIC_CORNER FdphongCorner { vec3 position; vec3 normal; vec4 clip; vec2 texCoord; vec3 diffuse; float cosine[FDPHONG_QUADRATIC_LIGHTS]; float factor[FDPHONG_QUADRATIC_LIGHTS]; }

struct FdphongSample {
  vec3 diffuse;                             // ambient + diffuse terms, with the material's colour
  float cosine[FDPHONG_QUADRATIC_LIGHTS];   // per light: R.V or N.H where N.L > 0, clamped at 0; else 0
  float factor[FDPHONG_QUADRATIC_LIGHTS];   // per light: attenuation x spot cone
};

FdphongSample fdphongSampleLight(FdphongSample q, int i, int type, bool attenuates, vec3 p, FdphongView view) {
  FdphongTerm t = fdphongLightTerm(i, type, attenuates, p, view.n, view.v, view.nv);
  bool lit = t.nl > 0.0;
  if (lit) q.diffuse += fdphongLights[i].colour.rgb * t.factor * t.nl;
  q.cosine[i] = lit ? max(t.s, 0.0) : 0.0;
  q.factor[i] = t.factor;
  return q;
}

// The sample at eye-space point p with normal n (need not be unit: renormalised here).
FdphongSample fdphongSampleAt(vec3 p, vec3 n) {
  FdphongSample q;
  q.diffuse = vec3(0.0);
  for (int i = 0; i < FDPHONG_QUADRATIC_LIGHTS; ++i) {
    q.cosine[i] = 0.0;
    q.factor[i] = 0.0;
  }
  FdphongView view = fdphongViewAt(p, n);
#define FDPHONG_SAMPLE_LIGHT(i, type, attenuates) q = fdphongSampleLight(q, i, type, attenuates, p, view);
  FDPHONG_FOR_EACH_LIGHT(FDPHONG_SAMPLE_LIGHT)
#undef FDPHONG_SAMPLE_LIGHT
  q.diffuse = fdphongAmbient.rgb + q.diffuse * fdphongDiffuse.rgb;
  return q;
}
