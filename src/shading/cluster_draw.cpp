// Renderer::draw through the cluster tier (clusters.hpp), as a plan (draw_plan.hpp): the clusters
// are classified on the CPU (and in auto mode each given the cheapest path within the error target,
// auto_mode.hpp), the vertices of plain clusters flagged (uploaded only when they change), and
// adjacent clusters of one kind become one range of their program: plain clusters by the Gouraud
// program in one glMultiDrawElements, auto's per-pixel ones by the Phong program, patch clusters by
// the subdivision program (its cluster variant, which keeps plain clusters' edges at level 1) in
// draws sized by their level bounds, mixed mode's tested clusters by its two passes.
#include "shading/renderer_impl.hpp"

#include "gl/state_guard.hpp"
#include "shading/auto_mode.hpp"
#include "shading/frame_block.hpp"

#include <algorithm>
#include <cstring>
#include <optional>

namespace fdphong {
namespace {

struct Ranges {
  std::vector<shading::TriangleRange> plain;
  std::vector<shading::TriangleRange> patches;
  std::vector<shading::PatchRange> bounded;  // the patch clusters one by one, with their level bounds
  std::vector<shading::TriangleRange> tested;  // mixed mode's per-triangle ones
  std::vector<shading::TriangleRange> phong;  // auto mode's per-pixel ones
};

// Adjacent clusters of one kind become one range.
Ranges rangesOf(const shading::ClusterSet& set, const std::vector<shading::ClusterKind>& kinds,
                const std::vector<std::uint8_t>& levels) {
  Ranges r;
  for (std::size_t i = 0; i < set.clusters.size(); ++i)
    if (kinds[i] == shading::ClusterKind::Patch)
      r.bounded.push_back({set.clusters[i].firstIndex / 3, set.clusters[i].indexCount / 3, int(levels[i])});
  for (std::size_t i = 0; i < set.clusters.size();) {
    std::size_t end = i + 1;
    while (end < set.clusters.size() && kinds[end] == kinds[i]) ++end;
    const std::uint32_t first = set.clusters[i].firstIndex;
    const std::uint32_t count = set.clusters[end - 1].firstIndex + set.clusters[end - 1].indexCount - first;
    if (kinds[i] == shading::ClusterKind::Plain) {
      r.plain.emplace_back(first / 3, count / 3);
    } else if (kinds[i] == shading::ClusterKind::Patch) {
      r.patches.emplace_back(first / 3, count / 3);
    } else if (kinds[i] == shading::ClusterKind::Tested) {
      r.tested.emplace_back(first / 3, count / 3);
    } else if (kinds[i] == shading::ClusterKind::Phong) {
      r.phong.emplace_back(first / 3, count / 3);
    }
    i = end;
  }
  return r;
}

}  // namespace

bool Renderer::Impl::clustered(const Mesh::Impl& mesh) const {
  return clusterTier() && !mesh.clusters.clusters.empty();
}

std::vector<shading::PatchRange> Renderer::Impl::patchCeilings(const Mesh::Impl& mesh, const shading::FrameBlock& frame,
                                                               std::vector<shading::PatchRange> bounded) const {
  // Where the clusters' bounds already fit a few draws, the mirror's cost buys nothing.
  const std::uint32_t budget = batches.budgetPatches(config, context->info);
  if (!shading::mirrorsLevels(config) || mesh.geometry.indices.empty() ||
      shading::patchDraws(bounded, config, context->info, budget).size() <= kDrawsWithoutMirror)
    return bounded;
  // Each patch's ceiling from its screen size; then the lighting's samples for the patches whose
  // ceilings weigh most, at most kSampledPatches of them.
  const shading::PatchCeilings mirror(mesh.geometry, frame, shading::highestLevel(config, context->info),
                                      config.cullBackFaces && !material.twoSided);
  std::vector<std::pair<std::uint32_t, std::uint8_t>> patches;  // triangle, ceiling
  for (const shading::PatchRange& r : bounded)
    for (std::uint32_t t = r.first; t < r.first + r.count; ++t)
      patches.emplace_back(t,
                           r.level <= 1 ? std::uint8_t(1) : std::min(mirror.screenCeiling(t), std::uint8_t(r.level)));
  std::vector<std::uint32_t> heaviest;
  for (std::uint32_t i = 0; i < patches.size(); ++i)
    if (patches[i].second > kSampleAbove) heaviest.push_back(i);
  const auto weighs = [&](std::uint32_t a, std::uint32_t b) { return patches[a].second > patches[b].second; };
  if (heaviest.size() > kSampledPatches) {
    std::nth_element(heaviest.begin(), heaviest.begin() + kSampledPatches, heaviest.end(), weighs);
    heaviest.resize(kSampledPatches);
  }
  for (std::uint32_t i : heaviest)
    patches[i].second = std::min(patches[i].second, mirror.sampledCeiling(patches[i].first));
  std::vector<shading::PatchRange> ceilings;
  for (auto [t, ceiling] : patches) {
    if (!ceilings.empty() && ceilings.back().level == ceiling && ceilings.back().first + ceilings.back().count == t)
      ++ceilings.back().count;
    else
      ceilings.push_back({t, 1, ceiling});
  }
  return ceilings;
}

Result<shading::DrawPlan> Renderer::Impl::planClustered(Mesh::Impl& mesh, const Mat4& model) {
  const DrawRequest request = clusterDraw(mesh.creased);
  // In prepare()'s order, stopping at the first failure: a draw after a failed build reports the
  // same error and builds nothing more.
  Result<GLuint> patchProgram = tierPatchProgram(mesh.creased);
  if (!patchProgram) return Error{patchProgram.error()};
  Result<GLuint> plain = plainProgram();
  if (!plain) return Error{plain.error()};
  const bool mixed = config.mode == ShadingMode::Mixed;
  // Mixed mode's two passes, for the clusters it tests per triangle (under Config::lightPerPixel the
  // per-pixel pass takes every triangle and the per-vertex one is not drawn).
  const bool perVertexDrawn = mixed && !config.lightPerPixel;
  Result<GLuint> perVertexPass = perVertexDrawn ? program(hostDraw()) : Result<GLuint>(0u);
  if (!perVertexPass) return Error{perVertexPass.error()};
  Result<GLuint> perPixelPass = mixed ? perPixelPassProgram(hostDraw()) : Result<GLuint>(0u);
  if (!perPixelPass) return Error{perPixelPass.error()};
  Result<GLuint> phong = autoMode() ? phongProgram() : Result<GLuint>(0u);
  if (!phong) return Error{phong.error()};

  shading::DrawPlan plan;
  Stats& known = plan.stats;  // what the CPU counts
  const shading::ClusterSet& set = mesh.clusters;
  const int highest = shading::highestLevel(config, context->info);
  plan.frame = packFrame(model);
  Mesh::Impl::AutoDecision& decided = mesh.autoDecision;
  const double price =
      autoPrice.known() ? autoPrice.price(shading::kAutoAim * std::max(double(userConfig.errorTarget), 1e-3)) : -1;
  const bool repeated = autoMode() && decided.renderer == this && decided.configGeneration == configGeneration &&
                        decided.price == price && std::memcmp(&decided.frame, &plan.frame, sizeof plan.frame) == 0;
  if (repeated) {
    // The same draw as last time: the same kinds, and the same part of the frame's error.
    clusterKinds = decided.kinds;
    clusterLevels = decided.levels;
    autoPrice.record(decided.part);
  } else {
    shading::classifyClusters(set, {config, material, camera, model, plan.frame}, clusterKinds, &clusterLevels,
                              highest);
    if (autoMode() && !mesh.geometry.indices.empty()) {
      const shading::PatchCeilings mirror(mesh.geometry, plan.frame, highest,
                                          config.cullBackFaces && !material.twoSided);
      shading::chooseAutoKinds(set, mirror, config.costs,
                               int(std::min<std::size_t>(lights.size(), std::size_t(kMaxLights))),
                               userConfig.errorTarget, clusterKinds, clusterEstimates, &autoPrice);
      decided = {this, configGeneration, price, plan.frame, clusterKinds, clusterLevels, autoPrice.lastPart()};
    } else {
      decided.renderer = nullptr;  // the plain flags below are another decision's
    }
  }
  // Mixed mode has no shared levels to keep; a repeated decision's flags are uploaded already.
  const bool flagged = !mixed && !repeated;
  // Seams (edges shared with another mesh) start flagged: level 1 on both sides, every frame.
  if (flagged && !mesh.seams.empty())
    plainFlags = mesh.seams;
  else
    plainFlags.assign(flagged ? set.vertexCount : 0, 0);
  for (std::size_t i = 0; i < set.clusters.size(); ++i) {
    const shading::Cluster& k = set.clusters[i];
    const shading::ClusterKind kind = clusterKinds[i];
    if (kind == shading::ClusterKind::Culled)
      ++known.clustersCulled;
    else if (kind != shading::ClusterKind::Plain)
      ++known.clustersPatch;  // Patch, Tested, Phong
    if (mixed && kind == shading::ClusterKind::Patch) known.trianglesPerPixel += k.indexCount / 3;
    if (autoMode()) {
      known.clustersGouraud += kind == shading::ClusterKind::Plain;
      known.clustersPhong += kind == shading::ClusterKind::Phong;
      known.clustersSubdiv += kind == shading::ClusterKind::Patch;
    }
    if (kind != shading::ClusterKind::Plain && kind != shading::ClusterKind::Phong) continue;
    if (kind == shading::ClusterKind::Plain) ++known.clustersPlain;
    if (mixed) known.trianglesPerVertex += k.indexCount / 3;
    if (!flagged) continue;
    for (std::uint32_t v = 0; v < k.vertexCount; ++v) {
      const std::uint32_t id = set.vertices[k.firstVertex + v];
      plainFlags[id] |= shading::kPlainVertex;
      for (std::uint32_t t = set.twinStart[id]; t < set.twinStart[id + 1]; ++t)
        plainFlags[set.twins[t]] |= shading::kPlainVertex;
    }
  }
  Ranges ranges = rangesOf(set, clusterKinds, clusterLevels);
  if (flagged && plainFlags != mesh.plainUploaded) {
    mesh.plainUploaded = plainFlags;
    plan.flagBuffer = mesh.plainFlags.id();
    plan.flags = &mesh.plainUploaded;
  }

  // Gouraud and per-pixel clusters are culled by the rasteriser, as those modes are; mixed mode's
  // tested clusters too (its geometry stage only drops what the rasteriser would certainly drop);
  // the subdivision program's control stage culls per patch.
  const bool cull = config.cullBackFaces && !material.twoSided;
  const bool drawsPatches = !ranges.patches.empty(), testsTriangles = !ranges.tested.empty();
  plan.steps.push_back({*plain, false, cull, std::move(ranges.plain)});
  plan.steps.push_back({*phong, false, cull, std::move(ranges.phong)});
  if (mixed) {
    // The clusters that may hold a highlight: small triangles per pixel, whole; large ones by the
    // per-triangle test, in its two passes.
    for (auto [first, count] : ranges.patches) known.patches += count;
    for (auto [first, count] : ranges.tested) known.patches += count;
    plan.steps.push_back({*patchProgram, false, cull, std::move(ranges.patches)});
    if (perVertexDrawn) plan.steps.push_back({*perVertexPass, false, cull, ranges.tested});
    plan.steps.push_back({*perPixelPass, false, cull, std::move(ranges.tested)});
  } else if (drawsPatches) {
    // Draws sized by each cluster's level bound (or each patch's ceiling), not by every patch at
    // the highest level.
    const std::vector<shading::PatchRange> bounded = patchCeilings(mesh, plan.frame, std::move(ranges.bounded));
    for (const shading::PatchRange& r : bounded) known.patches += r.count;
    plan.steps.push_back(
        {*patchProgram, true, false,
         shading::patchDraws(bounded, config, context->info, batches.budgetPatches(config, context->info))});
  }
  // Steps with nothing to draw go; an empty plan draws nothing. The first program bound is the
  // first that draws (binding the patch program for nothing costs llvmpipe a state validation of its
  // tessellation stages).
  plan.steps.erase(
      std::remove_if(plan.steps.begin(), plan.steps.end(), [](const shading::DrawStep& s) { return s.ranges.empty(); }),
      plan.steps.end());
  if (plan.steps.empty()) plan.steps.push_back({*plain, false, cull, {}});

  plan.vertexArray = mesh.vao.id();
  plan.indexSize = 4;
  plan.what = mixed ? "mixed, clusters" : "subdiv, clusters";
  // The patch variant's counters only when patches are drawn (zeroing and reading them costs a
  // buffer upload and a readback per draw).
  plan.measure.counters = drawsPatches && shading::usesPatchCounters(variant(request), context->info);
  plan.measure.triangleCounters = testsTriangles && shading::usesTriangleCounters(variant(request), context->info);
  plan.measure.queries = config.collectStats;
  plan.measure.invocations = plan.measure.queries && context->info.pipelineStatistics && !mixed;
  if (!plan.measure.counters && !mixed) {
    known.patchesSubdivided = known.patches;  // no per-patch filtering measured in this draw
    known.patchCountsMeasured = !drawsPatches && config.collectStats;  // no patches: all counts known (0)
  }
  return plan;
}

}  // namespace fdphong
