#include "shading/patch_levels.hpp"

#include "shading/draw_path.hpp"
#include "shading/glsl_as_cpp.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace fdphong::shading {
namespace mirror {
using namespace fdphong::glsl_as_cpp;

#include "shading/frame_as_cpp.hpp"

#define FDPHONG_ADAPTIVE
#define FDPHONG_HTEST
#define FDPHONG_SAMPLED_NEEDS
#include "sampled_needs.glsl"
#undef FDPHONG_SAMPLED_NEEDS
#undef FDPHONG_HTEST
#undef FDPHONG_ADAPTIVE

// subdivision.tesc's levels for one patch that is not culled (its three invocations in turn): the
// highest of its outer levels and its inner level. Edges of plain clusters (level 1 on the GPU)
// are taken at their own level, which is never lower. A crease of two sides (`partner[k]`, the
// other side's normals `pa[k]`, `pb[k]`) also takes that side's level; one with three or more
// sides gets 1 on the GPU, under its own level here.
float patchLevel(const vec3 p[3], const vec3 n[3], const vec4 c[3], const bool partner[3], const vec3 pa[3],
                 const vec3 pb[3]) {
  float level = 1.0f;
  vec4 parts[3];
  vec3 atCentroid[3];
  const bool sampled = fdphongTriangleScreenSegments(p[0], p[1], p[2]) > FDPHONG_SAMPLE_ABOVE;
  for (int k = 0; k < 3; ++k) {
    const int a = k == 2 ? 0 : k + 1, b = k == 0 ? 2 : k - 1;
    level = std::max(level, fdphongEdgeLevel(p[a], p[b], n[a], n[b], c[a], c[b]));
    if (partner[k]) level = std::max(level, fdphongEdgeLevel(p[a], p[b], pa[k], pb[k], c[a], c[b]));
    atCentroid[k] = vec3(0.0f);
    if (sampled) {
      fdphongSampledTriangleNeed(p[0], p[1], p[2], n[0], n[1], n[2], k, 3, parts[k], atCentroid[k]);
    } else {
      const vec2 need = fdphongTriangleNeed(p[0], p[1], p[2], n[0], n[1], n[2], k, 3);
      parts[k] = vec4(need.x, need.y, 1e30f, 0.0f);
    }
  }
  const float need =
      fdphongSampledInteriorNeed(parts[0], parts[1], parts[2], atCentroid[0], atCentroid[1], atCentroid[2]);
  return std::max(level, fdphongTriangleLevelOfNeed(need, p[0], p[1], p[2]));
}

// The mean squared error over the patch, drawn with `level` segments a side (1: Gouraud), against
// per-pixel lighting, in (1/255)^2 averaged over the channels (squaredError, below), the lattice's
// vertex colours interpolated as the rasteriser interpolates a triangle's. Without a texture the output is clamped as output.glsl clamps it (the
// sRGB encoding left out). With one, whose texels the CPU does not have, |diffuse difference| +
// |specular difference| unclamped: an upper bound of texture x diffuse + specular, clamped, for any
// texel in 0..1 (clamping never adds error).
struct Lattice {
  Lattice(const vec3* corners, const vec3* normals, int segments) : p(corners), n(normals), level(segments) {}
  const vec3* p;
  const vec3* n;
  int level;
  // Vertex colours lit once each, for lattices of up to kCached vertices (a level-1 lattice's are
  // its 3 corners, shared by every sample).
  static constexpr int kCached = 136;  // level 15
  mutable FdphongLit cache[kCached];
  mutable bool lit[kCached] = {};
  FdphongLit at(int i, int j) const {  // vertex (i, j) of the level's lattice: weights of p[1], p[2]
    const int slot = j * (level + 1) - j * (j - 1) / 2 + i;  // rows of level + 1, level, ... vertices
    const bool cached = (level + 1) * (level + 2) / 2 <= kCached;
    if (cached && lit[slot]) return cache[slot];
    const float u = float(i) / float(level), v = float(j) / float(level), w = 1.0f - u - v;
    const FdphongLit c = fdphongLight(w * p[0] + u * p[1] + v * p[2], w * n[0] + u * n[1] + v * n[2]);
    if (cached) cache[slot] = c, lit[slot] = true;
    return c;
  }
};

// The error at barycentric (u, v) (weights of p[1], p[2]), squared, summed over the channels.
float squaredErrorAt(const Lattice& lattice, bool textured, float u, float v) {
  const vec3* p = lattice.p;
  const vec3* n = lattice.n;
  const float w = 1.0f - u - v;
  const FdphongLit lit = fdphongLight(w * p[0] + u * p[1] + v * p[2], w * n[0] + u * n[1] + v * n[2]);
  // The lattice triangle holding (u, v), and its weights there.
  const int level = lattice.level;
  const float su = u * float(level), sv = v * float(level);
  const int i = std::clamp(int(su), 0, level - 1), j = std::clamp(int(sv), 0, level - 1 - i);
  const float fu = su - float(i), fv = sv - float(j);
  FdphongLit c[3];
  float k[3];
  if (fu + fv <= 1.0f || i + j + 2 > level) {
    c[0] = lattice.at(i, j), c[1] = lattice.at(i + 1, j), c[2] = lattice.at(i, j + 1);
    k[0] = 1.0f - fu - fv, k[1] = fu, k[2] = fv;
  } else {
    c[0] = lattice.at(i + 1, j + 1), c[1] = lattice.at(i, j + 1), c[2] = lattice.at(i + 1, j);
    k[0] = fu + fv - 1.0f, k[1] = 1.0f - fu, k[2] = 1.0f - fv;
  }
  const vec3 diffuse = k[0] * c[0].diffuse + k[1] * c[1].diffuse + k[2] * c[2].diffuse;
  const vec3 specular = k[0] * c[0].specular + k[1] * c[1].specular + k[2] * c[2].specular;
  const vec3 d = textured ? abs(lit.diffuse - diffuse) + abs(lit.specular - specular)
                          : clamp(lit.diffuse + lit.specular, 0.0f, 1.0f) - clamp(diffuse + specular, 0.0f, 1.0f);
  return dot(d, d);
}

// The mean of the error over the centroids of the patch's q^2 triangles at level q (the midpoint rule).
float midpointError(const Lattice& lattice, bool textured, int q) {
  float sum = 0.0f;
  for (int a = 0; a < q; ++a)
    for (int b = 0; a + b < q; ++b) {
      sum +=
          squaredErrorAt(lattice, textured, (float(a) + 1.0f / 3.0f) / float(q), (float(b) + 1.0f / 3.0f) / float(q));
      if (a + b + 2 <= q)
        sum +=
            squaredErrorAt(lattice, textured, (float(a) + 2.0f / 3.0f) / float(q), (float(b) + 2.0f / 3.0f) / float(q));
    }
  return sum / float(q * q);
}

// That mean for the patch at `level`, in squaredError's units, without the highlights' samples.
float latticeError(const vec3 p[3], const vec3 n[3], int level, int sides) {
  const Lattice lattice(p, n, std::max(level, 1));
  return midpointError(lattice, FDPHONG_HAS(FDPHONG_FLAG_TEXTURE), std::max(sides, 1)) * (255.0f * 255.0f / 3.0f);
}

// The midpoint rule over the q^2 triangles of the patch at level q: q = 3 (9 samples), 2 on a patch
// under 64 pixels, and more on a patch large on screen (one sample per 32 x 32 pixels, at most
// q = 4), where a highlight can fall between 9 samples.
//
// Highlights narrower than the samples' spacing fall between them. So each light's peak inside the
// patch (the point whose interpolated normal has its half vector's direction, as sampled_needs.glsl
// finds it) is sampled too, and stands for the share of the patch its lobe covers: where the
// specular term is above half its peak, within acos(2^(-1/s)) of the half vector in N.H (half that
// in the normal for Phong's R.V, which turns twice as fast), over the patch's triangle of normals;
// the lobe's mean squared error taken as half the peak's.
float squaredError(const vec3 p[3], const vec3 n[3], int level, double pixels) {
  const Lattice lattice(p, n, std::max(level, 1));
  const bool textured = FDPHONG_HAS(FDPHONG_FLAG_TEXTURE);
  const int q = pixels < 64.0 ? 2 : std::clamp(int(std::sqrt(pixels) / 32.0), 3, 4);
  const float midpoint = midpointError(lattice, textured, q);
  const vec3 m0 = normalize(n[0]), m1 = normalize(n[1]), m2 = normalize(n[2]);
  const float normalArea = 0.5f * length(cross(m1 - m0, m2 - m0));
  const float lobe = std::acos(std::pow(0.5f, 1.0f / std::max(fdphongSpecular.a, 1.0f))) *
                     (FDPHONG_HAS(FDPHONG_FLAG_BLINN) ? 1.0f : 0.5f);
  const float share = normalArea > 0.0f ? std::min(3.14159265f * lobe * lobe / normalArea, 1.0f) : 1.0f;
  const vec3 e1 = n[1] - n[0], e2 = n[2] - n[0], pc = (p[0] + p[1] + p[2]) / 3.0f;
  float highlights = 0.0f;
  for (int i = 0; i < FDPHONG_LIGHTS_USED; ++i) {
    const vec3 h = fdphongHalfVector(i, pc);
    const float det = dot(e1, cross(e2, h));
    if (!(std::abs(det) > 1e-12f)) continue;
    const float u = -dot(n[0], cross(e2, h)) / det, v = -dot(e1, cross(n[0], h)) / det;
    if (!(u >= 0.0f && v >= 0.0f && u + v <= 1.0f && dot(e1, cross(e2, n[0])) / det > 0.0f)) continue;
    highlights += share * std::max(0.5f * squaredErrorAt(lattice, textured, u, v) - midpoint, 0.0f);
  }
  return (midpoint + highlights) * (255.0f * 255.0f / 3.0f);
}

}  // namespace mirror
}  // namespace fdphong::shading

