#include "shading/clusters.hpp"

#include "shading/frame_block.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <unordered_map>

namespace fdphong::shading {
namespace {

// The control stage's constants (levels.glsl), which the CPU bounds must not undercut.
constexpr double kConeSlack = 2e-3;
constexpr double kSpecularCalibration = 0.25;
constexpr double kNoBound = 4.0;  // a cone radius meaning "any direction"
constexpr double kUniformDiffuseLevel = 4.0;  // FDPHONG_UNIFORM_DIFFUSE_LEVEL: uniform levels' diffuse need x L / K

struct D3 {
  double x = 0, y = 0, z = 0;
};
D3 d3(Vec3 v) { return {v.x, v.y, v.z}; }
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double len(D3 a) { return std::sqrt(dot(a, a)); }
D3 unit(D3 a) {
  double l = len(a);
  return l > 0 ? a * (1 / l) : D3{0, 0, 1};
}
double angle(D3 a, D3 b) { return std::acos(std::clamp(dot(unit(a), unit(b)), -1.0, 1.0)); }
D3 transformPoint(const Mat4& m, D3 p) {
  return {m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2) * p.z + m(0, 3), m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2) * p.z + m(1, 3),
          m(2, 0) * p.x + m(2, 1) * p.y + m(2, 2) * p.z + m(2, 3)};
}
D3 transformVector(const Mat4& m, D3 v) {
  return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z, m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
          m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}

// The cone of the shading normals of a cluster's vertices (zero normals light nothing: left out).
void normalCone(const MeshData& data, const std::uint32_t* vertices, std::size_t count, Cluster& c) {
  D3 sum;
  for (std::size_t i = 0; i < count; ++i) {
    D3 n = d3(data.normals[vertices[i]]);
    if (len(n) > 0) sum = sum + unit(n);
  }
  if (!(len(sum) > 1e-6)) return;  // no useful cone (normalAngle stays kNoBound)
  D3 axis = unit(sum);
  double spread = 0;
  for (std::size_t i = 0; i < count; ++i) {
    D3 n = d3(data.normals[vertices[i]]);
    if (len(n) > 0) spread = std::max(spread, angle(axis, n));
  }
  c.normalAxis = {float(axis.x), float(axis.y), float(axis.z)};
  c.normalAngle = float(spread + 1e-4);  // + rounding of the float axis
}

// The cones of the cluster's triangles grouped by the axis they face (Cluster::facingAxis).
void facingCones(const MeshData& data, const std::uint32_t* local, const unsigned char* triangles, std::size_t count,
                 Cluster& c) {
  static_assert(kClusterTriangles <= 256, "a cluster's triangles are indexed by a byte (meshoptimizer)");
  D3 sum[6];
  int group[kClusterTriangles];
  bool any[6] = {};
  for (std::size_t t = 0; t < count; ++t) {
    D3 mean;
    bool usable = true;
    for (int k = 0; k < 3; ++k) {
      D3 n = d3(data.normals[local[triangles[t * 3 + std::size_t(k)]]]);
      if (!(len(n) > 0)) usable = false;
      else mean = mean + unit(n);
    }
    group[t] = -1;
    if (!usable || !(len(mean) > 1e-6)) continue;  // no cone bounds it: the cluster keeps its one cone
    const double ax = std::abs(mean.x), ay = std::abs(mean.y), az = std::abs(mean.z);
    const int axis = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
    const double v = axis == 0 ? mean.x : axis == 1 ? mean.y : mean.z;
    group[t] = axis * 2 + (v < 0 ? 1 : 0);
    sum[group[t]] = sum[group[t]] + unit(mean);
    any[group[t]] = true;
  }
  for (std::size_t t = 0; t < count; ++t)
    if (group[t] < 0) return;  // a triangle no group holds: only the one cone is conservative
  double spread[6] = {};
  for (std::size_t t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k)
      spread[group[t]] = std::max(spread[group[t]], angle(sum[group[t]], d3(data.normals[local[triangles[t * 3 + std::size_t(k)]]])));
  c.facingCones = 0;
  for (int g = 0; g < 6; ++g) {
    if (!any[g]) continue;
    const D3 axis = unit(sum[g]);
    c.facingAxis[c.facingCones] = {float(axis.x), float(axis.y), float(axis.z)};
    c.facingAngle[c.facingCones] = float(spread[g] + 1e-4);  // + rounding of the float axis
    ++c.facingCones;
  }
}

