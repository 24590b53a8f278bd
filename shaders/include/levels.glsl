// Per-edge tessellation levels and the H-test, for the control stage (paper Sec. III.B).
//
// Watertightness rule: every decision that touches an edge is a function of that edge's two
// endpoints only, and symmetric in them: the endpoints are first put in the canonical order of
// recovery (fdphongBefore on clip position), so both patches sharing the edge run the very same
// arithmetic on the very same values and agree bit for bit, FMA contraction or not.
//
// H-test (after Harrison, Mitchell & Watt): a conservative bound on the specular term anywhere on
// an edge or triangle. Normals interpolated over it lie in a cone around their normalised sum; so
// do the directions to a point light and to the eye (the eye is the origin in eye space).
// Reflecting L about N moves R by twice the angle N moves and by as much as L moves, so
//     angle(R, V) >= angle(R0, V0) - 2 rN - rL - rV,
// with R0, V0 from the cone axes: cos of that angle, to the power of the shininess, times the
// light's largest specular colour and attenuation, bounds the term. No point whose specular term
// exceeds the threshold is missed (tests/gl/filter_test.cpp checks this against dense sampling).
#include "frame.glsl"
#include "forward_difference.glsl"

// The bounds' constants. The cluster tier's CPU bounds (src/shading/clusters.cpp) compile this file
// as C++ and take them, and the functions below, from here.
#define FDPHONG_CONE_SLACK 2e-3  // radians added to every cone: covers acos/normalise rounding
#define FDPHONG_WIDE_CONE 1.5    // a cone radius from which a cone bounds nothing useful
#ifndef FDPHONG_SPECULAR_CALIBRATION
#define FDPHONG_SPECULAR_CALIBRATION 0.25
#endif

struct FdphongCone {
  vec3 axis;
  float radius;  // radians; >= FDPHONG_WIDE_CONE means "no useful bound"
};

FdphongCone fdphongCone2(vec3 a, vec3 b) {
  FdphongCone c;
  float la = length(a), lb = length(b);
  if (!(la > 0.0) || !(lb > 0.0)) { c.axis = vec3(0.0, 0.0, 1.0); c.radius = 4.0; return c; }
  a /= la; b /= lb;
  vec3 s = a + b;
  float ls = length(s);
  if (!(ls > 1e-6)) { c.axis = a; c.radius = 4.0; return c; }
  c.axis = s / ls;
  // Two unit vectors: the bisector is exactly half their angle from each (one acos, not two).
  c.radius = 0.5 * acos(clamp(dot(a, b), -1.0, 1.0)) + FDPHONG_CONE_SLACK;
  return c;
}

FdphongCone fdphongCone3(vec3 a, vec3 b, vec3 d) {
  FdphongCone c;
  float la = length(a), lb = length(b), ld = length(d);
  if (!(la > 0.0) || !(lb > 0.0) || !(ld > 0.0)) { c.axis = vec3(0.0, 0.0, 1.0); c.radius = 4.0; return c; }
  a /= la; b /= lb; d /= ld;
  vec3 s = a + b + d;
  float ls = length(s);
  if (!(ls > 1e-6)) { c.axis = a; c.radius = 4.0; return c; }
  c.axis = s / ls;
  c.radius = max(max(acos(clamp(dot(c.axis, a), -1.0, 1.0)), acos(clamp(dot(c.axis, b), -1.0, 1.0))),
                 acos(clamp(dot(c.axis, d), -1.0, 1.0))) + FDPHONG_CONE_SLACK;
  return c;
}

// Upper bound of light i's attenuation and cone factor over points within `radius` of `centre`.
float fdphongFactorBound(int i, vec3 centre, float radius) {
  FdphongLight light = fdphongLights[i];
  if (int(light.position.w + 0.5) == FDPHONG_LIGHT_DIRECTIONAL) return 1.0;
  float d = max(length(light.position.xyz - centre) - radius, 0.0);
  float k = light.attenuation.x + d * (light.attenuation.y + d * light.attenuation.z);
  return k > 0.0 ? 1.0 / k : 1e30;
}

// The bound on light i's specular term (0..) and the angular variation of R against V over the
// set of points with normal cone `n`, light-direction cone `l`, view cone `v`.
struct FdphongSpecularBound {
  float peak;       // >= the specular term anywhere (specular colour x light colour x factor x cos^s)
  float variation;  // radians: 2 rN + rL + rV, how far the reflected direction swings
};