#include "shading/glsl_as_cpp_end.hpp"

namespace fdphong::shading {

bool mirrorsLevels(const Config& config) {
  return pathOf(config) == DrawPath::Subdivision && config.adaptive && config.hTest;
}

namespace {

// The corners' window coordinates relative to the viewport's centre (pixels), w clamped above 0.
void windowCoordinates(const glm::vec4 c[3], const FrameBlock& block, double x[3], double y[3]) {
  for (int k = 0; k < 3; ++k) {
    const double w = std::max(double(c[k].w), 1e-6);
    x[k] = double(c[k].x) / w * 0.5 * double(block.viewport[2]);
    y[k] = double(c[k].y) / w * 0.5 * double(block.viewport[3]);
  }
}

// The area of the triangle (x, y) inside the rectangle |x| <= halfWidth, |y| <= halfHeight: the
// triangle clipped to each side in turn (Sutherland-Hodgman), then the shoelace formula.
double visibleArea(const double x[3], const double y[3], double halfWidth, double halfHeight) {
  double px[9], py[9], qx[9], qy[9];
  int n = 3;
  for (int i = 0; i < 3; ++i) px[i] = x[i], py[i] = y[i];
  for (int side = 0; side < 4 && n > 0; ++side) {
    // inside: s * coordinate <= limit, the coordinate x for sides 0-1, y for 2-3
    const double s = side % 2 ? -1.0 : 1.0, limit = side < 2 ? halfWidth : halfHeight;
    const auto d = [&](int i) { return limit - s * (side < 2 ? px[i] : py[i]); };
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      const double di = d(i), dj = d(j);
      if (di >= 0) qx[m] = px[i], qy[m++] = py[i];
      if ((di >= 0) != (dj >= 0)) {
        const double t = di / (di - dj);
        qx[m] = px[i] + t * (px[j] - px[i]);
        qy[m++] = py[i] + t * (py[j] - py[i]);
      }
    }
    n = m;
    for (int i = 0; i < n; ++i) px[i] = qx[i], py[i] = qy[i];
  }
  double twice = 0;
  for (int i = 0; i < n; ++i) twice += px[i] * py[(i + 1) % n] - px[(i + 1) % n] * py[i];
  return 0.5 * std::abs(twice);
}

// Back-facing with twice the margin of the control stage's fdphongBackFacing (patch_filter.glsl),
// in double: the GPU culls it whatever its float rounding, and it generates no vertex.
bool surelyBackFacing(const glm::vec4 c[3], const FrameBlock& block) {
  for (int k = 0; k < 3; ++k)
    if (!(c[k].w > 0.0f)) return false;
  double x[3], y[3];
  windowCoordinates(c, block, x, y);
  const double twiceArea = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
  const double perimeter = std::hypot(x[1] - x[0], y[1] - y[0]) + std::hypot(x[2] - x[1], y[2] - y[1]) +
                           std::hypot(x[0] - x[2], y[0] - y[2]);
  return twiceArea < -perimeter / 8.0;
}

int ceilingOf(double level, int highest) {
  return std::clamp(int(std::ceil(level * (1.0 + kCeilingMargin))) + 1, 1, std::max(highest, 1));
}

}  // namespace

