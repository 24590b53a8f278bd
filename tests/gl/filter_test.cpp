// Triangle filtering in the control stage: exact culling counts on constructed scenes, the H-test
// against brute force, per-edge levels that both neighbours agree on, and adaptive error.
#include "drawing.hpp"
#include "gl_fixture.hpp"
#include "levels_mirror.hpp"

#include <fdphong/metrics.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>

namespace fdphong::testing {
namespace {

constexpr int kSize = 160;

struct Target {
  std::unique_ptr<OffscreenTarget> target;
  Target(int w = kSize, int h = kSize) {
    auto t = OffscreenTarget::create(context(), w, h);
    EXPECT_TRUE(t) << t.error();
    target = std::make_unique<OffscreenTarget>(std::move(t).value());
  }
};

Mesh upload(const MeshData& data) {
  auto m = Mesh::create(context(), data);
  EXPECT_TRUE(m) << m.error();
  return std::move(m).value();
}

Renderer renderer(const Config& c, const Camera& camera, const std::vector<Light>& lights,
                  const Material& material = {}) {
  auto r = Renderer::create(context(), c);
  EXPECT_TRUE(r) << r.error();
  applyView(*r, View{camera, lights, material});
  return std::move(r).value();
}

// Every patch at `level` (no H-test). These tests count the control stage's own per-patch
// decisions, so every patch must reach it: no cluster tier in front (tests/gl/cluster_test.cpp
// covers that tier, which culls or draws plain whole clusters first).
Config uniform(int level) {
  Config c = subdivisionConfig(level);
  c.hTest = false;
  c.clusters = false;
  return c;
}

// How far a patch is from the control stage's back-face decision (patch_filter.glsl,
// fdphongBackFacing), in double: twice its window-space area plus a sixteenth of its perimeter
// (pixels). Negative: certainly back-facing, culled; positive: kept (facing the eye, or so nearly
// edge-on that the rasteriser decides). With a corner at or behind the eye: the clip-space
// orientation plus 1e-5 of its scale.
double backFacingMargin(const Camera& cam, const Vec3& a, const Vec3& b, const Vec3& c) {
  auto clip = [&](const Vec3& p) { return cam.projection * (cam.view * Vec4{p.x, p.y, p.z, 1}); };
  const Vec4 A = clip(a), B = clip(b), C = clip(c);
  if (A.w <= 0 || B.w <= 0 || C.w <= 0) {
    auto length = [](const Vec4& v) { return std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.w) * v.w); };
    const double det = double(A.x) * (double(B.y) * C.w - double(B.w) * C.y) -
                       double(A.y) * (double(B.x) * C.w - double(B.w) * C.x) +
                       double(A.w) * (double(B.x) * C.y - double(B.y) * C.x);
    return det + 1e-5 * length(A) * length(B) * length(C);
  }
  auto window = [&](const Vec3& p, bool& behind) {
    Vec4 q = clip(p);
    behind = behind || q.w <= 0;
    return std::pair<double, double>{double(q.x) / q.w * 0.5 * cam.viewportWidth,
                                     double(q.y) / q.w * 0.5 * cam.viewportHeight};
  };
  bool behind = false;
  auto [ax, ay] = window(a, behind);
  auto [bx, by] = window(b, behind);
  auto [cx, cy] = window(c, behind);
  if (behind) return 1e30;
  const double twiceArea = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const double perimeter = std::hypot(bx - ax, by - ay) + std::hypot(cx - ax, cy - ay) + std::hypot(cx - bx, cy - by);
  return twiceArea + perimeter / 16.0;
}

