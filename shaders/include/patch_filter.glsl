// Triangle filtering (paper Sec. III.B), decided once per patch in the control stage:
//   pre-culling  a back-facing patch is dropped whole (outer levels 0): one test, not one per
//                generated triangle;
//   pre-clipping a patch entirely outside one clip plane is dropped; every other patch's generated
//                triangles need no test from fdphong;
//   H-test and per-edge levels: see levels.glsl.
#include "frame.glsl"
#ifdef FDPHONG_ADAPTIVE
#define FDPHONG_SAMPLED_NEEDS
#endif
#include "levels.glsl"
#include "sampled_needs.glsl"

#define FDPHONG_PATCH_CULLED_BACK 0
#define FDPHONG_PATCH_CULLED_FRUSTUM 1
#define FDPHONG_PATCH_WHOLE 2
#define FDPHONG_PATCH_SUBDIVIDED 3

#ifdef FDPHONG_STATS
// The binding point is the renderer's Config::atomicCounterBinding, passed as a define (a host
// that keeps its own counters at binding 0 must find them untouched).
#ifndef FDPHONG_ATOMIC_COUNTER_BINDING
#define FDPHONG_ATOMIC_COUNTER_BINDING 0
#endif
layout(binding = FDPHONG_ATOMIC_COUNTER_BINDING, offset = 0) uniform atomic_uint fdphongStatCulledBack;
layout(binding = FDPHONG_ATOMIC_COUNTER_BINDING, offset = 4) uniform atomic_uint fdphongStatCulledFrustum;
layout(binding = FDPHONG_ATOMIC_COUNTER_BINDING, offset = 8) uniform atomic_uint fdphongStatWhole;
layout(binding = FDPHONG_ATOMIC_COUNTER_BINDING, offset = 12) uniform atomic_uint fdphongStatSubdivided;
#endif

// Back-facing beyond doubt, so the control stage (and the geometry stages of mixed and quadratic
// mode) never drops a patch the rasteriser would draw. The rasteriser decides a triangle's facing
// from its window-space area after snapping the vertices to its sub-pixel grid (GL 4.6 section
// 14.6.1; at least 4 sub-pixel bits, section 14.5): snapping moves each vertex by at most half a
// step, 1/32 pixel, in x and in y, which changes twice the area by at most sqrt(2)/32 of the
// perimeter. A patch is culled here only when twice its area is below minus a sixteenth of its
// perimeter (in pixels), so the rasteriser would cull it too, whatever its rounding; the patches
// this keeps are the nearly edge-on ones, and the rasteriser (culling per generated triangle, as it
// culls the base triangle for per-pixel Phong) decides them. A patch with a corner at or behind the
// eye (w <= 0) has no window-space area before clipping: there the orientation of its clip-space
// x, y, w (2D homogeneous coordinates, Olano & Greer: positive exactly when it faces the eye,
// whatever the signs of w) decides, culled only when negative by more than 1e-5 of its scale
// (float rounding of the determinant is about 1e-6 of it).
bool fdphongBackFacing(vec4 a, vec4 b, vec4 c) {
  if (a.w <= 0.0 || b.w <= 0.0 || c.w <= 0.0)
    return dot(a.xyw, cross(b.xyw, c.xyw)) < -1e-5 * length(a.xyw) * length(b.xyw) * length(c.xyw);
  vec2 halfViewport = 0.5 * fdphongViewport.zw;
  vec2 pa = a.xy / a.w * halfViewport, pb = b.xy / b.w * halfViewport, pc = c.xy / c.w * halfViewport;
  vec2 ab = pb - pa, ac = pc - pa;
  float twiceArea = ab.x * ac.y - ab.y * ac.x;
  // (the perimeter only where the area is negative at all: most kept patches face the eye)
  return twiceArea < 0.0 && twiceArea < -(length(ab) + length(ac) + length(pc - pb)) / 16.0;
}

