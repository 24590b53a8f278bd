// The cluster tier per draw (clusters.hpp): each cluster culled, drawn plain or as patches, from
// bounds of what the control stage would ask of it; cluster_build.cpp builds the clusters at upload.
#include "shading/clusters.hpp"

#include "shading/cluster_math.hpp"
#include "shading/frame_block.hpp"
#include "shading/glsl_as_cpp.hpp"

namespace fdphong::shading {
namespace {
// The control stage's bounds (levels.glsl) compiled as C++: the CPU bounds below take its constants
// and its per-region functions from there, and apply them to a whole cluster's cones.
namespace glsl {
using namespace fdphong::glsl_as_cpp;
#include "shading/frame_as_cpp.hpp"
#include "levels.glsl"
}  // namespace glsl
}  // namespace
}  // namespace fdphong::shading

#include "shading/glsl_as_cpp_end.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace fdphong::shading {
namespace {

using namespace cluster_math;
static_assert(kNoBound >= FDPHONG_WIDE_CONE, "a cone of no bound must read as one");

// What a draw's model-view does to lengths and angles.
struct Similarity {
  double scale = 0;  // bound on how much it lengthens any vector
  bool conformal = false;  // rotation x uniform scale: angles (and so normal cones) are kept
  bool orientation = false;  // positive determinant: front faces stay front faces
};

Similarity similarityOf(const Mat4& mv) {
  D3 col[3];
  for (int c = 0; c < 3; ++c) col[c] = {mv(0, c), mv(1, c), mv(2, c)};
  Similarity s;
  double l[3] = {len(col[0]), len(col[1]), len(col[2])};
  double most = std::max({l[0], l[1], l[2]}), least = std::min({l[0], l[1], l[2]});
  double orthogonality =
      std::max({std::abs(dot(col[0], col[1])), std::abs(dot(col[1], col[2])), std::abs(dot(col[0], col[2]))});
  s.conformal = least > 0 && most - least <= 1e-6 * most && orthogonality <= 1e-6 * most * most;
  // The Frobenius norm bounds the largest stretch of any matrix; a conformal one stretches by its scale.
  s.scale = s.conformal ? most * (1 + 1e-6) : std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
  double det = dot(col[0], D3{col[1].y * col[2].z - col[1].z * col[2].y, col[1].z * col[2].x - col[1].x * col[2].z,
                              col[1].x * col[2].y - col[1].y * col[2].x});
  s.orientation = det > 0;
  return s;
}

struct Cone {
  D3 axis;
  double radius;
};

// The cluster's sphere in eye space and the cones the control stage's bounds take (levels.glsl),
// here for every point of the sphere instead of one edge: normal, view and light cones.
struct Region {
  D3 centre;
  double radius;
  Cone n, v;
  Cone facing[6];  // Cluster::facingAxis in eye space (none unless the model-view keeps angles)
  int facingCount = 0;
  // The largest cones of any one edge or triangle of the cluster (the adaptive need is per edge and
  // per triangle): an edge's cone is half the angle between its normals, so 0.6 x the largest edge
  // angle bounds it (`edgeNormal`); a triangle's is triangleCone of it (`triangleNormal`), "any
  // direction" where its normals may cancel out. Likewise the directions to a light or the eye, for
  // the longest edge seen from the nearest point of the sphere (edgeSwing).
  double edgeNormal = kNoBound, triangleNormal = kNoBound, edgeLength = 0;
};

// An edge's cone (fdphongCone2) is half the angle between its ends' directions; 0.6 x that angle
// bounds it. A triangle's (fdphongCone3: its axis the normalised sum of the three directions) reaches
// farthest from the axis when two of its directions coincide: for sides up to `theta` apart, at most
// theta - atan2(sin theta, 2 + cos theta), 2/3 theta for small angles and 0.74 theta at 2 radians
// (checked on 200 000 random triples below 2 radians). Its three directions cancel out (radius 4,
// no bound) only with two of them at least 2/3 pi apart: from kCancellingAngle on, no bound. (With
// 0.6 x theta and without the cancelling, spider.obj's needle triangles, normals up to 2.99 radians
// apart, got interior levels up to 28 under cluster bounds of 17-20: tests/gl/patch_ceilings_test.cpp.)
constexpr double kEdgeCone = 0.6, kCancellingAngle = 2.0;
double triangleCone(double theta) {
  return theta >= kCancellingAngle ? kNoBound : (theta - std::atan2(std::sin(theta), 2 + std::cos(theta))) * 1.001;
}

// The cone, seen from `distance` or further, of the directions to an edge's or (`triangle`) a
// triangle's corners, its sides up to `length` long.
double edgeSwing(double length, double distance, bool triangle) {
  if (!(distance > length)) return kNoBound;
  const double cone =
      triangle ? triangleCone(2 * std::asin(0.5 * length / distance)) : std::asin(kEdgeCone * length / distance);
  return cone * 1.0001 + FDPHONG_CONE_SLACK;
}

Cone lightCone(const FrameLight& light, const Region& r) {
  if (int(light.position[3] + 0.5f) == kLightDirectional)
    return {D3{-light.direction[0], -light.direction[1], -light.direction[2]}, FDPHONG_CONE_SLACK};
  D3 toLight = D3{light.position[0], light.position[1], light.position[2]} - r.centre;
  double d = len(toLight);
  return {toLight, d > r.radius ? std::asin(r.radius / d) + FDPHONG_CONE_SLACK : kNoBound};
}

glsl::FdphongCone glslCone(const Cone& c) {
  const D3 a = unit(c.axis);
  return {glm::vec3(float(a.x), float(a.y), float(a.z)), float(c.radius)};
}

glsl::FdphongCone widened(glsl::FdphongCone c) {
  c.radius += 1e-5f;
  return c;
}

struct Need {
  bool highlight = false;
  double segments = 1;
  /// As the control stage combines the lights (the largest diffuse need, the specular ones as a
  /// sum of squares): no edge or interior of the cluster gets a higher adaptive level.
  double summed = 1;
};

// levels.glsl's fdphongRegionNeed over the cluster's region (glsl::set() has this draw's block).
// `interiors`: bound the triangles' interiors too (a patch cluster's level bound), not only its edges
// (whether it is plain).
Need regionNeed(const Region& r, const ClusterDraw& d, bool interiors) {
  const Config& c = d.config;
  const FrameBlock& frame = d.frame;
  const float threshold = glsl::fdphongTessParams.z;
  Need need;
  // Every edge and triangle of the cluster lies in one facing group (its normals in that group's
  // cone), so a light's peak on a group bounds it on each of the group's edges; without facing
  // groups the cluster's one cone is the one group.
  //
  // The specular need is the largest of any one light's. The control stage adds the lights'
  // needs as a sum of squares (levels.glsl), so a cluster whose lights each need at most one
  // segment, but more together, is drawn plain although some edge of it would get level 2 there:
  // a deliberate exception to "plain only where every edge is at level 1". Summing here too
  // would bound it, but these bounds hold each light's worst edge and group at once, and on
  // dense models with many lights that turns plain clusters into patch clusters (docs/benchmarks.md,
  // "The error target is a promise"); tests/gl/error_target_test.cpp holds the target with the tier on.
  const int groups = std::max(r.facingCount, 1);
  double specular[6] = {};
  double specular2 = 0;  // the sum over the lights of their largest specular need squared
  const glsl::FdphongCone n = glslCone(r.n), v = glslCone(r.v);
  const glm::vec3 centre(float(r.centre.x), float(r.centre.y), float(r.centre.z));
  for (int i = 0; i < frame.counts[0]; ++i) {
    const FrameLight& light = frame.lights[i];
    const Cone lc = lightCone(light, r);
    const glsl::FdphongCone l = glslCone(lc);
    const float factor = glsl::fdphongFactorBound(i, centre, float(r.radius));
    const glsl::FdphongSpecularBound s = glsl::fdphongBoundSpecular(i, n, l, v, factor);
    // The peak on each group: the cluster's one cone bounds them all, so only where it admits a
    // highlight are the groups asked.
    double peak[6];
    for (int g = 0; g < groups; ++g)
      peak[g] = r.facingCount > 0 && s.peak >= threshold
                    ? glsl::fdphongBoundSpecular(i, glslCone(r.facing[g]), l, v, factor).peak
                    : s.peak;
    for (int g = 0; g < groups; ++g)
      if (peak[g] >= threshold) need.highlight = true;
    // Per edge: its normal cone is at most half the largest edge's normal angle, its light and view
    // cones at most the swing of the longest edge seen from the nearest point of the sphere.
    const double nEdge = !interiors                  ? std::min(r.edgeNormal, r.n.radius)
                         : r.triangleNormal >= kNoBound ? r.triangleNormal
                                                        : std::min(r.triangleNormal, r.n.radius);
    const double lEdge = std::min(
        lc.radius,
        int(light.position[3] + 0.5f) == kLightDirectional
            ? FDPHONG_CONE_SLACK
            : edgeSwing(r.edgeLength,
                        len(D3{light.position[0], light.position[1], light.position[2]} - r.centre) - r.radius, interiors));
    const double vEdge = std::min(r.v.radius, edgeSwing(r.edgeLength, len(r.centre) - r.radius, interiors));
    // No diffuse need where N.L <= 0 throughout (the cluster's cones hold every edge's and
    // triangle's), unless two-sided; else the need over the edges' cones.
    // (Its cones widened by 1e-5: the test runs in float, and per edge on the GPU in float too.)
    const bool away = !d.material.twoSided && glsl::fdphongFacesAway(widened(n), widened(l));
    // Uniform levels hold a region without a highlight to its diffuse need scaled by L / K.
    const double diffuseScale = c.adaptive ? 1.0 : double(c.level) / FDPHONG_UNIFORM_DIFFUSE_LEVEL;
    if (!away)
      need.segments =
          std::max(need.segments,
                   diffuseScale * double(glsl::fdphongDiffuseSegmentsOver(i, float(nEdge), float(lEdge), factor)));
    if (!c.adaptive) continue;  // a highlight puts a uniform region at the level: `highlight` says so
    const float variation = float(2 * nEdge + lEdge + vEdge);
    double lightSpecular = 0;
    for (int g = 0; g < groups; ++g) {
      if (c.hTest && peak[g] < threshold) continue;
      const double segments = glsl::fdphongSegments({float(peak[g]), variation});
      lightSpecular = std::max(lightSpecular, segments);
      specular[g] = std::max(specular[g], segments);
    }
    specular2 += lightSpecular * lightSpecular;
  }
  const double largest = *std::max_element(specular, specular + groups);
  need.summed = std::max(need.segments, std::sqrt(specular2));
  need.segments = std::max(need.segments, largest);
  return need;
}

// The screen cap's segments for the cluster's longest edge at its nearest depth (levels.glsl's
// fdphongScreenSegments bounds every edge and interior of it); < 0 where it gives no cap (the sphere
// reaches the eye).
double screenSegments(const Region& r, double longestEdge) {
  const double depthMin = -r.centre.z - r.radius;
  if (!(depthMin > longestEdge)) return -1;
  // fdphongScreenSegments of an edge of that length, centred at that depth.
  const float half = float(0.5 * longestEdge), z = float(-depthMin);
  return double(glsl::fdphongScreenSegments(glm::vec3(-half, 0.0f, z), glm::vec3(half, 0.0f, z)));
}

// Whether no edge of the cluster can get a level above 1 (levels.glsl's fdphongEdgeLevel).
bool plain(const Cluster& k, const Region& r, double longestEdge, const ClusterDraw& d) {
  std::optional<Need> need;
  const Config& c = d.config;
  if (c.mode == ShadingMode::Mixed) {
    // Mixed mode: Gouraud for the whole cluster when no point of it can show a highlight (the
    // per-triangle test in mixed.geom would clear every triangle of it). A cone too wide to bound
    // the normals bounds the specular term by its strength alone (fdphongBoundSpecular).
    need = regionNeed(r, d, false);
    return !need->highlight;
  }
  if (c.pattern == TessellationPattern::Lattice) return !c.adaptive && c.level <= 1;  // one level everywhere
  if (!c.adaptive && c.level <= 1) return true;
  bool screenCapped = false;
  {
    // The screen-space cap: every edge of the cluster is at most longestEdge long and at least
    // depthMin deep; under one pixel-per-edge step its level is 1 whatever the lighting asks
    // (adaptive levels; uniform ones cap only the diffuse level of regions without a highlight).
    const double screen = screenSegments(r, longestEdge);
    if (screen >= 0 && screen <= 0.999) {
      if (c.adaptive) return true;
      screenCapped = true;
    }
  }
  // Uniform levels: plain only without a possible highlight, which a wide normal cone cannot rule
  // out. Adaptive levels ask per edge: a wide cluster (a part's several faces) can still have only
  // short, flat edges, whose needs the edge-sized cones bound (the highlight bound is then "any").
  if (!c.adaptive && (k.own.angle >= FDPHONG_WIDE_CONE || r.n.radius >= FDPHONG_WIDE_CONE)) return false;
  need = regionNeed(r, d, false);
  if (!c.adaptive) return c.hTest && !need->highlight && (screenCapped || need->segments <= 1.0);
  return need->segments <= 1.0;  // starts at 1: no light asked for more
}

// Sphere entirely outside one of the six clip planes (the control stage's pre-clipping, per cluster).
bool outsideFrustum(const Mat4& p, D3 c, double radius) {
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      // inside: w - sign * x_axis >= 0, with clip = P * (eye, 1)
      D3 n{p(3, 0) - sign * p(axis, 0), p(3, 1) - sign * p(axis, 1), p(3, 2) - sign * p(axis, 2)};
      double w = p(3, 3) - sign * p(axis, 3);
      if (dot(n, c) + w < -radius * len(n)) return true;
    }
  return false;
}

}  // namespace