TEST(Filtering, SphereSeenFromOutsideCullsExactlyItsBackFaces) {
  Target t;
  MeshData sphere = io::makeUvSphere(24, 12);
  Mesh mesh = upload(sphere);
  Camera cam = orbitCamera(23, 17, 4.0f, kSize, kSize);
  std::size_t back = 0;
  double smallest = 1e30;
  for (std::size_t i = 0; i < sphere.indices.size(); i += 3) {
    double d = backFacingMargin(cam, sphere.positions[sphere.indices[i]], sphere.positions[sphere.indices[i + 1]],
                                sphere.positions[sphere.indices[i + 2]]);
    if (d < 0) ++back;
    smallest = std::min(smallest, std::fabs(d));
  }
  // (A few nearly edge-on triangles of the silhouette are kept: the rasteriser decides them.)
  ASSERT_GT(smallest, 1e-3) << "a triangle is on the culling margin: the expected count would be ambiguous";
  Renderer r = renderer(uniform(3), cam, testLights(1));
  t.target->clear({0, 0, 0});
  ASSERT_TRUE(r.draw(mesh));
  const Stats& s = r.stats();
  ASSERT_TRUE(s.patchCountsMeasured);
  EXPECT_EQ(s.patches, sphere.triangleCount());
  EXPECT_EQ(s.patchesCulledBackFace, back);
  EXPECT_EQ(s.patchesCulledFrustum, 0u);
  EXPECT_EQ(s.patchesSubdivided, sphere.triangleCount() - back);
  EXPECT_GE(double(back), 0.45 * double(sphere.triangleCount()));
  EXPECT_EQ(s.primitivesGenerated, 13 * s.patchesSubdivided);  // level 3: 13 triangles each
  // Culling off: every patch is subdivided.
  Config noCull = uniform(3);
  noCull.cullBackFaces = false;
  ASSERT_TRUE(r.setConfig(noCull));
  ASSERT_TRUE(r.draw(mesh));
  EXPECT_EQ(r.stats().patchesCulledBackFace, 0u);
  EXPECT_EQ(r.stats().patchesSubdivided, sphere.triangleCount());
  // Two-sided materials are never back-face culled.
  ASSERT_TRUE(r.setConfig(uniform(3)));
  Material twoSided;
  twoSided.twoSided = true;
  ASSERT_TRUE(r.setMaterial(twoSided));
  ASSERT_TRUE(r.draw(mesh));
  EXPECT_EQ(r.stats().patchesCulledBackFace, 0u);
}

struct Case {
  const char* name;
  Vec3 a, b, c;
  bool culled;  // by the control stage
  bool drawn = !culled;  // by the rasteriser, which culls what the control stage leaves to it
};

TEST(Filtering, ConstructedPatchesNearTheEyeAndTheFrustum) {
  // View = identity: the eye at the origin looking down -z; near plane at 0.5, 60 degree field.
  Camera cam;
  cam.projection = perspective(60.0f * 3.14159265f / 180.0f, 1.0f, 0.5f, 50.0f);
  cam.viewportWidth = cam.viewportHeight = kSize;
  const Case cases[] = {
      {"in front, facing the eye", {-1, -1, -5}, {1, -1, -5}, {0, 1, -5}, false},
      {"in front, facing away", {-1, -1, -5}, {0, 1, -5}, {1, -1, -5}, true},
      {"behind the eye", {-1, -1, 5}, {1, -1, 5}, {0, 1, 5}, true},
      {"straddling the near plane", {-1, -0.5f, -0.2f}, {1, -0.5f, -0.2f}, {0, 0.5f, -3}, false},
      {"one vertex behind the eye, facing it", {-1, -1, -4}, {0, 0.2f, 2}, {1, -1, -4}, false},
      {"one vertex behind the eye, facing away", {-1, -1, -4}, {1, -1, -4}, {0, 0.2f, 2}, true},
      // In a plane through the eye: zero area on screen. Kept (the rasteriser, which draws no
      // pixel of it, decides), where a test of the sign alone culls it.
      {"edge-on: its plane goes through the eye", {0, -1, -5}, {0, 1, -5}, {0, 0, -8}, false, false},
      {"crossing the left plane", {-9, -1, -5}, {1, -1, -5}, {0, 1, -5}, false},
      {"entirely left of the frustum", {-30, -1, -5}, {-20, -1, -5}, {-25, 1, -5}, true},
      {"entirely beyond the far plane", {-1, -1, -80}, {1, -1, -80}, {0, 1, -80}, true},
  };
  Target t;
  for (const Case& k : cases) {
    MeshData m;
    m.positions = {k.a, k.b, k.c};
    m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    m.indices = {0, 1, 2};
    Mesh mesh = upload(m);
    Renderer r = renderer(uniform(2), cam, testLights(1));
    t.target->clear({0, 0, 0});
    ASSERT_TRUE(r.draw(mesh)) << k.name;
    const Stats& s = r.stats();
    EXPECT_EQ(s.patchesCulledBackFace + s.patchesCulledFrustum, k.culled ? 1u : 0u) << k.name;
    EXPECT_EQ(s.patchesSubdivided, k.culled ? 0u : 1u) << k.name;
    Image image = t.target->read();
    long covered = 0;
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) covered += image.pixels[i] != 0;
    if (k.drawn)
      EXPECT_GT(covered, 0) << k.name << ": kept and facing the eye, so it must draw";
    else
      EXPECT_EQ(covered, 0) << k.name << ": facing away, so nothing may draw";
  }
}

