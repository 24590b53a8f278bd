// Double-precision 3-vectors for the cluster tier's CPU bounds (cluster_build.cpp at upload,
// clusters.cpp per draw): rounding on the CPU must stay far below the control stage's float.
#pragma once

#include <fdphong/math.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace fdphong::shading::cluster_math {

constexpr double kNoBound = 4.0;  // a cone radius meaning "any direction"

struct D3 {
  double x = 0, y = 0, z = 0;
};
inline D3 d3(Vec3 v) { return {v.x, v.y, v.z}; }
inline D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double len(D3 a) { return std::sqrt(dot(a, a)); }
inline D3 unit(D3 a) {
  double l = len(a);
  return l > 0 ? a * (1 / l) : D3{0, 0, 1};
}
inline double angle(D3 a, D3 b) { return std::acos(std::clamp(dot(unit(a), unit(b)), -1.0, 1.0)); }
inline D3 transformPoint(const Mat4& m, D3 p) {
  return {m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2) * p.z + m(0, 3),
          m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2) * p.z + m(1, 3),
          m(2, 0) * p.x + m(2, 1) * p.y + m(2, 2) * p.z + m(2, 3)};
}
inline D3 transformVector(const Mat4& m, D3 v) {
  return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z, m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
          m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}

// FNV-1a over 32-bit words: the hash of the bit-exact keys the upload steps group by (positions,
// normals, vertex triples).
inline std::size_t hashWords(const std::uint32_t* words, std::size_t count) {
  std::size_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < count; ++i) h = (h ^ words[i]) * 1099511628211ull;
  return h;
}

}  // namespace fdphong::shading::cluster_math