struct PatchCeilings::Corners {
  glm::vec3 p[3], n[3];  // eye space
  glm::vec4 c[3];  // clip space
  bool partner[3] = {};  // the edge opposite the corner has a partner, whose normals at its ends
  glm::vec3 pa[3], pb[3];  // are these (eye space; creases.hpp)
};

std::uint8_t PatchCeilings::screenCeiling(std::uint32_t t) const {
  Corners k = corners(t);
  if (culls_ && surelyBackFacing(k.c, block_)) return 1;
  // Every level of the patch is at most its longest edge's screen cap (levels.glsl).
  return std::uint8_t(
      ceilingOf(std::max(double(mirror::fdphongTriangleScreenSegments(k.p[0], k.p[1], k.p[2])), 1.0), highest_));
}

double PatchCeilings::pixels(std::uint32_t t) const { return pixelsOf(corners(t)); }

double PatchCeilings::pixelsOf(const Corners& k) const {
  if (culls_ && surelyBackFacing(k.c, block_)) return 0.0;
  for (int axis = 0; axis < 3; ++axis)  // outside one clip plane: no pixel, culled or not
    for (float side : {-1.0f, 1.0f})
      if (side * k.c[0][axis] > k.c[0].w && side * k.c[1][axis] > k.c[1].w && side * k.c[2][axis] > k.c[2].w)
        return 0.0;
  const double viewport = double(block_.viewport[2]) * double(block_.viewport[3]);
  // A patch through the eye plane has no meaningful window area: at most the viewport.
  if (!(k.c[0].w > 0.0f && k.c[1].w > 0.0f && k.c[2].w > 0.0f)) return viewport;
  double x[3], y[3];
  windowCoordinates(k.c, block_, x, y);
  return std::min(visibleArea(x, y, 0.5 * double(block_.viewport[2]), 0.5 * double(block_.viewport[3])), viewport);
}