// What a draw's model-view does to lengths and angles.
struct Similarity {
  double scale = 0;     // bound on how much it lengthens any vector
  bool conformal = false;  // rotation x uniform scale: angles (and so normal cones) are kept
  bool orientation = false;  // positive determinant: front faces stay front faces
};

Similarity similarityOf(const Mat4& mv) {
  D3 col[3];
  for (int c = 0; c < 3; ++c) col[c] = {mv(0, c), mv(1, c), mv(2, c)};
  Similarity s;
  double l[3] = {len(col[0]), len(col[1]), len(col[2])};
  double most = std::max({l[0], l[1], l[2]}), least = std::min({l[0], l[1], l[2]});
  double orthogonality = std::max({std::abs(dot(col[0], col[1])), std::abs(dot(col[1], col[2])),
                                   std::abs(dot(col[0], col[2]))});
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
  // per triangle): an edge's cone is half the angle between its normals, a triangle's at most
  // 1/sqrt(3) of its largest (the circumradius of the triangle its normals span), so 0.6 x the
  // largest edge angle bounds both; likewise the directions to a light or the eye swing by at most
  // 0.6 x the longest edge seen from the nearest point of the sphere.
  double edgeNormal = kNoBound, edgeLength = 0;
};

// The half-angle, seen from `distance` or further, of a segment of length `length`.
double edgeSwing(double length, double distance) {
  return distance > length ? std::asin(0.6 * length / distance) * 1.0001 + kConeSlack : kNoBound;
}

Cone lightCone(const FrameLight& light, const Region& r) {
  if (int(light.position[3] + 0.5f) == kLightDirectional)
    return {D3{-light.direction[0], -light.direction[1], -light.direction[2]}, kConeSlack};
  D3 toLight = D3{light.position[0], light.position[1], light.position[2]} - r.centre;
  double d = len(toLight);
  return {toLight, d > r.radius ? std::asin(r.radius / d) + kConeSlack : kNoBound};
}

double factorBound(const FrameLight& light, const Region& r) {
  if (int(light.position[3] + 0.5f) == kLightDirectional) return 1;
  D3 p{light.position[0], light.position[1], light.position[2]};
  double d = std::max(len(p - r.centre) - r.radius, 0.0);
  double k = light.attenuation[0] + d * (light.attenuation[1] + d * light.attenuation[2]);
  return k > 0 ? 1 / k : 1e30;
}

struct SpecularBound {
  double peak, variation;
};

// levels.glsl's fdphongBoundSpecular for the region.
SpecularBound boundSpecular(const FrameLight& light, const Material& m, bool blinn, const Cone& n, const Cone& l,
                            const Cone& v, double factor) {
  SpecularBound b;
  b.variation = 2 * n.radius + l.radius + v.radius;
  double strength = std::max({light.colour[0] * m.specular.x, light.colour[1] * m.specular.y,
                              light.colour[2] * m.specular.z}) * factor;
  double cosine = 1;
  if (n.radius < 1.5 && l.radius < 1.5 && v.radius < 1.5) {
    double a;
    if (blinn) {
      D3 h = unit(l.axis) + unit(v.axis);
      double between = angle(l.axis, v.axis) + l.radius + v.radius;
      a = (between < 2.09 && len(h) > 1e-6) ? angle(n.axis, h) - n.radius - l.radius - v.radius : 0.0;
    } else {
      D3 nn = unit(n.axis), ll = unit(l.axis);
      D3 r = nn * (2 * dot(nn, ll)) - ll;  // reflect(-L, N)
      a = angle(r, v.axis) - b.variation;
    }
    cosine = a <= 0 ? 1 : a >= 1.5707963 ? 0 : std::cos(a);
  }
  b.peak = strength * std::pow(cosine, double(m.shininess));
  return b;
}

struct Need {
  bool highlight = false;
  double segments = 1;
  /// As the control stage combines the lights (the largest diffuse need, the specular ones as a
  /// sum of squares): no edge or interior of the cluster gets a higher adaptive level.
  double summed = 1;
};

