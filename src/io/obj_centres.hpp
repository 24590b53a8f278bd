// Where the OBJ loader re-centres its objects (obj.cpp, recentre): one centre for every group of
// shapes that share a position, so that objects meeting along an edge keep that edge's positions
// bit for bit equal under one transform (io::markSharedEdges, MeshData::seams), as the file has
// them, while objects far apart keep a centre of their own (float precision near each).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace fdphong::io::detail {

/// `positions`: the file's positions, three doubles each; `shapeVertices[s]`: the position indices
/// shape s uses (out-of-range ones are ignored). Returns each shape's centre: the middle of the
/// bounds of every shape joined to it through shared positions (equal in value), rounded to float
/// once; (0, 0, 0) for a shape without positions.
std::vector<std::array<float, 3>> sharedCentres(const std::vector<double>& positions,
                                                const std::vector<std::vector<std::uint32_t>>& shapeVertices);

}  // namespace fdphong::io::detail
