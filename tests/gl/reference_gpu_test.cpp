// The GPU checked against the CPU model (issue 7): the evaluation stage's generated vertices, read
// back by transform feedback (Renderer::capture), for seeded random triangles at every level
// L = 1..64 and both patterns, against the forward-difference lattice of the CPU model
//     P(i, j) = Va + (i/L) (Vb - Va) + (j/L) (Vc - Vb),   0 <= j <= i <= L
// (include/fdphong/reference/subdivision.hpp), evaluated in double from the same float corners.
//
// Lattice pattern: the GPU evaluates integer (i, j); each distinct captured vertex is matched to
// its lattice point and compared with P(i, j). Native pattern: the lattice coordinates come from
// GL's tessellator, i = fl(fl(v + w) L), j = fl(w L), which the CPU cannot know bit for bit. They
// are recovered from the captured vertex itself (weighted least squares over its 3 eye and 4 clip
// components), checked to be GL's triangle-domain pattern (GL 4.6 §11.2.2.1, equal spacing:
// concentric rings) within 2^-10 L lattice units (llvmpipe's tessellator, a port of the D3D11
// reference one, places points in fixed point; measured: 3.2e-4 L at most), and the model is
// evaluated there. Patch-edge vertices of both patterns come from integer steps (recovery), so
// they are compared with the exact lattice point, no recovered coordinate involved.
//
// Position bound, per component c (eye x, y, z and clip x, y, z, w), derived from what the shaders
// compute in float32 (subdivision.tesc, subdivision.tese, forward_difference.glsl):
//     dy = (Vb - Va) * (1.0 / L)           sub, reciprocal (GLSL: 2.5 ulp), mul   -> 7u relative
//     V  = Va + i * dy + j * dx            mul, 2 adds (any association, FMA or not): Va gets
//                                          2 roundings, each product term 7u + 3u = 10u
//     edge: e0 + (e1 - e0) * (k / n)       precise: sub, div (2.5 ulp), mul, add -> 8u
// with u = 2^-24, so |GPU - P| <= 10 u M_c, M_c = |Va| + i |dy| + j |dx| (to first order). Every
// M_c of a patch is at most S_c = max_k |V_k,c| + 2 max_edges |dV_c|, and u S_c < ulp(S_c), so
//     |GPU - P|_c <= 10 ulp(S_c)                                          (kUlpBound)
// Native interior vertices are compared at least-squares coordinates: the weighted residual's
// max norm is at most its 2-norm over 7 components, so the bound there is 10 sqrt(7) < 27 ulp(S_c).
// The corners are exact: eye space is the object space (identity view), and recovery computes
// k = 0 and k = n from the endpoints themselves (asserted bit for bit).
//
// Colours: the lit diffuse and specular (linear) against a double mirror of fdphongLight()
// (shaders/include/lighting.glsl, Phong reflection) at the model's point and interpolated normal,
// with the uniform values the renderer uploads: within 1/255 per channel.
// Counts per patch: primitives and distinct vertices of each pattern against their formulas.
#include "gl_fixture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <vector>