// levels.glsl's fdphongRegionNeed over the cluster's region.
Need regionNeed(const Region& r, const ClusterDraw& d, const std::vector<FrameLight>& lights) {
  const Config& c = d.config;
  const Material& m = d.material;
  const double errorTarget = std::max(double(c.errorTarget), 1e-3) / 255.0;
  const bool blinn = c.reflection == ReflectionModel::BlinnPhong;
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
  // 2CylinderEngine (8 lights, shininess 64) that turned 0 patch clusters at e16 into 288-385
  // (41 -> 99-126 ms). What it costs, measured: tests/gl/error_target_test.cpp holds the target
  // with the tier on, and the tier keeps within 0.1 dB of the path without it (cluster_test.cpp).
  const int groups = std::max(r.facingCount, 1);
  double specular[6] = {};
  double specular2 = 0;  // the sum over the lights of their largest specular need squared
  for (const FrameLight& light : lights) {
    Cone l = lightCone(light, r);
    double factor = factorBound(light, r);
    SpecularBound s = boundSpecular(light, m, blinn, r.n, l, r.v, factor);
    // The peak on each group: the cluster's one cone bounds them all, so only where it admits a
    // highlight are the groups asked.
    double peak[6];
    for (int g = 0; g < groups; ++g)
      peak[g] = r.facingCount > 0 && s.peak >= c.hTestThreshold
                    ? boundSpecular(light, m, blinn, r.facing[g], l, r.v, factor).peak
                    : s.peak;
    for (int g = 0; g < groups; ++g)
      if (peak[g] >= c.hTestThreshold) need.highlight = true;
    // Per edge: its normal cone is at most half the largest edge's normal angle, its light and view
    // cones at most the swing of the longest edge seen from the nearest point of the sphere.
    const double nEdge = std::min(r.edgeNormal, r.n.radius);
    const double lEdge = std::min(l.radius, int(light.position[3] + 0.5f) == kLightDirectional
                                                ? kConeSlack
                                                : edgeSwing(r.edgeLength, len(D3{light.position[0], light.position[1],
                                                                                 light.position[2]} - r.centre) -
                                                                              r.radius));
    const double vEdge = std::min(r.v.radius, edgeSwing(r.edgeLength, len(r.centre) - r.radius));
    double diffuse = std::max({light.colour[0] * m.diffuse.x, light.colour[1] * m.diffuse.y,
                               light.colour[2] * m.diffuse.z}) * std::min(factor, 1e6);
    // levels.glsl: no diffuse need where N.L <= 0 throughout (the cluster's cones hold every edge's
    // and triangle's), unless two-sided.
    if (!m.twoSided && r.n.radius < 1.5 && l.radius < 1.5 &&
        std::acos(std::clamp(dot(r.n.axis, l.axis) / (len(r.n.axis) * len(l.axis)), -1.0, 1.0)) - r.n.radius - l.radius >=
            1.5717963 + 1e-6)
      diffuse = 0;
    // Uniform levels hold a region without a highlight to its diffuse need scaled by L / K.
    const double diffuseScale = c.adaptive ? 1.0 : double(c.level) / kUniformDiffuseLevel;
    need.segments = std::max(need.segments, diffuseScale * 2 * (std::min(nEdge, 3.2) + std::min(lEdge, 3.2)) *
                                                std::sqrt(diffuse / (8 * errorTarget)));
    if (!c.adaptive) continue;  // a highlight puts a uniform region at the level: `highlight` says so
    const double variation = 2 * nEdge + lEdge + vEdge;
    double lightSpecular = 0;
    for (int g = 0; g < groups; ++g) {
      if (c.hTest && peak[g] < c.hTestThreshold) continue;
      lightSpecular = std::max(lightSpecular, kSpecularCalibration * 2 * variation *
                                                  std::sqrt(double(m.shininess) * peak[g] / (8 * errorTarget)));
    }
    specular2 += lightSpecular * lightSpecular;
    for (int g = 0; g < groups; ++g) {
      if (c.hTest && peak[g] < c.hTestThreshold) continue;
      specular[g] = std::max(specular[g], kSpecularCalibration * 2 * variation *
                                              std::sqrt(double(m.shininess) * peak[g] / (8 * errorTarget)));
    }
  }
  const double largest = *std::max_element(specular, specular + groups);
  need.summed = std::max(need.segments, std::sqrt(specular2));
  need.segments = std::max(need.segments, largest);
  return need;
}