// True when all three corners lie outside one clip plane (conservative: never drops a patch
// that has a visible part).
bool fdphongOutsideFrustum(vec4 a, vec4 b, vec4 c) {
  return (a.x > a.w && b.x > b.w && c.x > c.w) || (a.x < -a.w && b.x < -b.w && c.x < -c.w) ||
         (a.y > a.w && b.y > b.w && c.y > c.w) || (a.y < -a.w && b.y < -b.w && c.y < -c.w) ||
         (a.z > a.w && b.z > b.w && c.z > c.w) || (a.z < -a.w && b.z < -b.w && c.z < -c.w);
}

// The patch's fate from its corners alone, the same in every invocation: culled (back-facing or
// outside the frustum) or FDPHONG_PATCH_SUBDIVIDED (to be decided by its levels).
int fdphongCullKind(vec4 c0, vec4 c1, vec4 c2) {
#ifdef FDPHONG_CULL
  if (fdphongBackFacing(c0, c1, c2)) return FDPHONG_PATCH_CULLED_BACK;
#endif
#ifdef FDPHONG_CLIP
  if (fdphongOutsideFrustum(c0, c1, c2)) return FDPHONG_PATCH_CULLED_FRUSTUM;
#endif
  return FDPHONG_PATCH_SUBDIVIDED;
}

// The level of the edge a-b of a patch that is not culled. Each edge's level is a function of that
// edge's two endpoints only, symmetric in them, so both patches sharing an edge agree and no
// T-junction appears. `plain`: both endpoints belong to clusters the cluster tier draws by the plain
// path this frame (always false without the tier): the edge may be an edge of such a cluster, which
// is drawn at level 1, so it gets level 1 here too, in both patches that may share it (again a
// function of the edge's endpoints only, so watertight whatever the CPU decided).
float fdphongPatchEdgeLevel(vec3 pa, vec3 pb, vec3 na, vec3 nb, vec4 ca, vec4 cb, bool plain) {
  return plain ? 1.0 : fdphongEdgeLevel(pa, pb, na, nb, ca, cb);
}

// The inner level of a patch with outer levels `outer` (edge 1-2, edge 2-0, edge 0-1) and the
// interior's need over all lights `need` (fdphongTriangleNeed; unused without adaptive levels or
// the H-test).
float fdphongInnerLevel(vec3 outer, float need, vec3 p0, vec3 p1, vec3 p2) {
  float edges = max(outer.x, max(outer.y, outer.z));
#ifdef FDPHONG_ADAPTIVE
  // The triangle's own need already gates its specular term by the H-test bound.
  return max(edges, fdphongTriangleLevelOfNeed(need, p0, p1, p2));
#elif defined(FDPHONG_HTEST)
  // Uniform level: the interior is subdivided to the level when the triangle can hold a highlight,
  // even one that touches none of its edges, and else as far as its diffuse term needs (capped by
  // the level and the screen size of its longest edge).
  float level = float(min(fdphongCounts.y, fdphongCounts.w));
  if (need >= 1e30) return level;
  float screen = max(max(fdphongScreenSegments(p0, p1), fdphongScreenSegments(p1, p2)), fdphongScreenSegments(p2, p0));
  float diffuse = need * float(fdphongCounts.y) / FDPHONG_UNIFORM_DIFFUSE_LEVEL;  // levels.glsl
  return max(edges, clamp(ceil(min(diffuse, max(screen, 1.0))), 1.0, level));
#else
  return edges;
#endif
}

// What the patch became, for Stats (FDPHONG_STATS): one count per patch.
void fdphongCountPatch(int cullKind, vec3 outer, float inner) {
#ifdef FDPHONG_STATS
  if (cullKind == FDPHONG_PATCH_CULLED_BACK) atomicCounterIncrement(fdphongStatCulledBack);
  else if (cullKind == FDPHONG_PATCH_CULLED_FRUSTUM) atomicCounterIncrement(fdphongStatCulledFrustum);
  else if (outer == vec3(1.0) && inner <= 1.0) atomicCounterIncrement(fdphongStatWhole);
  else atomicCounterIncrement(fdphongStatSubdivided);
#endif
}