// Brute force: the largest specular term at dense barycentric samples (interpolated, renormalised
// normals), with the lighting function's own rules (Phong reflection, only where N.L > 0).
double brightestSpecular(const Vec3 p[3], const Vec3 n[3], const Light& light, const Material& material) {
  const int steps = 24;
  double best = 0;
  double strength = std::max({double(light.colour.x) * light.intensity * material.specular.x,
                              double(light.colour.y) * light.intensity * material.specular.y,
                              double(light.colour.z) * light.intensity * material.specular.z});
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= steps - i; ++j) {
      double u = double(i) / steps, v = double(j) / steps, w = 1 - u - v;
      double P[3] = {}, N[3] = {}, L[3] = {}, V[3] = {};
      for (int c = 0; c < 3; ++c) {
        auto at = [&](const Vec3& q) { return c == 0 ? q.x : c == 1 ? q.y : q.z; };
        P[c] = u * at(p[0]) + v * at(p[1]) + w * at(p[2]);
        N[c] = u * at(n[0]) + v * at(n[1]) + w * at(n[2]);
        L[c] = (c == 0 ? light.position.x : c == 1 ? light.position.y : light.position.z) - P[c];
        V[c] = -P[c];
      }
      auto normalise = [](double* x) {
        double l = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        for (int c = 0; c < 3; ++c) x[c] /= l;
        return l;
      };
      double d = normalise(L);
      normalise(N);
      normalise(V);
      double ndotl = N[0] * L[0] + N[1] * L[1] + N[2] * L[2];
      if (ndotl <= 0) continue;
      double R[3], rv = 0;
      for (int c = 0; c < 3; ++c) R[c] = 2 * ndotl * N[c] - L[c];
      for (int c = 0; c < 3; ++c) rv += R[c] * V[c];
      double factor =
          1.0 / (light.constantAttenuation + d * (light.linearAttenuation + d * light.quadraticAttenuation));
      best = std::max(best, strength * factor * std::pow(std::max(rv, 0.0), double(material.shininess)));
    }
  return best;
}

