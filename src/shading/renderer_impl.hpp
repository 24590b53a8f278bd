// Renderer::Impl: the composition of the shading units (program cache, frame packing, batching,
// statistics queries) that renderer.cpp and capture.cpp share.
#pragma once

#include <fdphong/renderer.hpp>

#include "gl/context_impl.hpp"
#include "gl/handle.hpp"
#include "shading/auto_mode.hpp"
#include "shading/batching.hpp"
#include "shading/clusters.hpp"
#include "shading/draw_path.hpp"
#include "shading/draw_plan.hpp"
#include "shading/frame_block.hpp"
#include "shading/mesh_impl.hpp"
#include "shading/program_cache.hpp"
#include "shading/statistics_queries.hpp"

#include <vector>

namespace fdphong {

/// What a draw is for: a host's frame, or one of capture()'s two passes. Passed explicitly, so
/// no mode flag of the configuration changes meaning behind the caller.
struct DrawRequest {
  bool collectStats = true;
  bool capture = false;
  bool clusters = false;  ///< the patch variant of the cluster tier (reads the plain flags)
  bool creases = false;  ///< subdivision of a mesh with creases (reads their attributes, creases.hpp)
};

inline GLenum indexType(int indexSize) {
  return indexSize == 4 ? GL_UNSIGNED_INT : indexSize == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE;
}

/// What the renderer draws with for `config`: auto mode is adaptive subdivision through the cluster
/// tier, with some clusters drawn by Gouraud or per-pixel Phong (cluster_draw.cpp).
Config drawingConfig(const Config& config);

struct Renderer::Impl {
  const Context::Impl* context = nullptr;
  Config userConfig;  ///< as set (Renderer::config())
  Config config;  ///< drawingConfig(userConfig): what every path below reads
  bool autoMode() const { return userConfig.mode == ShadingMode::Auto; }
  std::vector<Light> lights;
  Material material;
  Camera camera;
  Stats stats;
  shading::ProgramCache programs;
  shading::BatchSizer batches;
  shading::StatisticsQueries queries;
  shading::AutoFramePrice autoPrice;  ///< auto mode's error shared across a frame's draws
  /// Which configuration of which renderer (auto's repeated decisions, mesh_impl.hpp): a number no
  /// other renderer or configuration of any renderer in the process has had (a renderer created
  /// where a destroyed one lived must not repeat that one's decisions).
  std::uint64_t configGeneration = 0;
  static std::uint64_t nextConfigGeneration();
  std::uint64_t programsBuiltSeen = 0;  ///< programs.built() when the last draw took its count
  double buildMsSeen = 0;
  gl::Buffer frameBuffer;
  gl::Buffer captureBuffer;

  const gl::Functions& gl() const { return context->gl; }

  /// A draw of the host's: statistics as configured, no capture.
  DrawRequest hostDraw() const { return {config.collectStats, false}; }
  shading::VariantRequest variant(const DrawRequest& request) const {
    shading::VariantRequest v{config, material, lights, request.capture, request.collectStats, request.clusters};
    v.creases = request.creases && shading::pathOf(config) == shading::DrawPath::Subdivision;
    return v;
  }
  // The programs a configuration draws with (draw_programs.cpp).
  Result<GLuint> program(const DrawRequest& request);
  /// Mixed mode's per-pixel pass (program(request) is its per-vertex pass).
  Result<GLuint> perPixelPassProgram(const DrawRequest& request);
  /// The cluster tier applies to this configuration (fdphong's own meshes with clusters): in
  /// subdivision, plain clusters skip the patch path; in mixed mode, clusters that cannot hold a
  /// highlight skip its per-triangle test and are drawn by the Gouraud program.
  bool clusterTier() const {
    const shading::DrawPath path = shading::pathOf(config);
    return config.clusters && (path == shading::DrawPath::Subdivision || path == shading::DrawPath::Mixed);
  }
  DrawRequest clusterDraw(bool creases = false) const { return {config.collectStats, false, true, creases}; }
  /// The cluster tier's plain path: this configuration's Gouraud program.
  Result<GLuint> plainProgram();
  /// The cluster tier's other path: subdivision's patch program, or in mixed mode this
  /// configuration's Phong program (a cluster that may hold a highlight is shaded per pixel whole:
  /// on llvmpipe a branch in the fragment stage runs both of its sides, and the per-triangle
  /// geometry stage costs more than it saves, docs/benchmarks.md).
  Result<GLuint> tierPatchProgram(bool creases = false);
  /// This configuration's per-pixel Phong program (mixed and auto mode's per-pixel clusters).
  Result<GLuint> phongProgram();
  /// Builds what draw(mesh) will run (the cluster tier's two programs, or the one variant), so that
  /// create, setConfig, setLights, setMaterial and reloadShaders report its errors.
  Status prepare();
  /// Puts the programs built since the previous draw into `stats`.
  void takeProgramBuilds();

