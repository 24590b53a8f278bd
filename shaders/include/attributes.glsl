// The vertex attributes every vertex stage reads, bound to Config::locations before linking
// (subdivision.vert also reads fdphongPlain, the cluster tier's per-vertex flag, and
// fdphongCreaseA/B, the creases' attributes).
#include "frame.glsl"

in vec3 fdphongPosition;
in vec3 fdphongNormal;
in vec2 fdphongTexCoord;

// A normal in eye space (not normalised): every normal of the mesh by this one expression, so a
// crease's partner normal (subdivision.vert) comes out bit-equal to that side's own.
vec3 fdphongEyeNormalOf(vec3 n) { return mat3(fdphongNormalMatrix) * n; }
// The vertex's normal in eye space (not normalised).
vec3 fdphongEyeNormal() { return fdphongEyeNormalOf(fdphongNormal); }
