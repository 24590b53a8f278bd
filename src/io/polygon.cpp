#include "polygon.hpp"

#include <cmath>

namespace fdphong::io {
namespace {

constexpr std::size_t kMaxEarClipVertices = 64;  // larger polygons are fanned

// Twice the signed area of polygon a, b, c projected on the plane with normal axis `drop`.
float area2(Vec3 a, Vec3 b, Vec3 c, int drop) {
  auto u = [&](Vec3 v) { return drop == 0 ? v.y : v.x; };
  auto w = [&](Vec3 v) { return drop == 2 ? v.y : v.z; };
  return (u(b) - u(a)) * (w(c) - w(a)) - (u(c) - u(a)) * (w(b) - w(a));
}

}  // namespace

void triangulatePolygon(const std::vector<Vec3>& pos, const std::vector<std::uint32_t>& poly,
                        std::vector<std::uint32_t>& out) {
  const std::size_t n = poly.size();
  if (n < 3) return;
  if (n == 3) {
    out.insert(out.end(), {poly[0], poly[1], poly[2]});
    return;
  }
  auto fan = [&] {
    for (std::size_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {poly[0], poly[i], poly[i + 1]});
  };
  if (n > kMaxEarClipVertices) return fan();
  // Newell normal: robust plane of a possibly non-planar polygon.
  Vec3 normal{0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 a = pos[poly[i]], b = pos[poly[(i + 1) % n]];
    normal = normal + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  float ax = std::fabs(normal.x), ay = std::fabs(normal.y), az = std::fabs(normal.z);
  if (!(ax + ay + az > 0) || !std::isfinite(ax + ay + az)) return fan();
  int drop = ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
  float sign = (drop == 0 ? normal.x : drop == 1 ? -normal.y : normal.z) > 0 ? 1.0f : -1.0f;
  std::vector<std::uint32_t> ring(poly);
  std::vector<std::uint32_t> tris;
  std::size_t guard = 0;
  while (ring.size() > 3 && guard++ < n * n) {
    const std::size_t m = ring.size();
    bool clipped = false;
    for (std::size_t i = 0; i < m && !clipped; ++i) {
      std::uint32_t ia = ring[(i + m - 1) % m], ib = ring[i], ic = ring[(i + 1) % m];
      Vec3 a = pos[ia], b = pos[ib], c = pos[ic];
      if (area2(a, b, c, drop) * sign <= 0) continue;  // reflex or degenerate corner
      bool inside = false;
      for (std::size_t j = 0; j < m && !inside; ++j) {
        std::uint32_t ip = ring[j];
        if (ip == ia || ip == ib || ip == ic) continue;
        Vec3 p = pos[ip];
        inside =
            area2(a, b, p, drop) * sign >= 0 && area2(b, c, p, drop) * sign >= 0 && area2(c, a, p, drop) * sign >= 0;
      }
      if (inside) continue;
      tris.insert(tris.end(), {ia, ib, ic});
      ring.erase(ring.begin() + std::ptrdiff_t(i));
      clipped = true;
    }
    if (!clipped) return fan();
  }
  if (ring.size() != 3) return fan();
  tris.insert(tris.end(), {ring[0], ring[1], ring[2]});
  out.insert(out.end(), tris.begin(), tris.end());
}

}  // namespace fdphong::io
