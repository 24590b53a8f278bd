// fdphong/math.hpp: the few value types the public API needs. No glm in public headers: an
// application that uses glm converts by members (Vec3{v.x, v.y, v.z}; Mat4 is m[column * 4 + row], as GL).
#pragma once

#include <cmath>
#include <cstdint>

namespace fdphong {

struct Vec2 {
  float x = 0, y = 0;
};
struct Vec3 {
  float x = 0, y = 0, z = 0;
};
struct Vec4 {
  float x = 0, y = 0, z = 0, w = 0;
};
/// A point in double precision, for world coordinates far from the origin (georeferenced or CAD
/// data): a translation or an eye position of 1e6 keeps its fraction here.
/// Converts implicitly from Vec3, so every function taking a Vec3d takes a Vec3 too.
struct Vec3d {
  double x = 0, y = 0, z = 0;
  constexpr Vec3d() = default;
  constexpr Vec3d(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  constexpr Vec3d(Vec3 v) : x(v.x), y(v.y), z(v.z) {}  // NOLINT: implicit by design
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float length(Vec3 a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalize(Vec3 a) {
  float l = length(a);
  return l > 0 ? a * (1.0f / l) : Vec3{0, 0, 0};
}

/// 4x4 matrix, column-major like GL: m[column * 4 + row]. Stored and composed in double: a view
/// and a model transform with large translations (1e6) cancel exactly when they are multiplied,
/// and the product becomes float only when it reaches the GPU (the renderer's frame block). So an
/// object far from the origin, seen by a camera near it, keeps its shape and its pixels.
struct Mat4 {
  double m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

  static Mat4 identity() { return Mat4{}; }
  double& operator()(int row, int col) { return m[col * 4 + row]; }
  double operator()(int row, int col) const { return m[col * 4 + row]; }
};

Mat4 operator*(const Mat4& a, const Mat4& b);
Vec4 operator*(const Mat4& a, Vec4 v);
/// Right-handed look-at, as gluLookAt (computed in double).
Mat4 lookAt(Vec3d eye, Vec3d centre, Vec3 up);
/// Right-handed perspective projection to GL clip space (z in -w..w), as gluPerspective.
Mat4 perspective(float fovyRadians, float aspect, float zNear, float zFar);
Mat4 translation(Vec3d t);
Mat4 scaling(Vec3 s);
/// General inverse; returns identity for a singular matrix.
Mat4 inverse(const Mat4& a);
Mat4 transpose(const Mat4& a);

}  // namespace fdphong