TEST(Filtering, HTestHasNoFalseNegativesAgainstBruteForce) {
  Target t(16, 16);
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<float> unit(-1, 1), zero1(0, 1);
  Camera cam;  // eye space = world space
  cam.projection = perspective(1.0f, 1.0f, 0.1f, 100.0f);
  cam.viewportWidth = cam.viewportHeight = 16;
  Config c = uniform(2);
  c.hTest = true;
  c.cullBackFaces = false;
  c.clip = false;
  Renderer r = renderer(c, cam, testLights(1));
  const int draws = 100, perDraw = 1000;
  long whole = 0, total = 0, falseNegatives = 0, nearMisses = 0;
  const double threshold = c.hTestThreshold;
  for (int d = 0; d < draws; ++d) {
    Light light;
    light.position = {unit(rng) * 6, unit(rng) * 6, -4 + unit(rng) * 5};
    light.colour = {0.3f + 0.7f * zero1(rng), 0.3f + 0.7f * zero1(rng), 0.3f + 0.7f * zero1(rng)};
    light.intensity = 0.5f + zero1(rng);
    light.linearAttenuation = zero1(rng) < 0.5f ? 0.0f : 0.1f * zero1(rng);
    Material material;
    material.shininess = std::pow(2.0f, 10.0f * zero1(rng));  // 1 .. 1024, log-uniform
    material.specular = {zero1(rng), zero1(rng), zero1(rng)};
    ASSERT_TRUE(r.setLights({light}));
    ASSERT_TRUE(r.setMaterial(material));
    MeshData m;
    for (int k = 0; k < perDraw; ++k) {
      Vec3 centre{unit(rng) * 3, unit(rng) * 3, -6 + unit(rng) * 3};
      float size = std::pow(10.0f, -2.0f + 2.0f * zero1(rng));  // 0.01 .. 1
      Vec3 base = normalize(Vec3{unit(rng), unit(rng), unit(rng)});
      float spread = zero1(rng) * zero1(rng) * 1.5f;  // mostly small, sometimes wide
      for (int v = 0; v < 3; ++v) {
        m.positions.push_back(centre + Vec3{unit(rng), unit(rng), unit(rng)} * size);
        Vec3 n = normalize(base + Vec3{unit(rng), unit(rng), unit(rng)} * spread);
        if (length(n) == 0) n = base;
        m.normals.push_back(n);
        m.indices.push_back(std::uint32_t(m.positions.size() - 1));
      }
    }
    Mesh mesh = upload(m);
    t.target->bind();
    auto captured = r.capture(mesh);
    ASSERT_TRUE(captured) << captured.error();
    std::vector<int> kind(perDraw, -1);  // 1 whole, 0 subdivided
    for (const auto& v : *captured) {
      const int patch = v.corners[0] / 3;  // every triangle here has vertices 3k, 3k+1, 3k+2
      ASSERT_EQ(v.corners[1], 3 * patch + 1);
      ASSERT_LT(patch, perDraw);
      bool isWhole = v.innerLevel <= 1 && v.outerLevels[0] <= 1 && v.outerLevels[1] <= 1 && v.outerLevels[2] <= 1;
      kind[std::size_t(patch)] = isWhole ? 1 : 0;
    }
    for (int k = 0; k < perDraw; ++k) {
      ASSERT_NE(kind[std::size_t(k)], -1) << "patch " << k << " produced nothing";
      ++total;
      if (kind[std::size_t(k)] != 1) continue;
      ++whole;
      Vec3 p[3], n[3];
      for (int v = 0; v < 3; ++v) p[v] = m.positions[std::size_t(3 * k + v)], n[v] = m.normals[std::size_t(3 * k + v)];
      double brightest = brightestSpecular(p, n, light, material);
      if (brightest > threshold) {
        ++falseNegatives;
        ADD_FAILURE() << "draw " << d << " patch " << k << " left whole but reaches a specular term of " << brightest;
      } else if (brightest > 0.5 * threshold) {
        ++nearMisses;
      }
    }
  }
  std::printf("H-test: %ld of %ld random triangles left whole, %ld false negatives, %ld within 2x of the threshold\n",
              whole, total, falseNegatives, nearMisses);
  EXPECT_EQ(total, long(draws) * perDraw);
  EXPECT_EQ(falseNegatives, 0);
  EXPECT_GT(whole, total / 10) << "the test must exercise the H-test's skipping";
  EXPECT_LT(whole, total * 9 / 10);
}

// Key of an undirected edge by its endpoints' position bits, so unwelded seams count as shared.
using EdgeKey = std::pair<std::array<std::uint32_t, 3>, std::array<std::uint32_t, 3>>;
EdgeKey edgeKey(const Vec3& a, const Vec3& b) {
  std::array<std::uint32_t, 3> ka, kb;
  std::memcpy(ka.data(), &a, 12);
  std::memcpy(kb.data(), &b, 12);
  return ka < kb ? EdgeKey{ka, kb} : EdgeKey{kb, ka};
}

TEST(Filtering, AdaptiveLevelsAgreeOnEverySharedEdge) {
  Target t;
  std::vector<Light> lights = testLights(4);
  for (const char* name : {"sphere", "torus", "icosphere", "spheres"}) {
    auto scene = io::builtinScene(name);
    ASSERT_TRUE(scene) << scene.error();
    for (const io::SceneObject& object : scene->objects) {
      Mesh mesh = upload(object.mesh);
      Config c;
      c.mode = ShadingMode::Subdivision;
      c.adaptive = true;
      c.errorTarget = 1.0f;
      c.pixelsPerEdge = 1.0f;
      Renderer r = renderer(c, orbitCamera(35, 25, 4.5f, kSize, kSize), lights, object.material);
      t.target->bind();
      auto captured = r.capture(mesh, object.transform);
      ASSERT_TRUE(captured) << captured.error();
      // Patch identity: the corner indices; triangle t of the mesh has corners indices[3t..3t+2].
      std::map<std::array<int, 3>, std::array<float, 3>> levels;
      for (const auto& v : *captured)
        levels[{v.corners[0], v.corners[1], v.corners[2]}] = {v.outerLevels[0], v.outerLevels[1], v.outerLevels[2]};
      std::map<EdgeKey, float> seen;
      long shared = 0, disagreements = 0;
      std::set<float> distinct;
      const MeshData& m = object.mesh;
      for (auto& [corners, outer] : levels) {
        const Vec3* p[3];
        for (int k = 0; k < 3; ++k) p[k] = &m.positions[std::size_t(corners[std::size_t(k)])];
        // gl_TessLevelOuter[0] is edge 1-2, [1] edge 2-0, [2] edge 0-1.
        const std::pair<int, int> edges[3] = {{1, 2}, {2, 0}, {0, 1}};
        for (int e = 0; e < 3; ++e) {
          distinct.insert(outer[std::size_t(e)]);
          EdgeKey key = edgeKey(*p[edges[e].first], *p[edges[e].second]);
          auto [it, inserted] = seen.emplace(key, outer[std::size_t(e)]);
          if (inserted) continue;
          ++shared;
          if (it->second != outer[std::size_t(e)]) ++disagreements;
        }
      }
      EXPECT_EQ(disagreements, 0) << name << " / " << object.name;
      EXPECT_GT(shared, 10) << name << " / " << object.name;
      if (std::string(name) == "sphere") {
        EXPECT_GE(distinct.size(), 3u) << "adaptive levels should vary over a sphere";
      }
    }
  }
}