FdphongSpecularBound fdphongBoundSpecular(int i, FdphongCone n, FdphongCone l, FdphongCone v, float factor) {
  FdphongSpecularBound b;
  b.variation = 2.0 * n.radius + l.radius + v.radius;
  float strength = max(max(fdphongLights[i].colour.r * fdphongSpecular.r, fdphongLights[i].colour.g * fdphongSpecular.g),
                       fdphongLights[i].colour.b * fdphongSpecular.b) * factor;
  float cosine = 1.0;
  if (n.radius < FDPHONG_WIDE_CONE && l.radius < FDPHONG_WIDE_CONE && v.radius < FDPHONG_WIDE_CONE) {
    float angle;
    if (FDPHONG_HAS(FDPHONG_FLAG_BLINN)) {
      // N.H: H is the bisector of L and V, which moves by no more than rL + rV while L and V stay
      // within 120 degrees of each other.
      vec3 h = l.axis + v.axis;
      float between = acos(clamp(dot(l.axis, v.axis), -1.0, 1.0)) + l.radius + v.radius;
      angle = (between < 2.09 && length(h) > 1e-6)
                  ? acos(clamp(dot(n.axis, normalize(h)), -1.0, 1.0)) - n.radius - l.radius - v.radius
                  : 0.0;
    } else {
      vec3 r = reflect(-l.axis, n.axis);
      angle = acos(clamp(dot(r, v.axis), -1.0, 1.0)) - b.variation;
    }
    cosine = angle <= 0.0 ? 1.0 : angle >= 1.5707963 ? 0.0 : cos(angle);
  }
  b.peak = strength * pow(cosine, fdphongSpecular.a);
  return b;
}

// Light directions (towards the light) at points a and b; directional lights give one direction.
vec3 fdphongToLight(int i, vec3 p) {
  FdphongLight light = fdphongLights[i];
  return int(light.position.w + 0.5) == FDPHONG_LIGHT_DIRECTIONAL ? -light.direction.xyz : light.position.xyz - p;
}

// Whether every normal of cone `n` faces away from every direction of cone `l` (N.L <= 0 throughout:
// Gouraud and Phong both add nothing).
bool fdphongFacesAway(FdphongCone n, FdphongCone l) {
  return n.radius < FDPHONG_WIDE_CONE && l.radius < FDPHONG_WIDE_CONE &&
         acos(clamp(dot(n.axis, l.axis), -1.0, 1.0)) - n.radius - l.radius >= 1.5717963;
}

// Diffuse need: Gouraud interpolation of N.L (curvature at most 1 in the angle) over the swing of
// normals within `nRadius` and light directions within `lRadius` errs by (h^2 / 8) x diffuse x light
// colour.
float fdphongDiffuseSegmentsOver(int i, float nRadius, float lRadius, float factor) {
  float strength = max(max(fdphongLights[i].colour.r * fdphongDiffuse.r, fdphongLights[i].colour.g * fdphongDiffuse.g),
                       fdphongLights[i].colour.b * fdphongDiffuse.b) * min(factor, 1e6);
  float errorTarget = max(fdphongTessParams.y, 1e-3) / 255.0;
  // cone radii are half-spreads: the angle itself swings over twice their sum
  return 2.0 * (min(nRadius, 3.2) + min(lRadius, 3.2)) * sqrt(strength / (8.0 * errorTarget));
}

// The diffuse need over cones `n` and `l`: none where the region faces away from the light, unless
// the material is two-sided (its normals turn towards the eye).
float fdphongDiffuseSegments(int i, FdphongCone n, FdphongCone l, float factor) {
  if (!FDPHONG_HAS(FDPHONG_FLAG_TWO_SIDED) && fdphongFacesAway(n, l)) return 0.0;
  return fdphongDiffuseSegmentsOver(i, n.radius, l.radius, factor);
}

float fdphongSegments(FdphongSpecularBound s) {
  // Gouraud interpolation of cos^s over steps of h radians errs by about h^2 / 8 * s * peak
  // (the curvature of cos^s is at most s): n steps over the variation keep it under the target.
  float errorTarget = max(fdphongTessParams.y, 1e-3) / 255.0;
  // swing = 2 x half-spreads. The bound is for the worst point of the edge, at the peak of the
  // highlight; a highlight covers few pixels, so the RMS error over covered pixels (what the
  // error target means) is far lower: FDPHONG_SPECULAR_CALIBRATION, measured on the builtin scenes
  // (docs/paper-mapping.md), scales the bound to it.
  return FDPHONG_SPECULAR_CALIBRATION * 2.0 * s.variation * sqrt(fdphongSpecular.a * s.peak / (8.0 * errorTarget));
}

