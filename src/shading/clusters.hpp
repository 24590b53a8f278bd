// The cluster tier in front of the patch path. At upload a mesh is split into clusters of at most
// kClusterTriangles triangles (meshoptimizer's meshlets), its index buffer reordered so each
// cluster is one contiguous range. Per draw, on the CPU, each cluster is
//   culled  outside the frustum, or back-facing by its cone of face normals;
//   plain   no edge of it can need more than level 1: drawn by the Gouraud vertex path, never
//           entering the tessellation stages;
//   patch   the tessellation path, whose control stage keeps its per-patch decisions.
// Watertightness does not rest on the CPU's bounds: every vertex of a plain cluster is flagged (a
// per-vertex attribute), with its twins across texture seams, and the control stage gives level 1
// to every edge whose two endpoints are flagged, so a patch sharing an edge with a plain cluster
// agrees with it on that edge. The bounds only decide quality: they are conservative for each light
// (a cluster is plain only if its bounding sphere, normal cones and light cones admit no highlight,
// diffuse need or screen size worth an edge level), but take the largest need of any one light
// where the control stage sums the lights' specular needs (clusters.cpp, regionNeed, says why).
#pragma once

#include <fdphong/mesh.hpp>
#include <fdphong/renderer.hpp>

#include "shading/frame_block.hpp"

#include <cstdint>
#include <vector>

namespace fdphong::shading {

constexpr std::size_t kClusterVertices = 64;
constexpr std::size_t kClusterTriangles = 124;

/// Bounds of a cluster's shading normals (Cluster::normals, Cluster::own).
struct NormalBounds {
  Vec3 axis;  ///< their cone, object space
  float angle = 4;  ///< its half-angle in radians; >= 1.5: no useful bound
  /// The same normals split by the direction each triangle faces (its mean vertex normal's
  /// dominant axis, +-x, +-y, +-z): one cone per non-empty group, holding the three vertex normals
  /// of each of its triangles and so every normal interpolated over them. The highlight bound of a
  /// cluster is the largest over these cones, far tighter than the one cone of a cluster that wraps
  /// a corner or a cylinder.
  std::uint8_t facingCones = 0;
  Vec3 facingAxis[6];
  float facingAngle[6] = {4, 4, 4, 4, 4, 4};
  float edgeNormalAngle = 4;  ///< the largest angle between the two normals of any of its edges (radians)
};

struct Cluster {
  std::uint32_t firstIndex = 0, indexCount = 0;  ///< its range of the reordered index buffer
  std::uint32_t firstVertex = 0, vertexCount = 0;  ///< its vertices, in ClusterSet::vertices
  Vec3 centre;  ///< bounding sphere, object space
  float radius = 0;
  Vec3 coneApex, coneAxis;  ///< face normals (meshoptimizer): back-facing from every eye in the cone
  float coneCutoff = 1;  ///< cos of the cone's half-angle; >= 1: no useful cone
  /// The vertex normals with their crease partners' (creases.hpp): a crease takes the other side's
  /// level too, so these bound a patch cluster's levels.
  NormalBounds normals;
  /// The vertex normals alone: whether the cluster is drawn plain (its creases then stay at level 1
  /// on the other side too). The same as `normals` where `partners` is false.
  NormalBounds own;
  bool partners = false;
  float longestEdge = 0;  ///< object space
};

struct ClusterSet {
  std::vector<Cluster> clusters;
  std::vector<std::uint32_t> vertices;  ///< each cluster's vertices (mesh vertex ids), concatenated
  std::uint32_t vertexCount = 0;  ///< of the mesh
  /// Twins: other vertices with the same position and normal bits (a texture seam splits a vertex
  /// that the control stage's level function, which reads only positions and normals, treats as
  /// one): vertex v's are twins[twinStart[v] .. twinStart[v + 1]). A plain cluster's vertices are
  /// flagged with their twins, or a patch across a seam would subdivide an edge the plain cluster
  /// draws whole.
  std::vector<std::uint32_t> twinStart, twins;
};

struct CreaseSplit;

/// Splits `data` into clusters; `indices` becomes the index buffer with each cluster's triangles
/// contiguous (the same triangles, the same winding). With `creases` (split from `data`) the
/// clusters are cut from `data` and hold the split mesh's triangles and vertices (`indices` is the
/// split mesh's), and a cluster's normal cones and edge angles also hold the other side's normals
/// of its creases, whose levels its edges take (creases.hpp): its bounds hold for them too.
ClusterSet buildClusters(const MeshData& data, std::vector<std::uint32_t>& indices,
                         const CreaseSplit* creases = nullptr);

/// The per-vertex flag byte the control stage reads (AttributeLocations::plain, a normalised byte):
/// kPlainVertex, the vertex of a cluster drawn whole (an edge between two such vertices stays at
/// level 1).
constexpr std::uint8_t kPlainVertex = 0x80;

/// Mixed mode: Plain is Gouraud for the whole cluster, Patch per-pixel Phong for the whole cluster,
/// Tested the geometry stage's per-triangle choice (clusters of triangles large enough on screen
/// for per-pixel savings to outweigh the test, kMixedTestPixels).
/// Auto mode (auto_mode.hpp): Phong per-pixel Phong for the whole cluster, Plain and Patch as in
/// subdivision.
enum class ClusterKind : std::uint8_t { Culled, Plain, Patch, Tested, Phong };

/// Mixed mode tests a cluster per triangle when its triangles cover at least this many pixels each
/// (estimated from its projected bounding sphere): the geometry stage's highlight test costs about
/// what per-pixel lighting with 8 lights costs over a few hundred pixels on llvmpipe.
constexpr double kMixedTestPixels = 256;

/// What the classification of one draw needs.
struct ClusterDraw {
  const Config& config;
  const Material& material;
  const Camera& camera;
  const Mat4& model;
  /// The draw's frame block (packFrame): the lights in eye space, in packing order, and everything
  /// else the control stage's bounds read.
  const FrameBlock& frame;
};

/// The kind of every cluster for this draw, and with `levels` (subdivision) the highest level any
/// edge or interior of each patch cluster can get this draw, at most `highestLevel` (0 for the
/// other kinds): adaptive levels from the CPU bound of the control stage's own bound, which the
/// sampled levels never exceed (sampled_needs.glsl); other configurations their highest level.
void classifyClusters(const ClusterSet& set, const ClusterDraw& draw, std::vector<ClusterKind>& kinds,
                      std::vector<std::uint8_t>* levels = nullptr, int highestLevel = 64);

}  // namespace fdphong::shading
