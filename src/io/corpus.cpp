// Meshes nobody tuned fdphong for: seeded generators of irregular closed blobs (coarse and dense),
// jittered tori, sliver lathes and terrain patches. Every vertex is welded (one vertex per
// position, no seams) and the normals are computed from the triangles, as a modelling tool would.
// The same name and seed give the same mesh on every machine: the random numbers come from
// splitmix64, and every generator uses only float arithmetic the C++ standard defines the same way
// everywhere it matters (sin and cos of small arguments, whose last bit may differ between C
// libraries, perturb positions by far less than the jitter itself).
#include <fdphong/io.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace fdphong::io {
namespace {

constexpr float kPi = 3.14159265358979f;

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  float uniform() { return float(next() >> 40) / float(1u << 24); }  // [0, 1)
  float between(float a, float b) { return a + (b - a) * uniform(); }
  Vec3 direction() {
    float z = between(-1, 1), a = between(0, 2 * kPi), r = std::sqrt(std::max(0.0f, 1 - z * z));
    return {r * std::cos(a), r * std::sin(a), z};
  }

 private:
  std::uint64_t state_;
};

// A smooth random field on 3-space: a sum of plane waves with random directions and phases, the
// amplitude falling with the frequency (a few octaves of bumps, no two seeds alike).
class Bumps {
 public:
  Bumps(Random& random, int waves, float lowFrequency, float highFrequency, float amplitude) {
    for (int i = 0; i < waves && i < kWaves; ++i) {
      const float f = lowFrequency * std::pow(highFrequency / lowFrequency, float(i) / float(std::max(waves - 1, 1)));
      wave_[i] = {random.direction() * f, random.between(0, 2 * kPi), amplitude * lowFrequency / f};
      ++count_;
    }
  }
  float at(Vec3 p) const {
    float sum = 0;
    for (int i = 0; i < count_; ++i) sum += wave_[i].amplitude * std::sin(dot(wave_[i].direction, p) + wave_[i].phase);
    return sum;
  }

 private:
  static constexpr int kWaves = 8;
  struct Wave {
    Vec3 direction;
    float phase = 0, amplitude = 0;
  };
  Wave wave_[kWaves];
  int count_ = 0;
};

