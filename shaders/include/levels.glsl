// Tessellation levels. Uniform mode: every edge gets the configured level. Adaptive mode and the
// H-test arrive with the filtering work (FDPHONG_ADAPTIVE, FDPHONG_HTEST).
#include "frame.glsl"

float fdphongEdgeLevel(vec3 pa, vec3 pb, vec3 na, vec3 nb, vec4 ca, vec4 cb) {
  return float(fdphongCounts.y);
}

float fdphongInnerLevel(vec3 outer) { return max(outer.x, max(outer.y, outer.z)); }