namespace fdphong::testing {
namespace {

constexpr double kUlpBound = 10.0;  // lattice points and patch-edge points
constexpr double kUlpBoundRecovered = 27.0;  // native interior points at recovered coordinates
constexpr double kColourBound = 1.0 / 255.0;
constexpr int kMaxLevel = 64;
constexpr int kComponents = 7;  // eye xyz, clip xyzw

/// ulp of a float of magnitude s: 2^(floor(log2 s) - 23), at least the smallest subnormal.
double ulpOf(double s) {
  if (!(s > 0)) return std::ldexp(1.0, -149);
  int e = 0;
  std::frexp(s, &e);  // s = f 2^e, f in [0.5, 1): floor(log2 s) = e - 1
  return std::ldexp(1.0, std::max(e - 24, -149));
}

struct D3 {
  double x = 0, y = 0, z = 0;
};
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
D3 operator*(D3 a, D3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 toD3(Vec3 v) { return {v.x, v.y, v.z}; }

// ---- the scene -------------------------------------------------------------------------------

struct Corner {
  Vec3 position;  // eye space = object space (identity view and model)
  Vec3 normal;
};
using Triangle = std::array<Corner, 3>;

/// Seeded random triangles in front of the eye, a tiny one and one far from the origin (large
/// coordinates, small differences). Slivers are rejected so that recovering (i, j) is well posed.
std::vector<Triangle> randomTriangles(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<Triangle> out;
  auto add = [&](Vec3 centre, float radius) {
    for (;;) {
      Triangle t;
      for (Corner& c : t) {
        c.position = centre + Vec3{unit(rng), unit(rng), 0.5f * unit(rng)} * radius;
        c.normal = Vec3{0.6f * unit(rng), 0.6f * unit(rng), 1.0f + 0.3f * unit(rng)};
      }
      Vec3 e1 = t[1].position - t[0].position, e2 = t[2].position - t[0].position, e3 = t[2].position - t[1].position;
      float longest = std::max({dot(e1, e1), dot(e2, e2), dot(e3, e3)});
      if (length(cross(e1, e2)) > 0.25f * longest) {
        out.push_back(t);
        return;
      }
    }
  };
  for (int k = 0; k < 5; ++k) {
    add({1.2f * unit(rng), 1.2f * unit(rng), -4.5f + 1.5f * unit(rng)}, 0.4f + 0.8f * std::fabs(unit(rng)));
  }
  add({0.3f, -0.2f, -2.0f}, 1e-3f);
  add({24.0f, -17.0f, -80.0f}, 6.0f);
  return out;
}

std::vector<Light> sceneLights() {
  Light point;
  point.type = LightType::Point;
  point.position = {1.5f, 2.0f, 1.0f};
  point.colour = {1.0f, 0.9f, 0.8f};
  point.intensity = 1.2f;
  point.linearAttenuation = 0.05f;
  point.quadraticAttenuation = 0.01f;
  Light directional;
  directional.type = LightType::Directional;
  directional.direction = {-0.3f, -0.4f, -1.0f};
  directional.colour = {0.3f, 0.35f, 0.4f};
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {-1.0f, 0.5f, 0.0f};
  spot.direction = {0.2f, -0.1f, -1.0f};
  spot.colour = {0.8f, 0.8f, 1.0f};
  spot.spotInnerDegrees = 15.0f;
  spot.spotOuterDegrees = 25.0f;
  spot.quadraticAttenuation = 0.02f;
  return {point, directional, spot};
}

Material sceneMaterial() {
  Material m;
  m.ambient = {0.05f, 0.04f, 0.03f};
  m.diffuse = {0.6f, 0.5f, 0.4f};
  m.specular = {0.8f, 0.8f, 0.8f};
  m.shininess = 48.0f;
  return m;
}

// ---- the CPU mirror of fdphongLight(), in double --------------------------------------------

/// A light as the uniform block holds it (the renderer's conversion, identity view).
struct UploadedLight {
  int type = 1;
  D3 position, direction, colour;
  double cosOuter = 0, cosInner = 0;
  double attenuation[3] = {1, 0, 0};
};

UploadedLight upload(const Light& l) {
  const float degrees = 3.14159265358979f / 180.0f;  // as src/shading/renderer.cpp fills the block
  UploadedLight u;
  u.type = l.type == LightType::Directional ? 0 : l.type == LightType::Point ? 1 : 2;
  u.position = toD3(l.position);
  u.direction = toD3(normalize(l.direction));
  u.colour = toD3(l.colour * l.intensity);
  u.cosOuter = double(std::cos(l.spotOuterDegrees * degrees));
  u.cosInner = double(std::cos(l.spotInnerDegrees * degrees));
  u.attenuation[0] = l.constantAttenuation;
  u.attenuation[1] = l.linearAttenuation;
  u.attenuation[2] = l.quadraticAttenuation;
  return u;
}

double smoothstep(double e0, double e1, double x) {
  double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

struct Lit {
  D3 diffuse, specular;
};

Lit lightCpu(const std::vector<UploadedLight>& lights, const Material& m, D3 p, D3 n) {
  Lit lit{toD3(m.ambient), {}};
  double nn = dot(n, n);
  if (!(nn > 1e-30)) return lit;
  n = n * (1.0 / std::sqrt(nn));
  double pp = dot(p, p);
  D3 v = pp > 0 ? p * (-1.0 / std::sqrt(pp)) : D3{0, 0, 1};
  for (const UploadedLight& light : lights) {
    D3 l;
    double factor = 1;
    if (light.type == 0) {
      l = light.direction * -1.0;
    } else {
      D3 toLight = light.position - p;
      double d = std::sqrt(dot(toLight, toLight));
      l = d > 0 ? toLight * (1.0 / d) : D3{0, 0, 1};
      double k = light.attenuation[0] + d * (light.attenuation[1] + d * light.attenuation[2]);
      factor = k > 0 ? 1.0 / k : 1.0;
      if (light.type == 2) {
        double c = -dot(l, light.direction);
        factor *= smoothstep(light.cosOuter, std::max(light.cosInner, light.cosOuter + 1e-4), c);
      }
    }
    double ndotl = dot(n, l);
    if (ndotl <= 0 || factor <= 0) continue;
    D3 colour = light.colour * factor;
    lit.diffuse = lit.diffuse + colour * toD3(m.diffuse) * ndotl;
    D3 r = l * -1.0 + n * (2.0 * ndotl);  // reflect(-l, n)
    double s = std::max(dot(r, v), 0.0);
    lit.specular = lit.specular + colour * toD3(m.specular) * std::pow(s, double(m.shininess));
  }
  return lit;
}

// ---- the patterns ----------------------------------------------------------------------------

std::uint64_t nativePrimitives(int L) { return L % 2 == 0 ? 3ull * L * L / 2 : (3ull * L * L - 1) / 2; }

/// GL's triangle domain at inner = outer = L, equal spacing, in lattice coordinates
/// (i, j) = (L (v + w), L w): ring k (k = 0 outermost) has L - 2k segments per edge between the
/// corners (v, w) = (2k/3L, 2k/3L), (1 - 4k/3L, 2k/3L), (2k/3L, 1 - 4k/3L); for even L the last
/// ring is the centre.
std::vector<std::array<double, 2>> nativeDomain(int L) {
  std::vector<std::array<double, 2>> points;
  for (int k = 0; 2 * k <= L; ++k) {
    const double a = 2.0 * k / 3.0;
    const std::array<double, 2> c[3] = {{2 * a, a}, {L - a, a}, {L - a, L - 2 * a}};
    const int m = L - 2 * k;
    if (m == 0) {
      points.push_back(c[0]);
      continue;
    }
    for (int e = 0; e < 3; ++e) {
      const auto& p = c[e];
      const auto& q = c[(e + 1) % 3];
      for (int t = 0; t < m; ++t) {
        points.push_back({p[0] + (q[0] - p[0]) * t / m, p[1] + (q[1] - p[1]) * t / m});
      }
    }
  }
  return points;
}

/// A lattice point on the patch's boundary: every patch-edge vertex is computed from integers.
bool onPatchEdge(double i, double j, int L) {
  auto integral = [](double x) { return x == std::round(x); };
  return integral(i) && integral(j) && (j == 0 || i == L || i == j);
}

// ---- the CPU model of one patch --------------------------------------------------------------

/// P(i, j) of one patch for the 7 compared components, in double, and the magnitudes S_c.
struct PatchModel {
  int level = 1;
  double a[kComponents], b[kComponents], c[kComponents];  // P = a + i b + j c
  double scale[kComponents];  // S_c
  D3 n0, n1, n2;

  PatchModel(const Triangle& t, const Vec4 clip[3], int L) : level(L) {
    double v[3][kComponents];
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = t[std::size_t(k)].position;
      const double comps[kComponents] = {p.x, p.y, p.z, clip[k].x, clip[k].y, clip[k].z, clip[k].w};
      std::copy(comps, comps + kComponents, v[k]);
    }
    for (int q = 0; q < kComponents; ++q) {
      a[q] = v[0][q];
      b[q] = (v[1][q] - v[0][q]) / L;
      c[q] = (v[2][q] - v[1][q]) / L;
      double corner = std::max({std::fabs(v[0][q]), std::fabs(v[1][q]), std::fabs(v[2][q])});
      double edge =
          std::max({std::fabs(v[1][q] - v[0][q]), std::fabs(v[2][q] - v[1][q]), std::fabs(v[2][q] - v[0][q])});
      scale[q] = std::max(corner + 2 * edge, 1e-30);
    }
    n0 = toD3(t[0].normal);
    n1 = toD3(t[1].normal);
    n2 = toD3(t[2].normal);
  }
  double at(int q, double i, double j) const { return a[q] + i * b[q] + j * c[q]; }
  D3 eye(double i, double j) const { return {at(0, i, j), at(1, i, j), at(2, i, j)}; }
  D3 normal(double i, double j) const { return n0 + (n1 - n0) * (i / level) + (n2 - n1) * (j / level); }

  /// (i, j) minimising sum_c ((obs_c - P_c(i, j)) / S_c)^2.
  std::array<double, 2> recover(const double obs[kComponents]) const {
    double bb = 0, bc = 0, cc = 0, br = 0, cr = 0;
    for (int q = 0; q < kComponents; ++q) {
      double w = 1.0 / (scale[q] * scale[q]);
      double r = obs[q] - a[q];
      bb += w * b[q] * b[q];
      bc += w * b[q] * c[q];
      cc += w * c[q] * c[q];
      br += w * b[q] * r;
      cr += w * c[q] * r;
    }
    double det = bb * cc - bc * bc;
    return {(br * cc - bc * cr) / det, (bb * cr - bc * br) / det};
  }
};

// ---- the test --------------------------------------------------------------------------------

struct Worst {
  double ulps = 0;  // max |GPU - P| / ulp(S_c), positions
  double ulpsRecovered = 0;  // same, native interior at recovered coordinates
  double colour = 0;  // max |GPU - CPU| of a colour channel, in 1/255 units
  double domain = 0;  // native: max distance of recovered (i, j) from GL's domain point, over L
  std::uint64_t vertices = 0;
};

class ReferenceGpu : public ::testing::Test {
 protected:
  void SetUp() override {
    auto t = OffscreenTarget::create(context(), 16, 16);
    ASSERT_TRUE(t) << t.error();
    target = std::make_unique<OffscreenTarget>(std::move(t).value());
    for (const Light& l : sceneLights()) lights.push_back(upload(l));
  }

  Config config(TessellationPattern pattern, int level) const {
    Config c;
    c.mode = ShadingMode::Subdivision;
    c.pattern = pattern;
    c.level = level;
    c.hTest = false;  // every patch at the uniform level
    c.cullBackFaces = false;  // random windings
    c.clip = false;  // the far triangle too
    return c;
  }

  // One patch per capture: which patch a captured vertex belongs to is then never in doubt.
  void checkPattern(TessellationPattern pattern, Worst& worst) {
    const int maxLevel = std::min(kMaxLevel, context().info().maxTessGenLevel);
    auto r = Renderer::create(context(), config(pattern, 1));
    ASSERT_TRUE(r) << r.error();
    Renderer renderer = std::move(r).value();
    Camera camera;  // identity view: eye space is the object space, so the corners are exact
    camera.projection = perspective(40.0f * 3.14159265358979f / 180.0f, 1.0f, 0.05f, 100.0f);
    camera.viewportWidth = camera.viewportHeight = 16;
    renderer.setCamera(camera);
    ASSERT_TRUE(renderer.setLights(sceneLights()));
    ASSERT_TRUE(renderer.setMaterial(sceneMaterial()));

    std::vector<std::unique_ptr<Mesh>> meshes;
    const std::vector<Triangle> triangles = randomTriangles(20240607u);
    for (const Triangle& t : triangles) {
      MeshData data;
      for (const Corner& c : t) {
        data.positions.push_back(c.position);
        data.normals.push_back(c.normal);
        data.texCoords.push_back({0, 0});
      }
      data.indices = {0, 1, 2};
      auto m = Mesh::create(context(), data);
      ASSERT_TRUE(m) << m.error();
      meshes.push_back(std::make_unique<Mesh>(std::move(m).value()));
    }

    for (int L = 1; L <= maxLevel; ++L) {
      ASSERT_TRUE(renderer.setConfig(config(pattern, L)));
      for (std::size_t t = 0; t < triangles.size(); ++t) {
        target->bind();
        auto captured = renderer.capture(*meshes[t]);
        ASSERT_TRUE(captured) << captured.error();
        checkPatch(pattern, L, triangles[t], *captured, worst);
        if (::testing::Test::HasFatalFailure() || ::testing::Test::HasFailure()) {
          FAIL() << patternName(pattern) << " level " << L << " triangle " << t;
        }
      }
    }
  }

  void checkPatch(TessellationPattern pattern, int L, const Triangle& tri,
                  const std::vector<Renderer::CapturedVertex>& captured, Worst& worst) {
    const bool lattice = pattern == TessellationPattern::Lattice;
    const std::uint64_t l = std::uint64_t(L);
    const std::uint64_t primitives = lattice ? 2 * l * l : nativePrimitives(L);
    ASSERT_EQ(captured.size(), 3 * primitives) << "primitives per patch";

    // Distinct vertices by the bits of (clip, eye); every captured copy agrees on the rest.
    std::map<std::array<std::uint32_t, kComponents>, std::size_t> distinct;
    std::size_t proper = 0;
    for (std::size_t k = 0; k < captured.size(); ++k) {
      const auto& v = captured[k];
      ASSERT_EQ(v.outerLevels[0], float(L));
      ASSERT_EQ(v.outerLevels[1], float(L));
      ASSERT_EQ(v.outerLevels[2], float(L));
      ASSERT_EQ(v.innerLevel, float(L));
      std::array<std::uint32_t, kComponents> key;
      const float comps[kComponents] = {v.eye.x, v.eye.y, v.eye.z, v.clip.x, v.clip.y, v.clip.z, v.clip.w};
      std::memcpy(key.data(), comps, sizeof comps);
      distinct.emplace(key, k);
      if (k % 3 == 2) {
        auto same = [](const Vec4& a, const Vec4& b) { return std::memcmp(&a, &b, sizeof a) == 0; };
        const Vec4 &a = captured[k - 2].clip, &b = captured[k - 1].clip, &c = v.clip;
        if (!same(a, b) && !same(b, c) && !same(a, c)) ++proper;
      }
    }
    const std::uint64_t h = l / 2;
    const std::uint64_t vertices =
        lattice ? (l + 1) * (l + 2) / 2 : (L % 2 == 0 ? 3 * h * (h + 1) + 1 : 3 * (h + 1) * (h + 1));
    ASSERT_EQ(distinct.size(), vertices) << "distinct vertices per patch";
    if (lattice)
      ASSERT_EQ(proper, l * l) << "non-degenerate triangles per patch";
    else
      ASSERT_EQ(proper, primitives);

    // The corners, bit for bit (recovery: k = 0 and k = n are the endpoints themselves).
    Vec4 clip[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = tri[std::size_t(k)].position;
      auto it = std::find_if(captured.begin(), captured.end(),
                             [&](const Renderer::CapturedVertex& v) { return std::memcmp(&v.eye, &p, sizeof p) == 0; });
      ASSERT_NE(it, captured.end()) << "corner " << k << " not generated exactly";
      clip[k] = it->clip;
    }
    const PatchModel model(tri, clip, L);

    std::vector<std::array<double, 2>> domain;
    std::map<std::array<int, 2>, std::vector<std::size_t>> cells;  // native domain points by unit cell
    if (!lattice) {
      domain = nativeDomain(L);
      ASSERT_EQ(domain.size(), vertices);
      for (std::size_t d = 0; d < domain.size(); ++d) {
        cells[{int(std::floor(domain[d][0])), int(std::floor(domain[d][1]))}].push_back(d);
      }
    }
    std::vector<bool> hit(lattice ? vertices : domain.size(), false);
    const double tolerance = double(L) * std::ldexp(1.0, -10);

    for (const auto& entry : distinct) {
      const auto& v = captured[entry.second];
      const double obs[kComponents] = {v.eye.x, v.eye.y, v.eye.z, v.clip.x, v.clip.y, v.clip.z, v.clip.w};
      const std::array<double, 2> recovered = model.recover(obs);
      double i = 0, j = 0, bound = kUlpBound;
      bool atRecovered = false;
      if (lattice) {
        i = std::round(recovered[0]);
        j = std::round(recovered[1]);
        ASSERT_LT(std::fabs(recovered[0] - i), 0.01);
        ASSERT_LT(std::fabs(recovered[1] - j), 0.01);
        ASSERT_TRUE(j >= 0 && j <= i && i <= L) << i << ", " << j;
        const std::size_t index = std::size_t(i * (i + 1) / 2 + j);
        ASSERT_FALSE(hit[index]) << "lattice point (" << i << ", " << j << ") generated twice";
        hit[index] = true;
      } else {
        std::size_t best = domain.size();
        double bestDistance = 1e300;
        const int ci = int(std::floor(recovered[0])), cj = int(std::floor(recovered[1]));
        for (int di = -1; di <= 1; ++di) {
          for (int dj = -1; dj <= 1; ++dj) {
            auto it = cells.find({ci + di, cj + dj});
            if (it == cells.end()) continue;
            for (std::size_t d : it->second) {
              double dist = std::hypot(recovered[0] - domain[d][0], recovered[1] - domain[d][1]);
              if (dist < bestDistance) bestDistance = dist, best = d;
            }
          }
        }
        ASSERT_LT(best, domain.size()) << "no domain point near (" << recovered[0] << ", " << recovered[1] << ")";
        ASSERT_LE(bestDistance, tolerance)
            << "(" << recovered[0] << ", " << recovered[1] << ") is not GL's domain point (" << domain[best][0] << ", "
            << domain[best][1] << ")";
        ASSERT_FALSE(hit[best]) << "domain point generated twice";
        hit[best] = true;
        worst.domain = std::max(worst.domain, bestDistance / L);
        if (onPatchEdge(domain[best][0], domain[best][1], L)) {
          i = domain[best][0];
          j = domain[best][1];
        } else {
          i = recovered[0];
          j = recovered[1];
          bound = kUlpBoundRecovered;
          atRecovered = true;
        }
      }

      for (int q = 0; q < kComponents; ++q) {
        const double err = std::fabs(obs[q] - model.at(q, i, j)) / ulpOf(model.scale[q]);
        ASSERT_LE(err, bound) << "component " << q << " at (" << i << ", " << j << "): GPU " << obs[q] << ", CPU "
                              << model.at(q, i, j);
        double& max = atRecovered ? worst.ulpsRecovered : worst.ulps;
        max = std::max(max, err);
      }

      const Lit cpu = lightCpu(lights, sceneMaterial(), model.eye(i, j), model.normal(i, j));
      const double gpu[6] = {v.diffuse.x, v.diffuse.y, v.diffuse.z, v.specular.x, v.specular.y, v.specular.z};
      const double ref[6] = {cpu.diffuse.x,  cpu.diffuse.y,  cpu.diffuse.z,
                             cpu.specular.x, cpu.specular.y, cpu.specular.z};
      for (int q = 0; q < 6; ++q) {
        const double err = std::fabs(gpu[q] - ref[q]);
        ASSERT_LE(err, kColourBound) << "colour channel " << q << " at (" << i << ", " << j << "): GPU " << gpu[q]
                                     << ", CPU " << ref[q];
        worst.colour = std::max(worst.colour, err * 255.0);
      }
      ++worst.vertices;
    }
    ASSERT_TRUE(std::all_of(hit.begin(), hit.end(), [](bool b) { return b; })) << "a domain point is missing";
  }

  void report(const char* name, const Worst& w) {
    std::printf("[reference-gpu] %s: %llu distinct vertices checked; max position error %.3f ulp(S) (bound %.0f)", name,
                static_cast<unsigned long long>(w.vertices), w.ulps, kUlpBound);
    if (w.ulpsRecovered > 0 || w.domain > 0) {
      std::printf(
          ", interior at recovered coordinates %.3f ulp(S) (bound %.0f), max distance from GL's domain point %.3g",
          w.ulpsRecovered, kUlpBoundRecovered, w.domain);
    }
    std::printf("; max colour error %.4f/255 (bound 1/255)\n", w.colour);
    RecordProperty(std::string(name) + "_max_ulp", std::to_string(std::max(w.ulps, w.ulpsRecovered)));
    RecordProperty(std::string(name) + "_max_colour_255", std::to_string(w.colour));
  }

  std::unique_ptr<OffscreenTarget> target;
  std::vector<UploadedLight> lights;
};

TEST_F(ReferenceGpu, LatticePatternMatchesTheForwardDifferenceLattice) {
  Worst worst;
  checkPattern(TessellationPattern::Lattice, worst);
  report("lattice", worst);
}

TEST_F(ReferenceGpu, NativePatternMatchesTheModelAtItsTessellationCoordinates) {
  Worst worst;
  checkPattern(TessellationPattern::Native, worst);
  report("native", worst);
}

TEST(ReferenceGpuModel, NativeDomainHasTheTessellatorsCounts) {
  const std::size_t invocations[] = {3, 7, 12, 19, 27, 37, 48, 61};
  for (int L = 1; L <= 8; ++L) EXPECT_EQ(nativeDomain(L).size(), invocations[L - 1]) << "level " << L;
  EXPECT_EQ(ulpOf(1.0), std::ldexp(1.0, -23));
  EXPECT_EQ(ulpOf(1.5), std::ldexp(1.0, -23));
  EXPECT_EQ(ulpOf(0.75), std::ldexp(1.0, -24));
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