  // A draw, top-down: beginDraw, a planner, execute.
  /// A slot of its own for this draw's measurements; an old draw's results the host never read
  /// still teach the batch sizer, if the GPU has them.
  void beginDraw();
  /// A whole index buffer in one program (or mixed mode's two, or patch draws cut by the batch
  /// sizer) (renderer.cpp).
  Result<shading::DrawPlan> planIndexed(GLuint vao, std::uint32_t indexCount, int indexSize, const Mat4& model,
                                        const DrawRequest& request);
  /// Whether draw(mesh) goes through the cluster tier (cluster_draw.cpp).
  bool clustered(const Mesh::Impl& mesh) const;
  /// The cluster tier's plan: each cluster culled or given a path, its ranges per program.
  Result<shading::DrawPlan> planClustered(Mesh::Impl& mesh, const Mat4& model);
  /// Adaptive levels: the patch clusters' ranges with their cluster bounds replaced by each patch's
  /// ceiling on the CPU (patch_levels.hpp), when the bounds would cut the patches into more than
  /// kDrawsWithoutMirror draws: every patch's screen cap, and the level functions for the
  /// kSampledPatches patches of the highest caps above kSampleAbove.
  std::vector<shading::PatchRange> patchCeilings(const Mesh::Impl& mesh, const shading::FrameBlock& frame,
                                                 std::vector<shading::PatchRange> bounded) const;
  static constexpr std::size_t kDrawsWithoutMirror = 16;
  static constexpr std::size_t kSampledPatches = 128;
  static constexpr std::uint8_t kSampleAbove = 8;
  /// The one draw skeleton (draw_execute.cpp): takes the program builds, returns the planner's
  /// error, else issues the plan under one ErrorScope and StateGuard with its queries.
  Status execute(Result<shading::DrawPlan> plan);
  /// beginDraw, planIndexed, execute (drawVertexArray, capture) (renderer.cpp).
  Status drawIndexed(GLuint vao, std::uint32_t indexCount, int indexSize, const Mat4& model,
                     const DrawRequest& request);

  /// Reads the last draw's results into `stats` (and the batch sizer), waiting for the GPU
  /// (draw_execute.cpp, with learn).
  void resolve();
  /// The batch sizer learns from a draw's measured triangles.
  void learn(const shading::MeasuredDraw& draw);
  shading::FrameBlock packFrame(const Mat4& model) const {
    shading::FrameBlock frame{};
    shading::packFrame(frame, {camera, material, lights, config, context->info.maxTessGenLevel}, model);
    return frame;
  }

 private:
  std::vector<shading::ClusterKind> clusterKinds;  ///< scratch of planClustered
  std::vector<std::uint8_t> clusterLevels;  ///< scratch of planClustered: patch clusters' level bounds
  std::vector<shading::ClusterEstimate> clusterEstimates;  ///< scratch of planClustered (auto mode)
  std::vector<std::uint8_t> plainFlags;  ///< scratch of planClustered
};

}  // namespace fdphong