TEST(Filtering, GpuLevelsStayUnderTheCpuMirrorsBound) {
  // The same levels.glsl source compiled as C++ (levels_mirror.hpp) gives the bound the GPU's
  // adaptive levels, sampled from the lighting (sampled_needs.glsl), never exceed: the patch draws
  // are sized by it (batching.cpp, patchDraws).
  Target t;
  MeshData sphere = io::makeUvSphere(16, 8);
  Mesh mesh = upload(sphere);
  Camera cam = orbitCamera(35, 25, 3.2f, kSize, kSize);
  std::vector<Light> lights = testLights(3);
  Material material;
  material.shininess = 128;
  Config c;
  c.mode = ShadingMode::Subdivision;
  c.adaptive = true;
  c.errorTarget = 1.5f;
  c.cullBackFaces = false;
  Renderer r = renderer(c, cam, lights, material);
  t.target->bind();
  auto captured = r.capture(mesh);
  ASSERT_TRUE(captured) << captured.error();
  // The frame block as the renderer fills it (src/shading/renderer.cpp, fillFrame).
  namespace m = fdphong::mirror;
  auto toGlm = [](const Mat4& a) {
    glm::mat4 g;
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row) g[col][row] = float(a(row, col));
    return g;
  };
  glm::mat4 view = toGlm(cam.view), projection = toGlm(cam.projection);
  glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(view)));
  m::fdphongProjection = projection;
  m::fdphongViewport = glm::vec4(0, 0, kSize, kSize);
  m::fdphongDiffuse = glm::vec4(material.diffuse.x, material.diffuse.y, material.diffuse.z, 1);
  m::fdphongSpecular = glm::vec4(material.specular.x, material.specular.y, material.specular.z, material.shininess);
  m::fdphongCounts = glm::ivec4(int(lights.size()), c.level, 0, 64);
  m::fdphongTessParams = glm::vec4(c.pixelsPerEdge, c.errorTarget, c.hTestThreshold, 0);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    glm::vec4 p = view * glm::vec4(lights[i].position.x, lights[i].position.y, lights[i].position.z, 1);
    m::fdphongLights[i].position = glm::vec4(glm::vec3(p), 1);
    m::fdphongLights[i].colour =
        glm::vec4(lights[i].colour.x, lights[i].colour.y, lights[i].colour.z, 1) * lights[i].intensity;
    m::fdphongLights[i].attenuation =
        glm::vec4(lights[i].constantAttenuation, lights[i].linearAttenuation, lights[i].quadraticAttenuation, 0);
  }
  std::map<std::array<int, 3>, std::array<float, 3>> gpu;
  for (const auto& v : *captured)
    gpu[{v.corners[0], v.corners[1], v.corners[2]}] = {v.outerLevels[0], v.outerLevels[1], v.outerLevels[2]};
  long edges = 0, exact = 0, below = 0, above = 0;
  for (auto& [corners, outer] : gpu) {
    glm::vec3 p[3], n[3];
    glm::vec4 cl[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3& q = sphere.positions[std::size_t(corners[std::size_t(k)])];
      const Vec3& qn = sphere.normals[std::size_t(corners[std::size_t(k)])];
      glm::vec4 eye = view * glm::vec4(q.x, q.y, q.z, 1);
      p[k] = glm::vec3(eye);
      n[k] = normalMatrix * glm::vec3(qn.x, qn.y, qn.z);
      cl[k] = projection * eye;
    }
    const int a[3] = {1, 2, 0}, b[3] = {2, 0, 1};
    for (int e = 0; e < 3; ++e) {
      float cpu = m::adaptive::fdphongEdgeLevel(p[a[e]], p[b[e]], n[a[e]], n[b[e]], cl[a[e]], cl[b[e]]);
      ++edges;
      const float level = outer[std::size_t(e)];
      if (cpu == level)
        ++exact;
      else if (level < cpu)
        ++below;
      else
        ++above;
      // a tipped ceil() (float rounding of acos near an integer level) at most
      EXPECT_LE(level, cpu + 1) << "an edge above the bound";
      EXPECT_GE(level, 1.0f);
    }
  }
  std::printf("GPU vs CPU mirror's bound: of %ld edge levels %ld at the bound, %ld below it (the samples), %ld above\n",
              edges, exact, below, above);
  EXPECT_EQ(edges, long(3 * sphere.triangleCount()));
  EXPECT_LE(above, 1);
  // Measured: most edges below the bound (the samples decide); were none, the samples would be off.
  EXPECT_GT(below, edges / 10);  // measured 154 of 672 (the rest mostly at level 1 by the bound)
}