// Screen-space cap: the edge's bounding sphere (centre = midpoint, diameter = length) projected,
// divided by the target pixels per generated edge (OpenSubdiv's rule).
float fdphongScreenSegments(vec3 pa, vec3 pb) {
  vec3 centre = 0.5 * (pa + pb);
  float diameter = length(pa - pb);
  float depth = -centre.z;
  if (depth <= diameter) return 1e30;  // at or around the eye: no cap
  float pixels = diameter * fdphongProjection[1][1] * 0.5 * fdphongViewport.w / depth;
  return pixels / max(fdphongTessParams.x, 0.5);
}

// The region a level or an H-test is asked about: an edge (two corners) or a triangle (three), with
// the cones of its normals and of its directions to the eye, and a sphere around it (for the
// lights' attenuation). Edges use the two-vector cone, whose half-angle rule is exact for them.
struct FdphongRegion {
  vec3 p0, p1, p2;  // eye-space corners; p2 only for a triangle
  bool edge;
  FdphongCone n, v;
  vec3 centre;
  float radius;
};

FdphongRegion fdphongEdgeRegion(vec3 pa, vec3 pb, vec3 na, vec3 nb) {
  FdphongRegion r;
  r.p0 = pa; r.p1 = pb; r.p2 = pb;
  r.edge = true;
  r.n = fdphongCone2(na, nb);
  r.v = fdphongCone2(-pa, -pb);
  r.centre = 0.5 * (pa + pb);
  r.radius = 0.5 * length(pa - pb);
  return r;
}

FdphongRegion fdphongTriangleRegion(vec3 p0, vec3 p1, vec3 p2, vec3 n0, vec3 n1, vec3 n2) {
  FdphongRegion r;
  r.p0 = p0; r.p1 = p1; r.p2 = p2;
  r.edge = false;
  r.n = fdphongCone3(n0, n1, n2);
  r.v = fdphongCone3(-p0, -p1, -p2);
  r.centre = (p0 + p1 + p2) / 3.0;
  r.radius = max(max(length(p0 - r.centre), length(p1 - r.centre)), length(p2 - r.centre));
  return r;
}

// The cone of directions from the region to light i.
FdphongCone fdphongLightCone(FdphongRegion r, int i) {
  vec3 a = fdphongToLight(i, r.p0), b = fdphongToLight(i, r.p1);
  return r.edge ? fdphongCone2(a, b) : fdphongCone3(a, b, fdphongToLight(i, r.p2));
}

// What the lights ask of a region, in the one light loop of the control stage.
struct FdphongNeed {
  bool highlight;  // some light's specular bound reaches the H-test threshold
  float segments;  // >= 1: the segments the diffuse terms need (fdphongSegmentsOf adds the
                   // specular ones); with `highlightOnly` what a region without a highlight needs
  float diffuse;   // the largest diffuse need of any light, not clamped to 1
  float specular2; // the sum over the lights of their specular need squared (adaptive levels)
};

// Specular needs add as a sum of squares: where several broad highlights overlap, their
// interpolation errors add, and n segments cut each by n^2, so sqrt(sum n_k^2) segments keep their
// sum under the target (the largest n_k alone let builtin:sphere under 8 lights at shininess 16
// reach 1.12x the target). Diffuse needs keep the largest: N.L of different lights over one region
// err in different directions, and summing them turned the cluster tier's plain clusters of dense
// models into patch clusters (docs/benchmarks.md, "The error target is a promise").
float fdphongSegmentsOf(FdphongNeed need) { return max(need.segments, sqrt(need.specular2)); }

// With `highlightOnly` (uniform levels) the loop answers the H-test and takes the diffuse need, and
// stops at the first highlight (the region is then at the uniform level whatever else it needs);
// otherwise it takes the largest diffuse and specular need over the lights, the specular one only
// where the H-test (when on) finds a highlight. The lights asked are `first`, `first + step`, ...
// (the control stage spreads one region's lights over its invocations).
FdphongNeed fdphongRegionNeedOf(FdphongRegion r, bool highlightOnly, int first, int step) {
  FdphongNeed need;
  need.highlight = false;
  need.segments = 1.0;
  need.diffuse = 0.0;
  need.specular2 = 0.0;
  int count = FDPHONG_LIGHTS_USED;
  for (int i = first; i < count; i += step) {
    FdphongCone l = fdphongLightCone(r, i);
    float factor = fdphongFactorBound(i, r.centre, r.radius);
    FdphongSpecularBound s = fdphongBoundSpecular(i, r.n, l, r.v, factor);
    if (s.peak >= fdphongTessParams.z) need.highlight = true;
    if (highlightOnly && need.highlight) break;
    float diffuse = fdphongDiffuseSegments(i, r.n, l, factor);
    need.diffuse = max(need.diffuse, diffuse);
    need.segments = max(need.segments, diffuse);
    if (highlightOnly) continue;
#ifdef FDPHONG_HTEST
    if (s.peak < fdphongTessParams.z) continue;  // no highlight here: no specular need
#endif
    float specular = fdphongSegments(s);
    need.specular2 += specular * specular;
  }
  return need;
}

