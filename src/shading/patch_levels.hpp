// Adaptive subdivision's levels per patch, on the CPU, from the control stage's own level functions
// (shaders/include/levels.glsl and sampled_needs.glsl compiled as C++ through glsl_as_cpp.hpp), so
// the patch draws are sized by the levels patches really get instead of the cluster tier's bound,
// which says "the screen cap" for every cluster that may hold a highlight.
//
// The GPU rounds differently (fused multiply-adds, llvmpipe's approximate pow and inversesqrt), so
// each patch's ceiling is its CPU level with a margin (kCeilingMargin); the sliver and corpus tests
// compare every patch's captured GPU level with it.
#pragma once

#include <fdphong/math.hpp>
#include <fdphong/renderer.hpp>

#include "shading/batching.hpp"
#include "shading/creases.hpp"
#include "shading/frame_block.hpp"

#include <cstdint>
#include <vector>

namespace fdphong::shading {

/// What the CPU keeps of an uploaded mesh for the mirror: object-space positions and normals, and
/// the index buffer as uploaded (each cluster's triangles contiguous).
struct MeshGeometry {
  std::vector<Vec3> positions, normals;
  std::vector<std::uint32_t> indices;
  /// Creases (creases.hpp; empty without): per vertex, its position's key and its crease entries;
  /// a crease also takes the other side's level.
  std::vector<std::uint32_t> creaseKey;
  std::vector<CreaseEntries> creaseEntries;
};

/// The ceiling is the CPU's level x (1 + kCeilingMargin) + 1, at most the highest level.
constexpr double kCeilingMargin = 0.125;

/// Whether the mirror applies to `config`: adaptive levels with the H-test (the mirror is of that
/// variant; any other configuration draws with its clusters' bounds).
bool mirrorsLevels(const Config& config);

/// The highest level each patch of a mesh can get this draw: no edge or interior of patch t gets
/// a level above its ceiling on the GPU (a patch the control stage culls only generates fewer
/// vertices). Not thread-safe across objects on one thread (the mirror's uniform block is per
/// thread, set by the constructor).
class PatchCeilings {
 public:
  /// `block`: the draw's packed uniform block; `highest`: the draw's highest level; `culls`:
  /// whether the control stage culls back-facing patches (Config::cullBackFaces, a one-sided
  /// material), as the draw's program does.
  PatchCeilings(const MeshGeometry& mesh, const FrameBlock& block, int highest, bool culls);
  /// From the patch's screen size alone (its longest edge's cap), cheap; 1 for a patch back-facing
  /// beyond doubt where the GPU culls it.
  std::uint8_t screenCeiling(std::uint32_t triangle) const;
  /// From the level functions, sampled needs included (about 7 us a patch with 8 lights here).
  std::uint8_t sampledCeiling(std::uint32_t triangle) const;
  /// The level the control stage's functions give the patch on the CPU, before the margin (the
  /// highest of its outer levels and its inner level, as if it were not culled).
  float sampledLevel(std::uint32_t triangle) const;
  /// What auto mode estimates of a patch, in (1/255)^2 averaged over the channels:
  /// its area in pixels (0 where the draw culls it as back-facing beyond doubt, or outside one clip
  /// plane; at most the viewport);
  double pixels(std::uint32_t triangle) const;
  /// Gouraud's mean squared error over it against per-pixel lighting (the lighting sampled at the
  /// centroids of the patch's triangles at level 3, more on a patch large on screen);
  float gouraudError(std::uint32_t triangle) const;
  /// sampledLevel(), and the same error with the patch subdivided at that level.
  struct Subdivided {
    float level = 1;
    float error = 0;
  };
  Subdivided subdivided(std::uint32_t triangle) const;
  /// The same mean squared error with the patch drawn as a lattice of `level` segments a side, from
  /// the lighting at the centroids of its `sides`^2 triangles at level `sides` alone (no highlight
  /// samples): for analysis with samples as dense as the pixels (fdphong-bench --level-oracle).
  float latticeError(std::uint32_t triangle, int level, int sides) const;

 private:
  struct Corners;
  Corners corners(std::uint32_t triangle) const;
  double pixelsOf(const Corners& corners) const;
  const MeshGeometry& mesh_;
  const FrameBlock& block_;
  int highest_;
  bool culls_;
  float modelView_[16], normalMatrix_[16];
};

}  // namespace fdphong::shading