float PatchCeilings::gouraudError(std::uint32_t t) const {
  const Corners k = corners(t);
  return mirror::squaredError(k.p, k.n, 1, pixelsOf(k));
}

PatchCeilings::Subdivided PatchCeilings::subdivided(std::uint32_t t) const {
  const Corners k = corners(t);
  Subdivided s;
  s.level = mirror::patchLevel(k.p, k.n, k.c, k.partner, k.pa, k.pb);
  s.error = mirror::squaredError(k.p, k.n, int(std::ceil(s.level)), pixelsOf(k));
  return s;
}

float PatchCeilings::latticeError(std::uint32_t t, int level, int sides) const {
  const Corners k = corners(t);
  return mirror::latticeError(k.p, k.n, level, sides);
}

float PatchCeilings::sampledLevel(std::uint32_t t) const {
  Corners k = corners(t);
  return mirror::patchLevel(k.p, k.n, k.c, k.partner, k.pa, k.pb);
}

std::uint8_t PatchCeilings::sampledCeiling(std::uint32_t t) const {
  return std::uint8_t(ceilingOf(sampledLevel(t), highest_));
}

PatchCeilings::PatchCeilings(const MeshGeometry& mesh, const FrameBlock& block, int highest, bool culls)
    : mesh_(mesh), block_(block), highest_(std::clamp(highest, 1, 255)), culls_(culls) {
  mirror::set(block);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      modelView_[c * 4 + r] = block.modelView[c * 4 + r];
      normalMatrix_[c * 4 + r] = block.normalMatrix[c * 4 + r];
    }
}

PatchCeilings::Corners PatchCeilings::corners(std::uint32_t t) const {
  const glm::mat4 modelView = glm::make_mat4(modelView_);
  const glm::mat3 normals(glm::make_mat4(normalMatrix_));
  Corners k;
  for (int i = 0; i < 3; ++i) {  // subdivision.vert
    const std::uint32_t v = mesh_.indices[3 * std::size_t(t) + std::size_t(i)];
    const Vec3& position = mesh_.positions[v];
    const Vec3& normal = mesh_.normals[v];
    k.p[i] = glm::vec3(modelView * glm::vec4(position.x, position.y, position.z, 1.0f));
    k.n[i] = normals * glm::vec3(normal.x, normal.y, normal.z);
    k.c[i] = mirror::fdphongProjection * glm::vec4(k.p[i], 1.0f);
  }
  if (mesh_.creaseKey.empty()) return k;
  for (int i = 0; i < 3; ++i) {  // the edge opposite corner i, from a to b (subdivision.tesc)
    const std::uint32_t a = mesh_.indices[3 * std::size_t(t) + std::size_t((i + 1) % 3)];
    const std::uint32_t b = mesh_.indices[3 * std::size_t(t) + std::size_t((i + 2) % 3)];
    const CreaseEntry* atA = creaseToward(mesh_.creaseEntries[a], mesh_.creaseKey[b]);
    const CreaseEntry* atB = creaseToward(mesh_.creaseEntries[b], mesh_.creaseKey[a]);
    if (!atA || !atB || atA->kind != CreaseKind::Partner || atB->kind != CreaseKind::Partner) continue;
    k.partner[i] = true;
    k.pa[i] = normals * glm::vec3(atA->partner.x, atA->partner.y, atA->partner.z);
    k.pb[i] = normals * glm::vec3(atB->partner.x, atB->partner.y, atB->partner.z);
  }
  return k;
}

}  // namespace fdphong::shading
