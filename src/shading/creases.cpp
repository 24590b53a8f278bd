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
  if (ids.size() > kMaxCreasePositions) return false;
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
  // Per triangle corner: the entries of the crease to its next corner (0) and to its previous one (1).
  std::vector<CreaseEntries> corner(data.indices.size());
  bool any = false;
  for (std::size_t begin = 0; begin < sides.size();) {
    std::size_t end = begin + 1;
    while (end < sides.size() && sides[end].lo == sides[begin].lo && sides[end].hi == sides[begin].hi) ++end;
    // The distinct normal pairs among the sides; one pair: every side computes the same level.
    std::size_t other = end;
    bool third = false;
    for (std::size_t s = begin + 1; s < end; ++s) {
      if (sameBits(sides[s].nLo, sides[begin].nLo) && sameBits(sides[s].nHi, sides[begin].nHi)) continue;
      if (other == end)
        other = s;
      else if (!sameBits(sides[s].nLo, sides[other].nLo) || !sameBits(sides[s].nHi, sides[other].nHi))
        third = true;
    }
    if (other != end) {
      any = true;
      // Two sides: partners. More sides (a fin, a duplicated face): level 1 on all of them.
      const bool pair = end - begin == 2 && !third;
      for (std::size_t s = begin; s < end; ++s) {
        const Side& side = sides[s];
        const Side& o = sides[s == begin ? begin + 1 : begin];
        const std::size_t a = side.t * 3 + std::size_t((side.k + 1) % 3), b = side.t * 3 + std::size_t((side.k + 2) % 3);
        const bool aIsLo = position[data.indices[a]] == side.lo;
        const CreaseKind kind = pair ? CreaseKind::Partner : CreaseKind::Whole;
        corner[a][0] = {side.lo + side.hi - position[data.indices[a]], kind, pair ? (aIsLo ? o.nLo : o.nHi) : Vec3{}};
        corner[b][1] = {side.lo + side.hi - position[data.indices[b]], kind, pair ? (aIsLo ? o.nHi : o.nLo) : Vec3{}};
      }
    }
    begin = end;
  }
  if (!any) return false;

  // Per vertex, the distinct entries of the corners that use it; two at most keep it shared.
  const std::size_t n = data.positions.size();
  const auto same = [](const CreaseEntry& x, const CreaseEntry& y) {
    return x.toward == y.toward && x.kind == y.kind && sameBits(x.partner, y.partner);
  };
  // Adds `e` to a vertex's entries (once); false where they have no room for it: a third crease, or
  // another entry toward the same end.
  const auto hold = [&](CreaseEntries& held, const CreaseEntry& e) {
    for (CreaseEntry& h : held) {
      if (h.kind == CreaseKind::None) {
        h = e;
        return true;
      }
      if (h.toward == e.toward) return same(h, e);
    }
    return false;
  };
  CreaseSplit split;
  split.entries.assign(n, CreaseEntries{});
  std::vector<std::uint8_t> crowded(n, 0);
  for (std::size_t c = 0; c < data.indices.size(); ++c)
    for (const CreaseEntry& e : corner[c])
      if (e.kind != CreaseKind::None && !hold(split.entries[data.indices[c]], e)) crowded[data.indices[c]] = 1;

  split.mesh = data;
  MeshData& m = split.mesh;
  split.key.assign(position.begin(), position.end());
  // A crowded vertex: one copy per distinct pair of entries among its corners (a corner's two edges
  // hold two creases at most); its first corner keeps the vertex.
  std::vector<std::uint8_t> claimed(n, 0);
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> copies;
  const auto sameEntries = [&](const CreaseEntries& x, const CreaseEntries& y) {
    return same(x[0], y[0]) && same(x[1], y[1]);
  };
  for (std::size_t c = 0; c < data.indices.size(); ++c) {
    const std::uint32_t v = data.indices[c];
    if (!crowded[v]) continue;
    CreaseEntries e = corner[c];
    if (e[0].kind == CreaseKind::None) std::swap(e[0], e[1]);
    if (!claimed[v]) {
      claimed[v] = 1;
      split.entries[v] = e;
      continue;
    }
    if (sameEntries(e, split.entries[v])) continue;
    std::vector<std::uint32_t>& made = copies[v];
    const auto found =
        std::find_if(made.begin(), made.end(), [&](std::uint32_t copy) { return sameEntries(e, split.entries[copy]); });
    if (found != made.end()) {
      m.indices[c] = *found;
      continue;
    }
    const std::uint32_t copy = std::uint32_t(m.positions.size());
    m.positions.push_back(data.positions[v]);
    m.normals.push_back(data.normals[v]);
    if (!data.texCoords.empty()) m.texCoords.push_back(data.texCoords[v]);
    if (!data.seams.empty()) m.seams.push_back(data.seams[v]);
    split.key.push_back(position[v]);
    split.entries.push_back(e);
    made.push_back(copy);
    m.indices[c] = copy;
  }
  out = std::move(split);
  return true;
}

}  // namespace fdphong::shading
