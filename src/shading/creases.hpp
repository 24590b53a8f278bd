// Creases at upload. A crease is an edge whose sides have their own vertices at its ends, with other
// normals (flat shading, hard edges): the two patches would ask it for different levels, because
// the levels read the normals (levels.glsl), and open a crack. The corner opposite each side of a
// crease (the edge gl_TessLevelOuter[k] of corner k) gets a vertex of its own, which carries the
// other side's normals at the ends of that edge. The control stage gives a
// crease edge the larger of the two sides' levels, which both sides compute from the same values
// (subdivision.tesc). An edge with three or more sides of different normals stays at level 1.
// Per draw, where one side is drawn whole (a plain or per-pixel cluster), the other is flagged to
// keep the edge at level 1 too (cluster_draw.cpp).
#pragma once

#include <fdphong/mesh.hpp>

#include <cstdint>
#include <vector>

namespace fdphong::shading {

enum class CreaseKind : std::uint8_t {
  None = 0,     ///< the edge opposite the vertex is no crease (or the vertex is shared)
  Partner = 1,  ///< a crease of two sides: CreaseSplit::partnerA/B hold the other side's normals
  Whole = 2,    ///< three or more sides with different normals: level 1 on every side
};

struct CreaseSplit {
  MeshData mesh;  ///< the input with the creases' own vertices appended (seams and texture kept)
  /// Per vertex of `mesh`, for the edge opposite it in its triangle (from the next corner, A, to
  /// the previous one, B; a vertex with a crease belongs to one triangle): its kind, and the other
  /// side's normals at A and B.
  std::vector<CreaseKind> kind;
  std::vector<Vec3> partnerA, partnerB;
  /// The two sides of each Partner crease, each as the vertex opposite the edge.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> sides;
};

/// Finds the creases of a validated mesh with normals. False (and `out` untouched) where it has none.
bool splitAtCreases(const MeshData& data, CreaseSplit& out);

}  // namespace fdphong::shading
