// The vertex attributes every vertex stage reads, bound to Config::locations before linking
// (subdivision.vert also reads fdphongPlain, the cluster tier's per-vertex flag).
#include "frame.glsl"

in vec3 fdphongPosition;
in vec3 fdphongNormal;
in vec2 fdphongTexCoord;

// The vertex's normal in eye space (not normalised).
vec3 fdphongEyeNormal() { return mat3(fdphongNormalMatrix) * fdphongNormal; }
