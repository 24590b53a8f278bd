// Mesh::Impl: what the renderer reads of an fdphong Mesh besides its VAO - the clusters and the
// per-vertex flags of the cluster tier (clusters.hpp).
#pragma once

#include <fdphong/mesh.hpp>

#include "gl/handle.hpp"
#include "shading/clusters.hpp"
#include "shading/patch_levels.hpp"

#include <vector>

namespace fdphong {

struct Mesh::Impl {
  gl::VertexArray vao;
  gl::Buffer vertices;
  gl::Buffer elements;
  std::uint32_t indexCount = 0;
  shading::ClusterSet clusters;
  shading::MeshGeometry geometry;        ///< the CPU's copy for adaptive levels per patch (with clusters)
  gl::Buffer plainFlags;                 ///< one byte per vertex, attribute AttributeLocations::plain
  std::vector<std::uint8_t> plainUploaded;  ///< what plainFlags holds now
};

}  // namespace fdphong
