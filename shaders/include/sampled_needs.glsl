// Adaptive levels from the lighting itself (the control stage, FDPHONG_ADAPTIVE).
//
// levels.glsl bounds what a region may need over every normal in its cone and every light
// direction: on a curved mesh that says "a highlight may be here" for most edges and asks for the
// screen cap. Here the lit colour is evaluated where linear interpolation is worst and compared
// with what interpolation gives there:
//   edges     at the midpoint (every light, signed, so the lights' errors add as they do on
//             screen) and, per light, at the point where the interpolated normal comes closest to
//             the light's half vector, where its highlight peaks;
//   interiors at the centroid and, per light, at the point of the triangle whose interpolated
//             normal is parallel to the half vector (when the triangle holds one).
// A deviation d at error target T asks for (d/T)^(1/3) (K/T)^(1/6) segments (fdphongSampledSegments),
// d first weighed by the pixels it spreads over (fdphongSampledScale). The bound stays as the detector: a light whose bound asks for no more than one segment is not
// sampled, and the level is never above the bound's (so the cluster tier's CPU bound, which sizes
// the patch draws, stays an upper bound of every level).
// Watertightness: an edge's samples are a function of its two endpoints only, taken in the
// canonical order of fdphongEdgeLevelOf, so both patches sharing it compute the same level.
#include "levels.glsl"
#include "lighting.glsl"
#ifdef FDPHONG_SAMPLED_NEEDS

// K in the segments of a deviation d at target T, (d/T)^(1/3) (K/T)^(1/6) (fdphongSampledSegments),
// measured so that the RMS error over covered pixels stays under the target (docs/benchmarks.md,
// "Adaptive levels from samples, on the corpus" and "Levels weighed by the pixels they cover").
#ifndef FDPHONG_SAMPLE_CALIBRATION
#define FDPHONG_SAMPLE_CALIBRATION 20.0
#endif

// Light i's share of the colour at eye-space point p with (interpolated) normal n, material
// colours applied: what fdphongLight adds for it at a generated vertex.
vec3 fdphongLightShareAt(int i, vec3 p, vec3 n) {
  FdphongView view = fdphongViewAt(p, n);
  FdphongLit none;
  none.diffuse = vec3(0.0);
  none.specular = vec3(0.0);
  FdphongLit lit = fdphongAddLight(none, i, int(fdphongLights[i].position.w + 0.5),
                                   fdphongLights[i].attenuation.xyz != vec3(1.0, 0.0, 0.0), p, view.n, view.v, view.nv);
  return lit.diffuse * fdphongDiffuse.rgb + lit.specular * fdphongSpecular.rgb;
}

// What light i's bound asks of region r: x its diffuse need, y its specular need (0 where the H-test
// finds no highlight), as fdphongRegionNeedOf takes them.
vec2 fdphongLightBoundNeed(FdphongRegion r, int i) {
  FdphongCone l = fdphongLightCone(r, i);
  float factor = fdphongFactorBound(i, r.centre, r.radius);
  FdphongSpecularBound s = fdphongBoundSpecular(i, r.n, l, r.v, factor);
  float specular = fdphongSegments(s);
#ifdef FDPHONG_HTEST
  if (s.peak < fdphongTessParams.z) specular = 0.0;
#endif
  return vec2(fdphongDiffuseSegments(i, r.n, l, factor), specular);
}

// Light i's half vector (unit) at eye-space point p.
vec3 fdphongHalfVector(int i, vec3 p) {
  vec3 l = fdphongToLight(i, p);
  float ll = dot(l, l), pp = dot(p, p);
  vec3 h = (ll > 0.0 ? l * inversesqrt(ll) : vec3(0.0, 0.0, 1.0)) + (pp > 0.0 ? -p * inversesqrt(pp) : vec3(0.0, 0.0, 1.0));
  float hh = dot(h, h);
  return hh > 0.0 ? h * inversesqrt(hh) : vec3(0.0, 0.0, 1.0);
}

