// The last step of every mode: base-colour texture, then the output encoding.
// Output is linear RGB unless the sRGB flag is set, in which case it is encoded here, after
// interpolation, identically in every mode. Alpha is 1: fdphong renders clear to alpha 0, so alpha
// marks coverage for the error metrics.

#include "frame.glsl"

uniform sampler2D fdphongBaseColour;

vec3 fdphongEncode(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  if (FDPHONG_HAS(FDPHONG_FLAG_SRGB))
    c = mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
  return c;
}

vec4 fdphongCombine(vec3 diffuse, vec3 specular, vec2 uv) {
  vec3 base = vec3(1.0);
  if (FDPHONG_HAS(FDPHONG_FLAG_TEXTURE)) base = texture(fdphongBaseColour, uv).rgb;
  vec3 c = base * diffuse + specular;
#ifdef FDPHONG_TINT
  // Config::tintByPath: the colour of the path that drew this program's triangles.
  c = mix(clamp(c, 0.0, 1.0), FDPHONG_TINT, 0.45);
#endif
#ifdef FDPHONG_MARK_NONFINITE
  // Test builds: a NaN or Inf anywhere shows as magenta instead of whatever the driver makes of it.
  if (any(isnan(c)) || any(isinf(c))) return vec4(1.0, 0.0, 1.0, 1.0);
#endif
  return vec4(fdphongEncode(c), 1.0);
}