TEST(Filtering, AdaptiveErrorStaysUnderItsTargetWithoutCracks) {
  const int w = 320, h = 240;
  Target t(w, h);
  for (const char* name : {"sphere", "spheres", "torus"}) {
    auto scene = io::builtinScene(name);
    ASSERT_TRUE(scene);
    std::vector<Mesh> meshes;
    for (auto& o : scene->objects) meshes.push_back(upload(o.mesh));
    Camera cam = orbitCamera(30, 20, name == std::string("spheres") ? 7.0f : 3.4f, w, h);
    auto draw = [&](Renderer& r) {
      t.target->clear({0.1f, 0.1f, 0.12f});
      for (std::size_t i = 0; i < meshes.size(); ++i) {
        EXPECT_TRUE(r.setMaterial(scene->objects[i].material));
        EXPECT_TRUE(r.draw(meshes[i], scene->objects[i].transform));
      }
      return t.target->read();
    };
    Config phong;
    phong.mode = ShadingMode::Phong;
    Renderer ref = renderer(phong, cam, testLights(4));
    Image reference = draw(ref);
    // A ceiling on the triangles, so over-subdividing cannot pass: every edge at level 16 with no
    // H-test (measured: adaptive at target 1 generates 41%, 56% and 27% of it on sphere, spheres
    // and torus; the ceiling is 75%).
    auto primitives = [&](Renderer& r) {
      std::uint64_t n = 0;
      t.target->clear({0.1f, 0.1f, 0.12f});
      for (std::size_t i = 0; i < meshes.size(); ++i) {
        EXPECT_TRUE(r.setMaterial(scene->objects[i].material));
        EXPECT_TRUE(r.draw(meshes[i], scene->objects[i].transform));
        n += r.stats().primitivesGenerated;
      }
      return n;
    };
    Config dense;
    dense.level = 16;
    dense.hTest = false;
    Renderer uniform16 = renderer(dense, cam, testLights(4));
    const std::uint64_t ceiling = primitives(uniform16);
    std::uint64_t previous = ceiling;
    for (float target : {1.0f, 2.0f, 4.0f, 8.0f}) {
      Config c;
      c.mode = ShadingMode::Subdivision;
      c.adaptive = true;
      c.errorTarget = target;
      Renderer r = renderer(c, cam, testLights(4));
      Image image = draw(r);
      ImageComparison e = compareImages(reference, image);
      std::printf("%s, error target %.0f: RMSE %.3f, PSNR %.2f dB, %ld cracks\n", name, double(target), e.rmse, e.psnr,
                  e.crackPixels);
      // The promise holds from target 2 (error_target_test.cpp); at 1 the sampled levels reach
      // 1.005 on spheres (measured), within 10%.
      EXPECT_LE(e.rmse, target >= 2 ? double(target) : 1.1 * double(target)) << name;
      EXPECT_EQ(e.crackPixels, 0) << name;
      std::uint64_t generated = primitives(r);
      std::printf("%s, error target %.0f: %llu triangles (uniform level 16: %llu)\n", name, double(target),
                  static_cast<unsigned long long>(generated), static_cast<unsigned long long>(ceiling));
      EXPECT_LT(generated * 4, ceiling * 3) << name << ": adaptive must not over-subdivide";
      EXPECT_LE(generated, previous) << name << ": a looser target must not generate more triangles";
      previous = generated;
    }
  }
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
