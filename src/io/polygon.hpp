// Polygons of a file (OBJ faces) into triangles.
#pragma once

#include <fdphong/math.hpp>

#include <cstdint>
#include <vector>

namespace fdphong::io {

/// Triangulates one polygon (corner indices into `pos`) by ear clipping in its dominant plane,
/// appending to `out`; falls back to a fan when the polygon has more than 64 corners, is degenerate
/// or self-intersecting.
void triangulatePolygon(const std::vector<Vec3>& pos, const std::vector<std::uint32_t>& poly,
                        std::vector<std::uint32_t>& out);

}  // namespace fdphong::io
