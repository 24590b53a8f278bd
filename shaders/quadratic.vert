// Quadratic mode, vertex stage: the corner's sample (include/quadratic.glsl), shared by every
// triangle around the vertex, and what the geometry stage needs for the edge midpoints.
#include "include/quadratic.glsl"

#include "include/attributes.glsl"

out FdphongCorner {
  vec3 position;  // eye space
  vec3 normal;    // eye space, not normalised (the midpoint takes the mean of two)
  vec4 clip;
  vec2 texCoord;
  vec3 diffuse;
  float cosine[FDPHONG_QUADRATIC_LIGHTS];
  float factor[FDPHONG_QUADRATIC_LIGHTS];
} corner;

void main() {
  vec3 p = fdphongEyePosition(fdphongPosition);
  vec3 n = fdphongEyeNormal();
  FdphongSample q = fdphongSampleAt(p, n);
  corner.position = p;
  corner.normal = n;
  corner.clip = fdphongTestOffset(fdphongClipPosition(p));
  corner.texCoord = fdphongTexCoord;
  corner.diffuse = q.diffuse;
  corner.cosine = q.cosine;
  corner.factor = q.factor;
  gl_Position = corner.clip;
}