// The screen cap's segments for the cluster's longest edge at its nearest depth (levels.glsl's
// fdphongScreenSegments bounds every edge and interior of it); < 0 where it gives no cap (the sphere
// reaches the eye).
double screenSegments(const Region& r, double longestEdge, const ClusterDraw& d) {
  const double depthMin = -r.centre.z - r.radius;
  if (!(depthMin > longestEdge)) return -1;
  const double pixels = longestEdge * d.camera.projection(1, 1) * 0.5 * d.camera.viewportHeight / depthMin;
  return pixels / std::max(double(d.config.pixelsPerEdge), 0.5);
}

// Whether no edge of the cluster can get a level above 1 (levels.glsl's fdphongEdgeLevel). The
// region's need, where it was computed, is left in `need` (clusterLevelBound takes it).
bool plain(const Cluster& k, const Region& r, double longestEdge, const ClusterDraw& d,
           const std::vector<FrameLight>& lights, std::optional<Need>& need) {
  const Config& c = d.config;
  if (c.mode == ShadingMode::Mixed) {
    // Mixed mode: Gouraud for the whole cluster when no point of it can show a highlight (the
    // per-triangle test in mixed.geom would clear every triangle of it). A cone too wide to bound
    // the normals bounds the specular term by its strength alone (boundSpecular).
    need = regionNeed(r, d, lights);
    return !need->highlight;
  }
  if (c.pattern == TessellationPattern::Lattice) return !c.adaptive && c.level <= 1;  // one level everywhere
  if (!c.adaptive && c.level <= 1) return true;
  bool screenCapped = false;
  {
    // The screen-space cap: every edge of the cluster is at most longestEdge long and at least
    // depthMin deep; under one pixel-per-edge step its level is 1 whatever the lighting asks
    // (adaptive levels; uniform ones cap only the diffuse level of regions without a highlight).
    const double screen = screenSegments(r, longestEdge, d);
    if (screen >= 0 && screen <= 0.999) {
      if (c.adaptive) return true;
      screenCapped = true;
    }
  }
  // Uniform levels: plain only without a possible highlight, which a wide normal cone cannot rule
  // out. Adaptive levels ask per edge: a wide cluster (a part's several faces) can still have only
  // short, flat edges, whose needs the edge-sized cones bound (the highlight bound is then "any").
  if (!c.adaptive && (k.normalAngle >= 1.5 || r.n.radius >= 1.5)) return false;
  need = regionNeed(r, d, lights);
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

// ClusterSet::twins: vertices grouped by the bits of their position and normal.
void findTwins(const MeshData& data, ClusterSet& set) {
  struct Key {
    std::uint32_t bits[6];
    bool operator==(const Key& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = 1469598103934665603ull;
      for (std::uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
      return h;
    }
  };
  const std::size_t n = data.positions.size();
  std::unordered_map<Key, std::vector<std::uint32_t>, Hash> groups;
  std::vector<const std::vector<std::uint32_t>*> groupOf(n);
  for (std::size_t v = 0; v < n; ++v) {
    Key k;
    const float values[6] = {data.positions[v].x, data.positions[v].y, data.positions[v].z,
                             data.normals[v].x,   data.normals[v].y,   data.normals[v].z};
    std::memcpy(k.bits, values, sizeof k.bits);
    groups[k].push_back(std::uint32_t(v));
  }
  for (auto& [key, members] : groups)
    for (std::uint32_t v : members) groupOf[v] = &members;
  set.twinStart.assign(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) {
    set.twinStart[v] = std::uint32_t(set.twins.size());
    for (std::uint32_t t : *groupOf[v])
      if (t != v) set.twins.push_back(t);
  }
  set.twinStart[n] = std::uint32_t(set.twins.size());
}

}  // namespace

ClusterSet buildClusters(const MeshData& data, std::vector<std::uint32_t>& indices) {
  static_assert(sizeof(Vec3) == 3 * sizeof(float), "meshoptimizer reads positions as packed float triples");
  ClusterSet set;
  set.vertexCount = std::uint32_t(data.positions.size());
  indices.clear();
  if (data.indices.empty()) return set;
  const std::size_t bound = meshopt_buildMeshletsBound(data.indices.size(), kClusterVertices, kClusterTriangles);
  std::vector<meshopt_Meshlet> meshlets(bound);
  std::vector<unsigned int> meshletVertices(bound * kClusterVertices);
  std::vector<unsigned char> meshletTriangles(bound * kClusterTriangles * 3);
  const float* positions = &data.positions[0].x;
  const std::size_t count = meshopt_buildMeshlets(meshlets.data(), meshletVertices.data(), meshletTriangles.data(),
                                                  data.indices.data(), data.indices.size(), positions,
                                                  data.positions.size(), sizeof(Vec3), kClusterVertices,
                                                  kClusterTriangles, 0.25f);
  indices.reserve(data.indices.size());
  for (std::size_t i = 0; i < count; ++i) {
    const meshopt_Meshlet& m = meshlets[i];
    const unsigned int* local = &meshletVertices[m.vertex_offset];
    const unsigned char* triangles = &meshletTriangles[m.triangle_offset];
    Cluster c;
    c.firstIndex = std::uint32_t(indices.size());
    c.indexCount = m.triangle_count * 3;
    double longest = 0, edgeNormals = 0;
    for (std::size_t t = 0; t < m.triangle_count; ++t) {
      std::uint32_t v[3];
      for (int k = 0; k < 3; ++k) indices.push_back(v[k] = local[triangles[t * 3 + std::size_t(k)]]);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = v[k], b = v[(k + 1) % 3];
        longest = std::max(longest, len(d3(data.positions[a]) - d3(data.positions[b])));
        D3 na = d3(data.normals[a]), nb = d3(data.normals[b]);
        edgeNormals = std::max(edgeNormals, len(na) > 0 && len(nb) > 0 ? angle(na, nb) : kNoBound);
      }
    }
    c.longestEdge = float(longest * (1 + 1e-6));
    c.edgeNormalAngle = float(edgeNormals + 1e-4);
    meshopt_Bounds b = meshopt_computeMeshletBounds(local, triangles, m.triangle_count, positions,
                                                    data.positions.size(), sizeof(Vec3));
    c.centre = {b.center[0], b.center[1], b.center[2]};
    c.radius = b.radius * (1 + 1e-6f);
    c.coneApex = {b.cone_apex[0], b.cone_apex[1], b.cone_apex[2]};
    c.coneAxis = {b.cone_axis[0], b.cone_axis[1], b.cone_axis[2]};
    c.coneCutoff = b.cone_cutoff;
    c.firstVertex = std::uint32_t(set.vertices.size());
    c.vertexCount = m.vertex_count;
    set.vertices.insert(set.vertices.end(), local, local + m.vertex_count);
    normalCone(data, local, m.vertex_count, c);
    facingCones(data, local, triangles, m.triangle_count, c);
    set.clusters.push_back(c);
  }
  findTwins(data, set);
  return set;
}