// A closed welded latitude-longitude surface: `segments` around, `rings` bands from pole to pole
// (2 x segments x (rings - 1) triangles), each vertex placed by `place(theta, phi)`; the angles of
// the inner rings jittered by up to `jitter` of a cell, so no two triangles are alike.
template <typename Place>
MeshData latLong(int segments, int rings, float jitter, Random& random, Place place) {
  MeshData m;
  m.positions.push_back(place(0.0f, 0.0f));
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const float theta = (float(r) + random.between(-jitter, jitter)) / float(rings) * kPi;
      const float phi = (float(s) + random.between(-jitter, jitter) + 0.5f * float(r % 2)) / float(segments) * 2 * kPi;
      m.positions.push_back(place(theta, phi));
    }
  m.positions.push_back(place(kPi, 0.0f));
  const auto ring = [&](int r, int s) { return std::uint32_t(1 + (r - 1) * segments + (s % segments)); };
  const std::uint32_t south = std::uint32_t(m.positions.size() - 1);
  for (int s = 0; s < segments; ++s) {
    m.indices.insert(m.indices.end(), {0u, ring(1, s), ring(1, s + 1)});
    m.indices.insert(m.indices.end(), {south, ring(rings - 1, s + 1), ring(rings - 1, s)});
  }
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      // odd rings are shifted by half a cell: split each quad along its shorter diagonal
      if (r % 2 == 0) {
        m.indices.insert(m.indices.end(), {ring(r, s), ring(r + 1, s), ring(r, s + 1)});
        m.indices.insert(m.indices.end(), {ring(r, s + 1), ring(r + 1, s), ring(r + 1, s + 1)});
      } else {
        m.indices.insert(m.indices.end(), {ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
        m.indices.insert(m.indices.end(), {ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
      }
    }
  computeNormals(m);
  return m;
}

// Counter-clockwise seen from outside: latLong runs its rings from the +y pole down.
Vec3 onSphere(float theta, float phi) {
  return {std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
}

}  // namespace

MeshData makeBlob(int segments, int rings, std::uint32_t seed) {
  Random random(seed);
  Bumps bumps(random, 6, 1.2f, 5.0f, 0.12f);
  return latLong(std::max(segments, 3), std::max(rings, 3), 0.3f, random, [&](float theta, float phi) {
    const Vec3 d = onSphere(theta, phi);
    return d * (1.0f + bumps.at(d));
  });
}

MeshData makeJitteredTorus(int majorSegments, int minorSegments, std::uint32_t seed) {
  Random random(seed);
  Bumps bumps(random, 5, 1.5f, 6.0f, 0.06f);
  majorSegments = std::max(majorSegments, 3);
  minorSegments = std::max(minorSegments, 3);
  MeshData m;
  for (int i = 0; i < majorSegments; ++i)
    for (int j = 0; j < minorSegments; ++j) {
      const float a = (float(i) + random.between(-0.3f, 0.3f)) / float(majorSegments) * 2 * kPi;
      const float b = (float(j) + random.between(-0.3f, 0.3f)) / float(minorSegments) * 2 * kPi;
      const Vec3 centre{std::cos(a), 0, -std::sin(a)};
      const Vec3 n{std::cos(b) * std::cos(a), std::sin(b), -std::cos(b) * std::sin(a)};
      m.positions.push_back(centre + n * (0.35f + bumps.at(centre + n * 0.35f)));
    }
  const auto at = [&](int i, int j) {
    return std::uint32_t((i % majorSegments) * minorSegments + (j % minorSegments));
  };
  for (int i = 0; i < majorSegments; ++i)
    for (int j = 0; j < minorSegments; ++j)
      m.indices.insert(m.indices.end(),
                       {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  computeNormals(m);
  return m;
}

MeshData makeSliverLathe(int segments, int rings, std::uint32_t seed) {
  Random random(seed);
  // A vase: the radius along the height from random bulges; few rings and many segments give
  // triangles a hundred times longer than wide.
  const float bulge = random.between(0.15f, 0.35f), waist = random.between(0.5f, 0.8f), phase = random.between(0, kPi);
  return latLong(std::max(segments, 3), std::max(rings, 3), 0.0f, random, [&](float theta, float phi) {
    const float y = std::cos(theta);
    const float radius = std::sin(theta) * (waist + bulge * std::sin(3.0f * theta + phase));
    return Vec3{radius * std::cos(phi), 1.2f * y, -radius * std::sin(phi)};
  });
}

MeshData makeTerrain(int cells, std::uint32_t seed) {
  Random random(seed);
  Bumps bumps(random, 7, 2.0f, 14.0f, 0.08f);
  cells = std::max(cells, 1);
  MeshData m;
  for (int z = 0; z <= cells; ++z)
    for (int x = 0; x <= cells; ++x) {
      // inner vertices jittered, the border kept straight
      const bool border = x == 0 || z == 0 || x == cells || z == cells;
      const float jx = border ? 0.0f : random.between(-0.3f, 0.3f), jz = border ? 0.0f : random.between(-0.3f, 0.3f);
      const float u = (float(x) + jx) / float(cells) * 2 - 1, v = (float(z) + jz) / float(cells) * 2 - 1;
      m.positions.push_back({u, bumps.at({u, 0, v}), v});
    }
  const auto at = [&](int x, int z) { return std::uint32_t(z * (cells + 1) + x); };
  for (int z = 0; z < cells; ++z)
    for (int x = 0; x < cells; ++x) {
      m.indices.insert(m.indices.end(), {at(x, z), at(x, z + 1), at(x + 1, z + 1)});
      m.indices.insert(m.indices.end(), {at(x, z), at(x + 1, z + 1), at(x + 1, z)});
    }
  computeNormals(m);
  return m;
}

std::vector<std::string> corpusGeneratorNames() {
  return {"blob", "dense-blob", "jittered-torus", "slivers", "terrain"};
}

Result<MeshData> corpusMesh(const std::string& name, std::uint32_t seed) {
  if (name == "blob") return makeBlob(16, 8, seed);  // 224 triangles
  if (name == "dense-blob") return makeBlob(192, 95, seed);  // 36 096 triangles
  if (name == "jittered-torus") return makeJitteredTorus(20, 10, seed);  // 400 triangles
  if (name == "slivers") return makeSliverLathe(384, 4, seed);  // 2 304 triangles, aspect ~50-100
  if (name == "terrain") return makeTerrain(24, seed);  // 1 152 triangles
  return Error{name + ": no such corpus generator"};
}

}  // namespace fdphong::io