// Where on the edge the normal na + t (nb - na), normalised, is closest to h: d/dt of its cosine
// to h vanishes at one t (linear in t), clamped to the edge.
float fdphongEdgePeak(vec3 na, vec3 nb, vec3 h) {
  vec3 d = nb - na;
  float alpha = dot(na, h), beta = dot(d, h), a = dot(na, na), b = dot(na, d), c = dot(d, d);
  float den = beta * b - alpha * c;
  float t = abs(den) > 1e-20 ? (alpha * b - beta * a) / den : 0.5;
  return clamp(t, 0.0, 1.0);
}

float fdphongLargest(vec3 v) { return max(abs(v.x), max(abs(v.y), abs(v.z))); }

// Segments for a deviation d (0..1 colour units) at the error target T: (d/T)^(1/3) (K/T)^(1/6).
// The square root of 1/T keeps the RMS error proportional to the target (n segments cut a smooth
// function's error by n^2); the cube root of d, not its square root, spreads the triangles over the
// patches as minimising the total squared error asks (n^6 in proportion to the squared error a
// patch holds; against sqrt(d/T): docs/benchmarks.md, "Adaptive levels from samples").
float fdphongSampledSegments(float d) {
  float errorTarget = max(fdphongTessParams.y, 1e-3) / 255.0;
  return pow(d / errorTarget, 1.0 / 3.0) * pow(FDPHONG_SAMPLE_CALIBRATION / errorTarget, 1.0 / 6.0);
}

// A deviation weighs with the pixels it spreads over. Minimising the frame's squared error for its
// triangles asks n^6 in proportion to pixels x d^2 per patch, n in proportion to (d L)^(1/3) for
// an edge of L pixels (its neighbourhood's area ~ L^2), and the frame's own totals set the scale,
// which makes the levels independent of the resolution when L is taken relative to the viewport.
// So the deviation is scaled by L / (FDPHONG_SAMPLE_LENGTH x the viewport's height) before
// fdphongSampledSegments, above 1 too: capped at 1, the faces of a box seen close (tens of
// thousands of pixels each) missed the error target (docs/benchmarks.md, "Levels weighed by the
// pixels they cover", has the length and the cap).
#ifndef FDPHONG_SAMPLE_LENGTH
#define FDPHONG_SAMPLE_LENGTH 0.474
#endif
float fdphongSampledScale(float screenSegments) {
  float pixels = max(screenSegments, 1.0) * max(fdphongTessParams.x, 0.5);
  return pixels / (FDPHONG_SAMPLE_LENGTH * max(fdphongViewport.w, 1.0));
}

// Sampling is worth its cost only where the bound under the screen cap asks for more than this many
// segments: below it the samples could save at most one segment of a short edge, and on a dense
// model (2CylinderEngine, 8 lights) sampling every such edge cost 1.5x the frame for the same
// triangles (docs/benchmarks.md, "Adaptive levels from samples, on the corpus").
#define FDPHONG_SAMPLE_ABOVE 2.0

// A highlight narrower than the segments the deviation asks for. fdphongSampledSegments spreads the
// triangles as the RMS error asks, and assumes an error falling with the square of the segment
// length; a peak of shininess s over a patch whose normals turn by `spread` radians is a lobe about
// sigma = 1 / (2 sqrt(s)) radians of the normal wide (Phong: the reflected direction turns twice as
// fast; Blinn-Phong 1 / sqrt(s)), and where a segment is not small against it a vertex either side
// of the peak misses nearly all of it, whatever the pixels it covers. The lobe, exp(-a^2 / (2
// sigma^2)) of height `height` above the interpolation, is interpolated from vertices at most
// spread / n (sqrt(reach) / 2) away (half a segment on an edge, reach 8; the centroid of a
// triangle, reach 6), so its error stays under FDPHONG_LOBE_ERROR x the target (1/255 units: 48 at
// the default target 2) with n >= spread / (sigma sqrt(reach ln(height / (height - that)))).
#ifndef FDPHONG_LOBE_ERROR
#define FDPHONG_LOBE_ERROR 24.0
#endif
// The angle between two (unnormalised) normals, in radians.
float fdphongNormalAngle(vec3 a, vec3 b) {
  float aa = dot(a, a), bb = dot(b, b);
  return aa > 0.0 && bb > 0.0 ? acos(clamp(dot(a, b) * inversesqrt(aa * bb), -1.0, 1.0)) : 0.0;
}