// The highest level any edge or interior of a patch cluster can get (classifyClusters' `levels`);
// `known`: its region's need, if plain() computed it.
int clusterLevelBound(const Region& r, double longestEdge, const ClusterDraw& d, const std::vector<FrameLight>& lights,
                      const std::optional<Need>& known, int highest) {
  const Config& c = d.config;
  // Test builds' defines may raise any level (FDPHONG_TEST_MIN_EDGE_LEVEL): no bound.
  if (!c.adaptive || c.mode != ShadingMode::Subdivision || !c.extraDefines.empty()) return highest;
  double need = known ? known->summed : regionNeed(r, d, lights).summed;
  if (const double screen = screenSegments(r, longestEdge, d); screen >= 0) need = std::min(need, std::max(screen, 1.0));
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
  std::vector<FrameLight> lights;
  for (std::size_t i : packingOrder(d.lights)) lights.push_back(packLight(d.lights[i], d.camera.view));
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
    r.v = {r.centre * -1.0, distance > r.radius ? std::asin(r.radius / distance) + kConeSlack : kNoBound};
    r.n = {transformVector(mv, d3(k.normalAxis)), s.conformal ? double(k.normalAngle) + kConeSlack : kNoBound};
    if (s.conformal)
      for (int g = 0; g < k.facingCones; ++g)
        r.facing[r.facingCount++] = {transformVector(mv, d3(k.facingAxis[g])), double(k.facingAngle[g]) + kConeSlack};
    r.edgeNormal = s.conformal ? 0.6 * double(k.edgeNormalAngle) + kConeSlack : kNoBound;
    r.edgeLength = double(k.longestEdge) * s.scale;
    std::optional<Need> need;
    if (plain(k, r, k.longestEdge * s.scale, d, lights, need)) {
      kinds[i] = ClusterKind::Plain;
    } else if (levels && c.mode == ShadingMode::Subdivision) {
      (*levels)[i] =
          std::uint8_t(clusterLevelBound(r, k.longestEdge * s.scale, d, lights, need, std::min(highestLevel, 255)));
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