// The highest level any edge or interior of a patch cluster can get (classifyClusters' `levels`).
int clusterLevelBound(const Region& r, double longestEdge, const ClusterDraw& d, int highest) {
  const Config& c = d.config;
  // Test builds' defines may raise any level (FDPHONG_TEST_MIN_EDGE_LEVEL): no bound.
  if (!c.adaptive || c.mode != ShadingMode::Subdivision || !c.extraDefines.empty()) return highest;
  double need = regionNeed(r, d, true).summed;
  if (const double screen = screenSegments(r, longestEdge); screen >= 0) need = std::min(need, std::max(screen, 1.0));
  // + 1: the control stage rounds in float what this bounds in double
  return int(std::clamp(std::ceil(need * (1 + 1e-4)) + 1, 1.0, double(highest)));
}

void classifyClusters(const ClusterSet& set, const ClusterDraw& d, std::vector<ClusterKind>& kinds,
                      std::vector<std::uint8_t>* levels, int highestLevel) {
  kinds.assign(set.clusters.size(), ClusterKind::Patch);
  if (levels) levels->assign(set.clusters.size(), std::uint8_t(0));
  const Config& c = d.config;
  const Mat4 mv = d.camera.view * d.model;
  const Similarity s = similarityOf(mv);
  const Mat4 toObject = inverse(mv);
  const D3 eye = transformPoint(toObject, D3{});  // the eye in object space, for the face cones
  const bool coneCull = c.cullBackFaces && !d.material.twoSided && s.orientation;
  glsl::set(d.frame);
  for (std::size_t i = 0; i < set.clusters.size(); ++i) {
    const Cluster& k = set.clusters[i];
    Region r;
    r.centre = transformPoint(mv, d3(k.centre));
    r.radius = k.radius * s.scale;
    if (c.clip && outsideFrustum(d.camera.projection, r.centre, r.radius)) {
      kinds[i] = ClusterKind::Culled;
      continue;
    }
    if (coneCull && k.coneCutoff < 1) {
      D3 apex = d3(k.coneApex);
      if (dot(unit(apex - eye), d3(k.coneAxis)) >= double(k.coneCutoff)) {
        kinds[i] = ClusterKind::Culled;
        continue;
      }
    }
    const double distance = len(r.centre);
    r.v = {r.centre * -1.0, distance > r.radius ? std::asin(r.radius / distance) + FDPHONG_CONE_SLACK : kNoBound};
    // Plain or not from the vertex normals alone; a patch cluster's level bound with the crease
    // partners' normals (their levels are its crease edges' too).
    const auto normals = [&](const NormalBounds& b) {
      r.n = {transformVector(mv, d3(b.axis)), s.conformal ? double(b.angle) + FDPHONG_CONE_SLACK : kNoBound};
      r.facingCount = 0;
      if (s.conformal)
        for (int g = 0; g < b.facingCones; ++g)
          r.facing[r.facingCount++] = {transformVector(mv, d3(b.facingAxis[g])),
                                       double(b.facingAngle[g]) + FDPHONG_CONE_SLACK};
      r.edgeNormal = s.conformal ? kEdgeCone * double(b.edgeNormalAngle) + FDPHONG_CONE_SLACK : kNoBound;
      r.triangleNormal =
          s.conformal ? triangleCone(double(b.edgeNormalAngle)) + FDPHONG_CONE_SLACK : kNoBound + FDPHONG_CONE_SLACK;
    };
    normals(k.own);
    r.edgeLength = double(k.longestEdge) * s.scale;
    if (plain(k, r, k.longestEdge * s.scale, d)) {
      kinds[i] = ClusterKind::Plain;
    } else if (levels && c.mode == ShadingMode::Subdivision) {
      if (k.partners) normals(k.normals);
      (*levels)[i] = std::uint8_t(clusterLevelBound(r, k.longestEdge * s.scale, d, std::min(highestLevel, 255)));
    } else if (c.mode == ShadingMode::Mixed) {
      // Large triangles on screen: worth the per-triangle test (kMixedTestPixels).
      const double depth = std::max(-r.centre.z - r.radius, 1e-6 * (distance + r.radius));
      const double pixels = r.radius * d.camera.projection(1, 1) * 0.5 * d.camera.viewportHeight / depth;
      const double triangles = std::max(double(k.indexCount / 3), 1.0);
      if (3.14159265 * pixels * pixels / triangles >= kMixedTestPixels) kinds[i] = ClusterKind::Tested;
    }
  }
}

}  // namespace fdphong::shading
