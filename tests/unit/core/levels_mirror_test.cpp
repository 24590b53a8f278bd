// The control stage's level function and H-test, run on the CPU (levels_mirror.hpp compiles the
// shader source itself): every decision is symmetric in an edge's endpoints, bit for bit, and the
// H-test has no false negatives against brute force.
#include "levels_mirror.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace fdphong::mirror {
namespace {

struct Rng {
  std::mt19937 engine{7};
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(engine); }
  vec3 direction() { return glm::normalize(vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) + vec3(0, 0, 1e-3f)); }
};

void randomFrame(Rng& rng, int lights) {
  fdphongCounts = ivec4(lights, 1 + int(rng.uniform(0, 16)), 0, 64);
  fdphongSpecular = vec4(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1), std::pow(2.0f, rng.uniform(0, 10)));
  fdphongDiffuse = vec4(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1), 1);
  fdphongTessParams = vec4(rng.uniform(0.5f, 8), rng.uniform(0.25f, 16), 1.0f / 255.0f, 0);
  fdphongViewport = vec4(0, 0, 1280, 720);
  fdphongProjection = mat4(1.0f);
  fdphongProjection[1][1] = rng.uniform(0.5f, 3);
  for (int i = 0; i < lights; ++i) {
    float type = rng.uniform(0, 1) < 0.2f ? 0.0f : 1.0f;
    fdphongLights[i].position = vec4(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(-12, 2), type);
    fdphongLights[i].direction = vec4(rng.direction(), 0.8f);
    fdphongLights[i].colour = vec4(rng.uniform(0, 1.5f), rng.uniform(0, 1.5f), rng.uniform(0, 1.5f), 0.9f);
    fdphongLights[i].attenuation = vec4(1, rng.uniform(0, 0.2f), rng.uniform(0, 0.05f), 0);
  }
}

TEST(LevelsMirror, EveryEdgeDecisionIsSymmetricInItsEndpoints) {
  Rng rng;
  long edges = 0, above1 = 0;
  for (int frame = 0; frame < 200; ++frame) {
    randomFrame(rng, 1 + frame % 8);
    for (int e = 0; e < 500; ++e) {
      vec3 pa(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-10, -1));
      vec3 pb =
          pa + vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * std::pow(10.0f, rng.uniform(-4, 0));
      vec3 na = rng.direction(), nb = glm::normalize(na + rng.direction() * rng.uniform(0, 1.2f));
      vec4 ca = fdphongProjection * vec4(pa, 1), cb = fdphongProjection * vec4(pb, 1);
      float u1 = uniform_htest::fdphongEdgeLevel(pa, pb, na, nb, ca, cb);
      float u2 = uniform_htest::fdphongEdgeLevel(pb, pa, nb, na, cb, ca);
      float a1 = adaptive::fdphongEdgeLevel(pa, pb, na, nb, ca, cb);
      float a2 = adaptive::fdphongEdgeLevel(pb, pa, nb, na, cb, ca);
      float b1 = adaptive_no_htest::fdphongEdgeLevel(pa, pb, na, nb, ca, cb);
      float b2 = adaptive_no_htest::fdphongEdgeLevel(pb, pa, nb, na, cb, ca);
      ASSERT_EQ(u1, u2);
      ASSERT_EQ(a1, a2);
      ASSERT_EQ(b1, b2);
      ASSERT_TRUE(a1 >= 1 && a1 <= 64 && a1 == std::floor(a1));
      ASSERT_LE(a1, b1) << "the H-test only ever lowers a level";
      ++edges;
      above1 += a1 > 1;
    }
  }
  EXPECT_EQ(edges, 100000);
  EXPECT_GT(above1, edges / 20) << "the random edges must exercise subdivision";
  EXPECT_LT(above1, edges) << "and the H-test's skipping";
}

// Largest specular term on the segment or triangle by dense sampling (the lighting function's rules).
double brightest(const vec3* p, const vec3* n, int corners, const FdphongLight& light) {
  double best = 0;
  const int steps = corners == 2 ? 200 : 24;
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= (corners == 2 ? 0 : steps - i); ++j) {
      double u = double(i) / steps, v = corners == 2 ? 1 - u : double(j) / steps, w = corners == 2 ? 0 : 1 - u - v;
      glm::dvec3 P =
          u * glm::dvec3(p[0]) + v * glm::dvec3(p[1]) + (corners == 3 ? w * glm::dvec3(p[2]) : glm::dvec3(0));
      glm::dvec3 N = glm::normalize(u * glm::dvec3(n[0]) + v * glm::dvec3(n[1]) +
                                    (corners == 3 ? w * glm::dvec3(n[2]) : glm::dvec3(0)));
      bool directional = light.position.w < 0.5f;
      glm::dvec3 toLight = directional ? -glm::dvec3(light.direction.xyz) : glm::dvec3(light.position.xyz) - P;
      double d = glm::length(toLight);
      glm::dvec3 L = toLight / d, V = glm::normalize(-P);
      double ndotl = glm::dot(N, L);
      if (ndotl <= 0) continue;
      double rv = glm::dot(2 * ndotl * N - L, V);
      double factor =
          directional ? 1.0 : 1.0 / (light.attenuation.x + d * (light.attenuation.y + d * light.attenuation.z));
      double strength =
          std::max({double(light.colour.r) * fdphongSpecular.r, double(light.colour.g) * fdphongSpecular.g,
                    double(light.colour.b) * fdphongSpecular.b});
      best = std::max(best, strength * factor * std::pow(std::max(rv, 0.0), double(fdphongSpecular.a)));
    }
  return best;
}

