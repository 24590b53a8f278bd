// Triangle filtering (paper Sec. III.B), decided once per patch in the control stage:
//   pre-culling  a back-facing patch is dropped whole (outer levels 0): one test, not one per
//                generated triangle;
//   pre-clipping a patch entirely outside one clip plane is dropped; every other patch's generated
//                triangles need no test from fdphong;
//   H-test and per-edge levels: see levels.glsl.
#include "frame.glsl"
#include "levels.glsl"

#define FDPHONG_PATCH_CULLED_BACK 0
#define FDPHONG_PATCH_CULLED_FRUSTUM 1
#define FDPHONG_PATCH_WHOLE 2
#define FDPHONG_PATCH_SUBDIVIDED 3

struct FdphongPatchDecision {
  vec3 outer;   // per-edge levels: edge 1-2, edge 2-0, edge 0-1 (gl_TessLevelOuter[0..2])
  float inner;
  int kind;     // FDPHONG_PATCH_*
};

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

// Orientation from clip-space x, y, w (2D homogeneous coordinates, Olano & Greer): the
// determinant is positive exactly when the triangle faces the eye (counter-clockwise front faces),
// whatever the signs of w, so a patch behind the eye or across the near plane is judged exactly.
bool fdphongBackFacing(vec4 a, vec4 b, vec4 c) {
  float det = dot(a.xyw, cross(b.xyw, c.xyw));
  return det <= 0.0;
}

// True when all three corners lie outside one clip plane (conservative: never drops a patch
// that has a visible part).
bool fdphongOutsideFrustum(vec4 a, vec4 b, vec4 c) {
  return (a.x > a.w && b.x > b.w && c.x > c.w) || (a.x < -a.w && b.x < -b.w && c.x < -c.w) ||
         (a.y > a.w && b.y > b.w && c.y > c.w) || (a.y < -a.w && b.y < -b.w && c.y < -c.w) ||
         (a.z > a.w && b.z > b.w && c.z > c.w) || (a.z < -a.w && b.z < -b.w && c.z < -c.w);
}

// `plain`: per corner, 1 when it belongs to a cluster drawn by the plain path this frame (0 without
// the cluster tier). An edge with both endpoints plain may be an edge of that cluster, which is
// drawn at level 1: it gets level 1 here too, in both patches that may share it (a function of the
// edge's endpoints only, so watertight whatever the CPU decided).
FdphongPatchDecision fdphongDecide(vec3 p0, vec3 p1, vec3 p2, vec3 n0, vec3 n1, vec3 n2, vec4 c0, vec4 c1,
                                   vec4 c2, vec3 plain) {
  FdphongPatchDecision d;
  d.kind = FDPHONG_PATCH_SUBDIVIDED;
#ifdef FDPHONG_CULL
  if (fdphongBackFacing(c0, c1, c2)) d.kind = FDPHONG_PATCH_CULLED_BACK;
#endif
#ifdef FDPHONG_CLIP
  if (d.kind == FDPHONG_PATCH_SUBDIVIDED && fdphongOutsideFrustum(c0, c1, c2)) d.kind = FDPHONG_PATCH_CULLED_FRUSTUM;
#endif
  if (d.kind != FDPHONG_PATCH_SUBDIVIDED) {
    d.outer = vec3(0.0);
    d.inner = 0.0;
  } else {
    // Each edge's level is a function of that edge's two endpoints only, symmetric in them, so
    // both patches sharing an edge agree and no T-junction appears.
    d.outer = vec3(fdphongEdgeLevel(p1, p2, n1, n2, c1, c2), fdphongEdgeLevel(p2, p0, n2, n0, c2, c0),
                   fdphongEdgeLevel(p0, p1, n0, n1, c0, c1));
    bvec3 flagged = greaterThan(plain, vec3(0.5));
    if (flagged.y && flagged.z) d.outer.x = 1.0;
    if (flagged.z && flagged.x) d.outer.y = 1.0;
    if (flagged.x && flagged.y) d.outer.z = 1.0;
#ifdef FDPHONG_ADAPTIVE
    // The triangle's own need already gates its specular term by the H-test bound.
    d.inner = max(max(d.outer.x, max(d.outer.y, d.outer.z)), fdphongTriangleLevel(p0, p1, p2, n0, n1, n2));
#elif defined(FDPHONG_HTEST)
    // Uniform level: the interior is subdivided when the triangle can hold a highlight, even one
    // that touches none of its edges.
    d.inner = fdphongHTest(p0, p1, p2, n0, n1, n2) ? float(min(fdphongCounts.y, fdphongCounts.w))
                                                    : max(d.outer.x, max(d.outer.y, d.outer.z));
#else
    d.inner = max(d.outer.x, max(d.outer.y, d.outer.z));
#endif
    if (d.outer == vec3(1.0) && d.inner <= 1.0) d.kind = FDPHONG_PATCH_WHOLE;
  }
#ifdef FDPHONG_STATS
  if (d.kind == FDPHONG_PATCH_CULLED_BACK) atomicCounterIncrement(fdphongStatCulledBack);
  else if (d.kind == FDPHONG_PATCH_CULLED_FRUSTUM) atomicCounterIncrement(fdphongStatCulledFrustum);
  else if (d.kind == FDPHONG_PATCH_WHOLE) atomicCounterIncrement(fdphongStatWhole);
  else atomicCounterIncrement(fdphongStatSubdivided);
#endif
  return d;
}
