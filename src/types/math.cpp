#include <fdphong/math.hpp>

namespace fdphong {

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a(row, k) * b(k, col);
      r(row, col) = s;
    }
  return r;
}

Vec4 operator*(const Mat4& a, Vec4 v) {
  double in[4] = {v.x, v.y, v.z, v.w}, out[4];
  for (int row = 0; row < 4; ++row)
    out[row] = a(row, 0) * in[0] + a(row, 1) * in[1] + a(row, 2) * in[2] + a(row, 3) * in[3];
  return {float(out[0]), float(out[1]), float(out[2]), float(out[3])};
}

namespace {
struct D3 {
  double x, y, z;
};
D3 sub(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
D3 normalize(D3 a) {
  double l = std::sqrt(dot(a, a));
  return l > 0 ? D3{a.x / l, a.y / l, a.z / l} : D3{0, 0, 0};
}
}  // namespace

Mat4 lookAt(Vec3d eyeIn, Vec3d centreIn, Vec3 upIn) {
  D3 eye{eyeIn.x, eyeIn.y, eyeIn.z}, centre{centreIn.x, centreIn.y, centreIn.z}, up{upIn.x, upIn.y, upIn.z};
  D3 f = normalize(sub(centre, eye));
  D3 s = normalize(cross(f, up));
  if (dot(s, s) == 0) s = normalize(cross(f, D3{1, 0, 0}));  // looking along `up`
  D3 u = cross(s, f);
  Mat4 m;
  // one matrix row a line (kept as laid out):
  // clang-format off
  m(0, 0) = s.x; m(0, 1) = s.y; m(0, 2) = s.z; m(0, 3) = -dot(s, eye);
  m(1, 0) = u.x; m(1, 1) = u.y; m(1, 2) = u.z; m(1, 3) = -dot(u, eye);
  m(2, 0) = -f.x; m(2, 1) = -f.y; m(2, 2) = -f.z; m(2, 3) = dot(f, eye);
  // clang-format on
  return m;
}

Mat4 perspective(float fovy, float aspect, float zNear, float zFar) {
  float f = 1.0f / std::tan(fovy * 0.5f);
  Mat4 m;
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (zFar + zNear) / (zNear - zFar);
  m(2, 3) = 2.0f * zFar * zNear / (zNear - zFar);
  m(3, 2) = -1.0f;
  m(3, 3) = 0.0f;
  return m;
}

Mat4 translation(Vec3d t) {
  Mat4 m;
  // one matrix column a line (kept as laid out):
  // clang-format off
  m(0, 3) = t.x; m(1, 3) = t.y; m(2, 3) = t.z;
  // clang-format on
  return m;
}

Mat4 scaling(Vec3 s) {
  Mat4 m;
  // the diagonal on a line (kept as laid out):
  // clang-format off
  m(0, 0) = s.x; m(1, 1) = s.y; m(2, 2) = s.z;
  // clang-format on
  return m;
}

Mat4 transpose(const Mat4& a) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(i, j) = a(j, i);
  return r;
}

Mat4 inverse(const Mat4& a) {
  // Gauss-Jordan with partial pivoting, in double.
  double m[4][8];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      m[i][j] = a(i, j);
      m[i][j + 4] = i == j ? 1.0 : 0.0;
    }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::fabs(m[r][c]) > std::fabs(m[pivot][c])) pivot = r;
    if (std::fabs(m[pivot][c]) < 1e-300) return Mat4::identity();
    if (pivot != c)
      for (int j = 0; j < 8; ++j) std::swap(m[c][j], m[pivot][j]);
    double inv = 1.0 / m[c][c];
    for (int j = 0; j < 8; ++j) m[c][j] *= inv;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      double f = m[r][c];
      for (int j = 0; j < 8; ++j) m[r][j] -= f * m[c][j];
    }
  }
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(i, j) = m[i][j + 4];
  return r;
}

}  // namespace fdphong