FdphongNeed fdphongRegionNeed(FdphongRegion r, bool highlightOnly) { return fdphongRegionNeedOf(r, highlightOnly, 0, 1); }

// Whether any point of the edge pa-pb (eye space) can show a specular term above the threshold.
bool fdphongEdgeHTest(vec3 pa, vec3 pb, vec3 na, vec3 nb) {
  return fdphongRegionNeed(fdphongEdgeRegion(pa, pb, na, nb), true).highlight;
}

float fdphongEdgeLevelOf(vec3 pa, vec3 pb, vec3 na, vec3 nb, vec4 ca, vec4 cb);
#ifdef FDPHONG_SAMPLED_NEEDS
float fdphongSampledEdgeNeed(vec3 pa, vec3 pb, vec3 na, vec3 nb, float cap);  // sampled_needs.glsl
#endif

// Uniform levels with the H-test: the level of a region without a highlight, from its diffuse need
// `segments` at the error target. Subdividing at level L cuts Gouraud's error by L^2, so the
// tolerance the region is held to falls with the level too: error target x (K / L)^2, i.e. the
// need scaled by L / K (K = FDPHONG_UNIFORM_DIFFUSE_LEVEL). A region whose diffuse term is smooth
// stays coarse at every level; one that swings reaches L. At most L, and like the adaptive level no
// finer than the screen cap of the edge pa-pb.
#ifndef FDPHONG_UNIFORM_DIFFUSE_LEVEL
#define FDPHONG_UNIFORM_DIFFUSE_LEVEL 4.0
#endif
float fdphongUniformDiffuseLevel(float segments, vec3 pa, vec3 pb) {
  float level = float(fdphongCounts.y);
  float need = min(segments * level / FDPHONG_UNIFORM_DIFFUSE_LEVEL, max(fdphongScreenSegments(pa, pb), 1.0));
  return clamp(ceil(need), 1.0, level);
}

// FDPHONG_TEST_MIN_EDGE_LEVEL (test build): no edge below this level, so that the cluster tier's
// plain clusters (drawn at level 1) meet patches that would subdivide their shared edges unless the
// control stage keeps those edges at level 1 (tests/gl/cluster_test.cpp).
float fdphongEdgeLevel(vec3 pa, vec3 pb, vec3 na, vec3 nb, vec4 ca, vec4 cb) {
#ifdef FDPHONG_TEST_MIN_EDGE_LEVEL
  return max(fdphongEdgeLevelOf(pa, pb, na, nb, ca, cb), float(FDPHONG_TEST_MIN_EDGE_LEVEL));
#else
  return fdphongEdgeLevelOf(pa, pb, na, nb, ca, cb);
#endif
}

float fdphongEdgeLevelOf(vec3 pa, vec3 pb, vec3 na, vec3 nb, vec4 ca, vec4 cb) {
  if (fdphongBefore(cb, ca)) {  // canonical order: both patches compute from the same first endpoint
    vec3 t = pa; pa = pb; pb = t;
    t = na; na = nb; nb = t;
  }
#ifdef FDPHONG_ADAPTIVE
  // Under one pixel-per-edge step the level is 1 whatever the lighting asks: no need to ask it.
  float screen = max(fdphongScreenSegments(pa, pb), 1.0);
  if (screen <= 1.0) return 1.0;
  // On the GPU the need comes from samples of the lighting, under this bound (sampled_needs.glsl);
  // the CPU mirror (tests/support/levels_mirror.hpp) checks the bound alone.
#ifdef FDPHONG_SAMPLED_NEEDS
  float need = fdphongSampledEdgeNeed(pa, pb, na, nb, screen);
#else
  float need = fdphongSegmentsOf(fdphongRegionNeed(fdphongEdgeRegion(pa, pb, na, nb), false));
#endif
  return clamp(ceil(min(need, screen)), 1.0, float(fdphongCounts.w));
#else
#ifdef FDPHONG_HTEST
  // An edge the H-test clears still gets the level its diffuse term needs (the adaptive bound),
  // capped by the uniform level: Gouraud's diffuse error is there with or without a highlight.
  // (Not in the lattice pattern, whose one level per patch is 1 or the uniform level, as before.)
  FdphongNeed need = fdphongRegionNeed(fdphongEdgeRegion(pa, pb, na, nb), true);
#ifdef FDPHONG_PATTERN_LATTICE
  if (!need.highlight) return 1.0;
#else
  if (!need.highlight) return fdphongUniformDiffuseLevel(need.diffuse, pa, pb);
#endif
#endif
  return float(fdphongCounts.y);  // uniform level
#endif
}

