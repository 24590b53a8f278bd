// Creases at upload. A crease is an edge whose sides have their own vertices at its ends, with other
// normals (flat shading, hard edges): the two patches would ask it for different levels, because
// the levels read the normals (levels.glsl), and open a crack. The control stage gives a crease
// edge the larger of the two sides' levels, which both sides compute from the same values
// (subdivision.tesc), so each side must know the other side's normals at the edge's ends.
//
// Each vertex carries the key of its position (one number per bit-equal position) and up to two
// entries, one per crease that leaves it: the key of the crease's other end, its kind, and the
// other side's normal at this end. An edge is a crease where each end holds an entry toward the
// other's key: a function of the edge's positions alone, so every side decides alike, and an edge
// that is no crease never matches (the keys are exact). A vertex shared by triangles whose corners
// together see more than two creases (a fan with a crease inside it, a vertex where three faces
// meet with one triangle) gets a copy per distinct pair of entries among its corners. An edge with
// three or more sides of different normals stays at level 1. Per draw, where one side is drawn
// whole (a plain or per-pixel cluster), the vertices at its positions are flagged with it, so the
// other side keeps the edge at level 1 too (ClusterSet::twins, cluster_draw.cpp).
#pragma once

#include <fdphong/mesh.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace fdphong::shading {

enum class CreaseKind : std::uint8_t {
  None = 0,     ///< no entry
  Partner = 1,  ///< a crease of two sides: the edge also takes the other side's level
  Whole = 2,    ///< three or more sides with different normals: level 1 on every side
};

/// A crease that leaves a vertex: toward the vertex at the position with key `toward`.
struct CreaseEntry {
  std::uint32_t toward = 0;
  CreaseKind kind = CreaseKind::None;
  Vec3 partner{};  ///< the other side's normal at this end (Partner)
};
using CreaseEntries = std::array<CreaseEntry, 2>;

/// The entry of `e` toward the position `key`, or null.
inline const CreaseEntry* creaseToward(const CreaseEntries& e, std::uint32_t key) {
  for (const CreaseEntry& x : e)
    if (x.kind != CreaseKind::None && x.toward == key) return &x;
  return nullptr;
}

/// The keys are exact in the float attribute the control stage reads: meshes with more positions
/// keep no crease watertight (splitAtCreases is false).
constexpr std::uint32_t kMaxCreasePositions = (1u << 24) - 2;

struct CreaseSplit {
  MeshData mesh;  ///< the input with the copies appended (seams and texture kept)
  /// Per vertex of `mesh`: its position's key and its entries.
  std::vector<std::uint32_t> key;
  std::vector<CreaseEntries> entries;
};

/// Finds the creases of a validated mesh with normals. False (and `out` untouched) where it has none.
bool splitAtCreases(const MeshData& data, CreaseSplit& out);

}  // namespace fdphong::shading