// Specular needs add as a sum of squares (levels.glsl, fdphongSegmentsOf): where highlights
// overlap, their interpolation errors add, so N identical lights need sqrt(N) times one light's
// segments, on an edge and in the interior that three invocations' parts combine
// (fdphongInteriorNeed). A largest-of rule would let coincident lights of a fraction of the
// intensity each (docs/benchmarks.md, "Where the promise breaks") fall further under the target.
TEST(LevelsMirror, SpecularNeedsOfOverlappingHighlightsAddAsASumOfSquares) {
  fdphongSpecular = vec4(1, 1, 1, 64);
  fdphongDiffuse = vec4(0, 0, 0, 1);  // the specular need alone
  fdphongTessParams = vec4(1, 2, 1.0f / 255.0f, 0);
  const vec3 pa(-0.3f, 0, -4), pb(0.3f, 0, -4), na = glm::normalize(vec3(-0.4f, 0, 1)),
                                                nb = glm::normalize(vec3(0.4f, 0, 1));
  const auto edgeNeed = [&](int lights) {
    fdphongCounts = ivec4(lights, 1, 0, 64);
    for (int i = 0; i < lights; ++i) {
      fdphongLights[i].position = vec4(0, 0, 0, 1);  // at the eye: a highlight on the edge, for each
      fdphongLights[i].colour = vec4(0.5f, 0.5f, 0.5f, 1);
      fdphongLights[i].attenuation = vec4(1, 0, 0, 0);
    }
    return adaptive::fdphongSegmentsOf(adaptive::fdphongRegionNeed(adaptive::fdphongEdgeRegion(pa, pb, na, nb), false));
  };
  const float one = edgeNeed(1), four = edgeNeed(4);
  ASSERT_GT(one, 1.5f) << "the edge must need its specular segments";
  EXPECT_NEAR(four, 2.0f * one, 1e-4f * one) << "4 identical lights: sqrt(4) = 2 times one light's";
  // The interior: parts of lights 0, 3, ... / 1, 4, ... / 2, 5, ... (x the largest, y a sum of squares).
  EXPECT_NEAR(adaptive::fdphongInteriorNeed(vec2(1, 9), vec2(1, 16), vec2(1, 0)), 5.0f, 1e-5f);
}

TEST(LevelsMirror, HTestOfEdgesAndTrianglesHasNoFalseNegatives) {
  Rng rng;
  long skippedEdges = 0, skippedTriangles = 0, falseNegatives = 0;
  for (int frame = 0; frame < 1000; ++frame) {
    randomFrame(rng, 1);
    for (int t = 0; t < 100; ++t) {
      vec3 centre(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-9, -2));
      float size = std::pow(10.0f, rng.uniform(-2, 0));
      vec3 p[3], n[3];
      vec3 base = rng.direction();
      float spread = rng.uniform(0, 1) * rng.uniform(0, 1.5f);
      for (int k = 0; k < 3; ++k) {
        p[k] = centre + vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * size;
        n[k] = glm::normalize(base + rng.direction() * spread);
      }
      if (!uniform_htest::fdphongHTest(p[0], p[1], p[2], n[0], n[1], n[2])) {
        ++skippedTriangles;
        if (brightest(p, n, 3, fdphongLights[0]) > fdphongTessParams.z) ++falseNegatives;
      }
      if (!uniform_htest::fdphongEdgeHTest(p[0], p[1], n[0], n[1])) {
        ++skippedEdges;
        if (brightest(p, n, 2, fdphongLights[0]) > fdphongTessParams.z) ++falseNegatives;
      }
    }
  }
  std::printf("CPU mirror: %ld of 100000 triangles and %ld of 100000 edges skipped, %ld false negatives\n",
              skippedTriangles, skippedEdges, falseNegatives);
  EXPECT_EQ(falseNegatives, 0);
  EXPECT_GT(skippedTriangles, 10000);
  EXPECT_GT(skippedEdges, 10000);
}

}  // namespace
}  // namespace fdphong::mirror
