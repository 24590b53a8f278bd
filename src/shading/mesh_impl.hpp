// Mesh::Impl: what the renderer reads of an fdphong Mesh besides its VAO - the clusters and the
// per-vertex flags of the cluster tier (clusters.hpp).
#pragma once

#include <fdphong/mesh.hpp>

#include "gl/handle.hpp"
#include "shading/clusters.hpp"
#include "shading/auto_mode.hpp"
#include "shading/frame_block.hpp"
#include "shading/patch_levels.hpp"

#include <vector>

namespace fdphong {

struct Mesh::Impl {
  gl::VertexArray vao;
  gl::Buffer vertices;
  gl::Buffer elements;
  std::uint32_t indexCount = 0;
  shading::ClusterSet clusters;
  shading::MeshGeometry geometry;  ///< the CPU's copy for adaptive levels per patch (with clusters)
  gl::Buffer plainFlags;  ///< one byte per vertex, attribute AttributeLocations::plain
  std::vector<std::uint8_t> plainUploaded;  ///< what plainFlags holds now
  /// kPlainVertex on MeshData::seams' vertices, 0 elsewhere (empty without seams): flagged as if plain in
  /// every frame, so shared edges stay at level 1 whatever the clusters around them are.
  std::vector<std::uint8_t> seams;
  /// Creases (creases.hpp): their attributes.
  bool creased = false;
  gl::Buffer creases;
  /// Auto mode's last decision for this mesh: a draw with the same renderer, configuration, frame
  /// block and frame price repeats it instead of estimating again (a static scene, a still view).
  struct AutoDecision {
    const void* renderer = nullptr;
    std::uint64_t configGeneration = 0;
    double price = -1;
    shading::FrameBlock frame{};
    std::vector<shading::ClusterKind> kinds;
    std::vector<std::uint8_t> levels;
    shading::AutoFramePrice::Part part;
  } autoDecision;
};

}  // namespace fdphong
