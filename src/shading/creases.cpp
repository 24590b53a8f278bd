#include "shading/creases.hpp"

#include "shading/cluster_math.hpp"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace fdphong::shading {
namespace {

struct PositionKey {
  std::uint32_t bits[3];
  bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const { return cluster_math::hashWords(k.bits, 3); }
};

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof(Vec3)) == 0; }

// One side of an edge: triangle t's edge opposite corner k, its ends as position ids in ascending
// order (lo, hi) with the side's normals there.
struct Side {
  std::uint32_t lo, hi;
  std::uint32_t t;
  int k;
  Vec3 nLo, nHi;
};

}  // namespace

bool splitAtCreases(const MeshData& data, CreaseSplit& out) {
  // Positions by their bits: the control stage sees the two sides' ends as one only when their
  // positions are bit-equal (the same clip position, the same canonical order).
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> ids;
  std::vector<std::uint32_t> position(data.positions.size());
  for (std::size_t v = 0; v < data.positions.size(); ++v) {
    PositionKey key;
    std::memcpy(key.bits, &data.positions[v], sizeof key.bits);
    position[v] = ids.emplace(key, std::uint32_t(ids.size())).first->second;
  }
  const std::size_t triangles = data.indices.size() / 3;
  std::vector<Side> sides;
  sides.reserve(data.indices.size());
  for (std::size_t t = 0; t < triangles; ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = data.indices[t * 3 + std::size_t((k + 1) % 3)], b = data.indices[t * 3 + std::size_t((k + 2) % 3)];
      if (position[a] == position[b]) continue;  // a degenerate edge has nothing to crack
      if (position[a] > position[b]) std::swap(a, b);
      sides.push_back({position[a], position[b], std::uint32_t(t), k, data.normals[a], data.normals[b]});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.t != y.t ? x.t < y.t : x.k < y.k;
  });
  // Per triangle corner: the kind of the edge opposite it and, for a crease of two sides, the
  // other side (as its index in `sides`).
  std::vector<CreaseKind> kind(data.indices.size(), CreaseKind::None);
  std::vector<std::uint32_t> other(data.indices.size(), 0);
  bool any = false;
  for (std::size_t first = 0; first < sides.size();) {
    std::size_t end = first + 1;
    while (end < sides.size() && sides[end].lo == sides[first].lo && sides[end].hi == sides[first].hi) ++end;
    // The distinct normal pairs among the sides; one pair: every side computes the same level.
    std::size_t second = end;
    bool third = false;
    for (std::size_t s = first + 1; s < end; ++s) {
      const bool likeFirst = sameBits(sides[s].nLo, sides[first].nLo) && sameBits(sides[s].nHi, sides[first].nHi);
      if (likeFirst) continue;
      if (second == end)
        second = s;
      else if (!sameBits(sides[s].nLo, sides[second].nLo) || !sameBits(sides[s].nHi, sides[second].nHi))
        third = true;
    }
    if (second != end) {
      any = true;
      // Two sides: partners. More sides (a fin, a duplicated face): level 1 on all of them.
      const bool pair = end - first == 2 && !third;
      for (std::size_t s = first; s < end; ++s) {
        const std::size_t corner = std::size_t(sides[s].t) * 3 + std::size_t(sides[s].k);
        kind[corner] = pair ? CreaseKind::Partner : CreaseKind::Whole;
        other[corner] = std::uint32_t(s == first ? first + 1 : first);
      }
    }
    first = end;
  }
  if (!any) return false;

  // A vertex of its own for each corner opposite a crease; the other corners keep the shared ones
  // (their opposite edges are no creases in any triangle that uses them).
  CreaseSplit split;
  split.mesh = data;
  MeshData& m = split.mesh;
  std::vector<std::uint32_t> cornerVertex(data.indices.begin(), data.indices.end());
  for (std::size_t c = 0; c < data.indices.size(); ++c) {
    if (kind[c] == CreaseKind::None) continue;
    const std::uint32_t v = data.indices[c];
    cornerVertex[c] = std::uint32_t(m.positions.size());
    m.positions.push_back(data.positions[v]);
    m.normals.push_back(data.normals[v]);
    if (!data.texCoords.empty()) m.texCoords.push_back(data.texCoords[v]);
    if (!data.seams.empty()) m.seams.push_back(data.seams[v]);
    m.indices[c] = cornerVertex[c];
  }
  split.kind.assign(m.positions.size(), CreaseKind::None);
  split.partnerA.assign(m.positions.size(), Vec3{});
  split.partnerB.assign(m.positions.size(), Vec3{});
  for (std::size_t c = 0; c < data.indices.size(); ++c) {
    if (kind[c] == CreaseKind::None) continue;
    const std::uint32_t v = cornerVertex[c];
    split.kind[v] = kind[c];
    if (kind[c] != CreaseKind::Partner) continue;
    // The other side's normals, in this side's order: A is the corner after c, B the one before.
    const std::size_t t = c / 3;
    const std::uint32_t a = data.indices[t * 3 + (c % 3 + 1) % 3];
    const Side& o = sides[other[c]];
    const bool loFirst = position[a] == o.lo;
    split.partnerA[v] = loFirst ? o.nLo : o.nHi;
    split.partnerB[v] = loFirst ? o.nHi : o.nLo;
    const std::uint32_t w = cornerVertex[std::size_t(o.t) * 3 + std::size_t(o.k)];
    if (v < w) split.sides.push_back({v, w});
  }
  out = std::move(split);
  return true;
}

}  // namespace fdphong::shading
