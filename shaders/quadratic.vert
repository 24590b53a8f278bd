// Quadratic mode, vertex stage: the corner's sample (include/quadratic.glsl), shared by every
// triangle around the vertex, and what the geometry stage needs for the edge midpoints.
#include "include/quadratic.glsl"

#include "include/attributes.glsl"

out FDPHONG_QUADRATIC_CORNER corner;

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
