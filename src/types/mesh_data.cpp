// MeshData::validate: the CPU side of a mesh, apart from the GL upload (src/shading/mesh.cpp), so
// the loaders of fdphong::io check what they build without linking the GL core.
#include <fdphong/mesh.hpp>

#include <cmath>
#include <string>

namespace fdphong {

Status MeshData::validate() const {
  if (positions.empty()) return Error{"mesh has no positions"};
  if (indices.empty()) return Error{"mesh has no indices"};
  if (indices.size() % 3 != 0)
    return Error{"mesh index count " + std::to_string(indices.size()) + " is not a multiple of 3 (triangles only)"};
  if (!normals.empty() && normals.size() != positions.size())
    return Error{"mesh has " + std::to_string(normals.size()) + " normals for " + std::to_string(positions.size()) +
                 " positions"};
  if (!texCoords.empty() && texCoords.size() != positions.size())
    return Error{"mesh has " + std::to_string(texCoords.size()) + " texture coordinates for " +
                 std::to_string(positions.size()) + " positions"};
  if (!seams.empty() && seams.size() != positions.size())
    return Error{"mesh has " + std::to_string(seams.size()) + " seam flags for " + std::to_string(positions.size()) +
                 " positions"};
  for (std::size_t i = 0; i < indices.size(); ++i)
    if (indices[i] >= positions.size())
      return Error{"mesh index " + std::to_string(i) + " is " + std::to_string(indices[i]) + ", out of range (" +
                   std::to_string(positions.size()) + " vertices)"};
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3& p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return Error{"mesh position " + std::to_string(i) + " is not finite (NaN or Inf)"};
  }
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Vec3& n = normals[i];
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z))
      return Error{"mesh normal " + std::to_string(i) + " is not finite (NaN or Inf)"};
  }
  for (std::size_t i = 0; i < texCoords.size(); ++i)
    if (!std::isfinite(texCoords[i].x) || !std::isfinite(texCoords[i].y))
      return Error{"mesh texture coordinate " + std::to_string(i) + " is not finite (NaN or Inf)"};
  return Status::success();
}

}  // namespace fdphong