// No level fdphongEdgeLevel gives the edge is above this: adaptive levels the bound's (no samples
// lower it), uniform ones the level. A crease side whose own level reaches its partner's ceiling
// need not sample the partner (subdivision.tesc). Taken 1/1000 above the bound: the bound is also
// computed inside fdphongSampledEdgeNeed, by other code that may round otherwise.
float fdphongEdgeLevelCeiling(vec3 pa, vec3 pb, vec3 na, vec3 nb, vec4 ca, vec4 cb) {
  if (fdphongBefore(cb, ca)) {  // the canonical order, as fdphongEdgeLevelOf
    vec3 t = pa; pa = pb; pb = t;
    t = na; na = nb; nb = t;
  }
#ifdef FDPHONG_ADAPTIVE
  float screen = fdphongScreenSegments(pa, pb) * (1.0 + 1e-3);
  float need = screen <= 1.0 ? 1.0 : min(fdphongSegmentsOf(fdphongRegionNeed(fdphongEdgeRegion(pa, pb, na, nb), false)), screen);
  float level = clamp(ceil(need * (1.0 + 1e-3)), 1.0, float(fdphongCounts.w));
#else
  float level = float(fdphongCounts.y);
#endif
#ifdef FDPHONG_TEST_MIN_EDGE_LEVEL
  level = max(level, float(FDPHONG_TEST_MIN_EDGE_LEVEL));
#endif
  return level;
}

// What the lights first, first + step, ... ask of the triangle's interior (its interior may swing
// further than any edge, or hold a highlight that touches none), in two parts that the parts of
// other lights combine with (fdphongInteriorNeed): x, a need whose largest counts; y, a sum of
// squares. Adaptive levels: x the segments of the diffuse terms, y the specular ones'; uniform
// levels with the H-test: x 1e30 for a highlight (the uniform level), else the diffuse need.
vec2 fdphongTriangleNeed(vec3 p0, vec3 p1, vec3 p2, vec3 n0, vec3 n1, vec3 n2, int first, int step) {
#ifdef FDPHONG_ADAPTIVE
  FdphongNeed need = fdphongRegionNeedOf(fdphongTriangleRegion(p0, p1, p2, n0, n1, n2), false, first, step);
  return vec2(need.segments, need.specular2);
#else
  FdphongNeed need = fdphongRegionNeedOf(fdphongTriangleRegion(p0, p1, p2, n0, n1, n2), true, first, step);
  return vec2(need.highlight ? 1e30 : need.diffuse, 0.0);
#endif
}

// The interior's need from the parts of three sets of lights.
float fdphongInteriorNeed(vec2 a, vec2 b, vec2 c) { return max(max(a.x, max(b.x, c.x)), sqrt(a.y + b.y + c.y)); }

#ifdef FDPHONG_ADAPTIVE
// The screen cap of a triangle's interior: that of its longest edge on screen.
float fdphongTriangleScreenSegments(vec3 p0, vec3 p1, vec3 p2) {
  return max(max(fdphongScreenSegments(p0, p1), fdphongScreenSegments(p1, p2)), fdphongScreenSegments(p2, p0));
}

// Adaptive inner level from the triangle's need over all lights, capped by its screen size.
float fdphongTriangleLevelOfNeed(float need, vec3 p0, vec3 p1, vec3 p2) {
  return clamp(ceil(min(need, max(fdphongTriangleScreenSegments(p0, p1, p2), 1.0))), 1.0, float(fdphongCounts.w));
}

#endif

// The triangle's own H-test (its interior may hold a highlight that no edge touches).
bool fdphongHTest(vec3 p0, vec3 p1, vec3 p2, vec3 n0, vec3 n1, vec3 n2) {
  return fdphongRegionNeed(fdphongTriangleRegion(p0, p1, p2, n0, n1, n2), true).highlight;
}