// The lobe's largest error, FDPHONG_LOBE_ERROR x the target (0..1 colour units): a peak no taller
// needs no guard, and its region's spread is not even asked for.
float fdphongLobeError() { return FDPHONG_LOBE_ERROR * max(fdphongTessParams.y, 1e-3) / 255.0; }

// The segments for a peak taller than fdphongLobeError().
float fdphongLobeSegments(float height, float spread, float reach) {
  float largest = fdphongLobeError();
  float sigma = (FDPHONG_HAS(FDPHONG_FLAG_BLINN) ? 1.0 : 0.5) * inversesqrt(max(fdphongSpecular.a, 1.0));
  return spread / (sigma * sqrt(reach * log(height / (height - largest))));
}

// The deviation that asks for `segments` (fdphongSampledSegments inverted).
float fdphongSampledDeviation(float segments) {
  float errorTarget = max(fdphongTessParams.y, 1e-3) / 255.0;
  float d = segments / pow(FDPHONG_SAMPLE_CALIBRATION / errorTarget, 1.0 / 6.0);
  return errorTarget * d * d * d;
}

// The adaptive need of the edge pa-pb (canonical order), at most `cap` (its screen cap): the bound's,
// and no more than the samples ask. The bounds come first: where they and the cap leave at most
// FDPHONG_SAMPLE_ABOVE segments, nothing is sampled.
float fdphongSampledEdgeNeed(vec3 pa, vec3 pb, vec3 na, vec3 nb, float cap) {
  FdphongRegion r = fdphongEdgeRegion(pa, pb, na, nb);
  vec2 lights[FDPHONG_MAX_LIGHTS];
  float diffuseNeed = 1.0, specular2 = 0.0;
  int count = FDPHONG_LIGHTS_USED;
  for (int i = 0; i < count; ++i) {
    lights[i] = fdphongLightBoundNeed(r, i);
    diffuseNeed = max(diffuseNeed, lights[i].x);
    specular2 += lights[i].y * lights[i].y;
  }
  float bound = min(max(diffuseNeed, sqrt(specular2)), cap);
  if (bound <= FDPHONG_SAMPLE_ABOVE) return bound;
  // Only the lights that may hold a highlight here are sampled; the others keep their diffuse bound
  // (sampling every light cost the dense 2CylinderEngine 1.3-1.5x its frame for the same triangles).
  float peak = 0.0, diffuseOnly = 1.0, unsampled2 = 0.0, lobe = 1.0;
  float scale = fdphongSampledScale(cap);
  float enough = fdphongSampledDeviation(bound) / scale;
  vec3 midpoint = vec3(0.0);
  vec3 pm = 0.5 * (pa + pb), nm = 0.5 * (na + nb);
  for (int i = 0; i < count; ++i) {
    if (lights[i].y <= FDPHONG_SAMPLE_ABOVE) {  // not sampled: its bound, combined as the bound's (levels.glsl)
      diffuseOnly = max(diffuseOnly, lights[i].x);
      unsampled2 += lights[i].y * lights[i].y;
      continue;
    }
    vec3 ca = fdphongLightShareAt(i, pa, na), cb = fdphongLightShareAt(i, pb, nb);
    midpoint += fdphongLightShareAt(i, pm, nm) - 0.5 * (ca + cb);
    float t = fdphongEdgePeak(na, nb, fdphongHalfVector(i, pm));
    float height = fdphongLargest(fdphongLightShareAt(i, mix(pa, pb, t), mix(na, nb, t)) - mix(ca, cb, t));
    peak = max(peak, height);
    if (height > fdphongLobeError()) lobe = max(lobe, fdphongLobeSegments(height, fdphongNormalAngle(na, nb), 8.0));
    if (peak >= enough || lobe >= bound) return bound;  // the other lights cannot lower it
  }
  float unsampled = max(max(diffuseOnly, sqrt(unsampled2)), lobe);
  return min(bound, max(unsampled, fdphongSampledSegments(scale * max(fdphongLargest(midpoint), peak))));
}

// What lights first, first + step, ... ask of the triangle's interior, in the parts the other
// invocations' parts combine with. `parts`: x the largest diffuse need and y the sum of squared
// specular needs of the bound (fdphongTriangleNeed's), z the largest of the unsampled lights'
// diffuse needs and of the segments a sampled light's peak inside the triangle asks, w the sum of
// the unsampled lights' squared specular needs (as on the edges). `atCentroid`: the sampled lights' signed deviation at
// the centroid.
void fdphongSampledTriangleNeed(vec3 p0, vec3 p1, vec3 p2, vec3 n0, vec3 n1, vec3 n2, int first, int step,
                                out vec4 parts, out vec3 atCentroid) {
  FdphongRegion r = fdphongTriangleRegion(p0, p1, p2, n0, n1, n2);
  parts = vec4(1.0, 0.0, 1.0, 0.0);
  atCentroid = vec3(0.0);
  vec3 pc = (p0 + p1 + p2) / 3.0, nc = (n0 + n1 + n2) / 3.0;
  vec3 e1 = n1 - n0, e2 = n2 - n0;
  float peak = 0.0, lobe = 1.0;
  int count = FDPHONG_LIGHTS_USED;
  for (int i = first; i < count; i += step) {
    vec2 light = fdphongLightBoundNeed(r, i);
    parts.x = max(parts.x, light.x);
    parts.y += light.y * light.y;
    if (light.y <= FDPHONG_SAMPLE_ABOVE) {  // no highlight worth sampling here: its bound (as on the edges)
      parts.z = max(parts.z, light.x);
      parts.w += light.y * light.y;
      continue;
    }
    vec3 c0 = fdphongLightShareAt(i, p0, n0), c1 = fdphongLightShareAt(i, p1, n1), c2 = fdphongLightShareAt(i, p2, n2);
    atCentroid += fdphongLightShareAt(i, pc, nc) - (c0 + c1 + c2) / 3.0;
    // n0 + u e1 + v e2 = s h: the point whose interpolated normal is the half vector's direction.
    vec3 h = fdphongHalfVector(i, pc);
    float det = dot(e1, cross(e2, h));
    if (abs(det) > 1e-12) {
      float u = -dot(n0, cross(e2, h)) / det, v = -dot(e1, cross(n0, h)) / det, along = dot(e1, cross(e2, n0)) / det;
      if (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && along > 0.0) {
        float w = 1.0 - u - v;
        vec3 c = fdphongLightShareAt(i, w * p0 + u * p1 + v * p2, w * n0 + u * n1 + v * n2);
        float height = fdphongLargest(c - (w * c0 + u * c1 + v * c2));
        peak = max(peak, height);
        if (height > fdphongLobeError()) {
          float spread = max(fdphongNormalAngle(n0, n1), max(fdphongNormalAngle(n1, n2), fdphongNormalAngle(n2, n0)));
          lobe = max(lobe, fdphongLobeSegments(height, spread, 6.0));
        }
      }
    }
  }
  float scale = fdphongSampledScale(fdphongTriangleScreenSegments(p0, p1, p2));
  atCentroid *= scale;
  parts.z = max(parts.z, max(fdphongSampledSegments(scale * peak), lobe));
}

// The interior's need from three invocations' parts: the bound's, and no more than the samples and
// the unsampled lights' bounds ask.
float fdphongSampledInteriorNeed(vec4 a, vec4 b, vec4 c, vec3 ca, vec3 cb, vec3 cc) {
  float bound = fdphongInteriorNeed(vec2(a), vec2(b), vec2(c));
  float unsampled = max(max(a.z, max(b.z, c.z)), sqrt(a.w + b.w + c.w));  // z >= 1
  return min(bound, max(unsampled, fdphongSampledSegments(fdphongLargest(ca + cb + cc))));
}
#endif  // FDPHONG_SAMPLED_NEEDS
