// Renderer::draw through the cluster tier (clusters.hpp): the clusters are classified on the CPU,
// the vertices of plain clusters flagged (uploaded only when they change), the plain clusters drawn
// by the Gouraud program in one glMultiDrawElements and the patch clusters by the subdivision
// program (its cluster variant, which keeps plain clusters' edges at level 1), both under one
// StateGuard, one frame block and one set of statistics queries.
#include "shading/renderer_impl.hpp"

#include "gl/state_guard.hpp"
#include "shading/auto_mode.hpp"
#include "shading/frame_block.hpp"

#include <algorithm>
#include <optional>

namespace fdphong {
namespace {

struct Ranges {
  std::vector<GLsizei> plainCounts;
  std::vector<const void*> plainOffsets;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> patches;  // first triangle, triangles
  std::vector<shading::PatchRange> bounded;  // the patch clusters one by one, with their level bounds
  std::vector<std::pair<std::uint32_t, std::uint32_t>> tested;   // mixed mode's per-triangle ones
  std::vector<std::pair<std::uint32_t, std::uint32_t>> phong;    // auto mode's per-pixel ones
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
      r.plainCounts.push_back(GLsizei(count));
      r.plainOffsets.push_back(reinterpret_cast<const void*>(std::uintptr_t(first) * sizeof(std::uint32_t)));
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

// One glMultiDrawElements over triangle ranges (first triangle, triangles) of the mesh's buffer.
void drawTriangleRanges(const gl::Functions& g, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& ranges) {
  std::vector<GLsizei> counts;
  std::vector<const void*> offsets;
  for (auto [first, count] : ranges) {
    counts.push_back(GLsizei(count * 3));
    offsets.push_back(reinterpret_cast<const void*>(std::uintptr_t(first) * 3 * sizeof(std::uint32_t)));
  }
  g.MultiDrawElements(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(), GLsizei(counts.size()));
}

}  // namespace

bool Renderer::Impl::clustered(const Mesh::Impl& mesh) const {
  return clusterTier() && !mesh.clusters.clusters.empty();
}

Result<GLuint> Renderer::Impl::plainProgram() {
  Config gouraud = config;
  gouraud.mode = ShadingMode::Gouraud;
  return programs.get(shading::describeVariant({gouraud, material, lights, false, false, false}, context->info),
                      config.uniformBinding, config.textureUnit);
}

Result<GLuint> Renderer::Impl::phongProgram() {
  Config phong = config;
  phong.mode = ShadingMode::Phong;
  return programs.get(shading::describeVariant({phong, material, lights, false, false, false}, context->info),
                      config.uniformBinding, config.textureUnit);
}

Result<GLuint> Renderer::Impl::tierPatchProgram() {
  return config.mode == ShadingMode::Mixed ? phongProgram() : program(clusterDraw());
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
      patches.emplace_back(t, r.level <= 1 ? std::uint8_t(1) : std::min(mirror.screenCeiling(t), std::uint8_t(r.level)));
  std::vector<std::uint32_t> heaviest;
  for (std::uint32_t i = 0; i < patches.size(); ++i)
    if (patches[i].second > kSampleAbove) heaviest.push_back(i);
  const auto weighs = [&](std::uint32_t a, std::uint32_t b) { return patches[a].second > patches[b].second; };
  if (heaviest.size() > kSampledPatches) {
    std::nth_element(heaviest.begin(), heaviest.begin() + kSampledPatches, heaviest.end(), weighs);
    heaviest.resize(kSampledPatches);
  }
  for (std::uint32_t i : heaviest) patches[i].second = std::min(patches[i].second, mirror.sampledCeiling(patches[i].first));
  std::vector<shading::PatchRange> ceilings;
  for (auto [t, ceiling] : patches) {
    if (!ceilings.empty() && ceilings.back().level == ceiling && ceilings.back().first + ceilings.back().count == t)
      ++ceilings.back().count;
    else
      ceilings.push_back({t, 1, ceiling});
  }
  return ceilings;
}

Status Renderer::Impl::drawClustered(Mesh::Impl& mesh, const Mat4& model) {
  if (std::optional<shading::MeasuredDraw> old = queries.advance()) learn(*old);
  stats = Stats{};
  const DrawRequest request = clusterDraw();
  // In prepare()'s order, stopping at the first failure: a draw after a failed build reports the
  // same error and builds nothing more.
  Result<GLuint> patchProgram = tierPatchProgram();
  Result<GLuint> plain = patchProgram ? plainProgram() : Result<GLuint>(Error{patchProgram.error()});
  const bool mixed = config.mode == ShadingMode::Mixed;
  // Mixed mode's two passes, for the clusters it tests per triangle.
  Result<GLuint> perVertexPass = plain && mixed ? program(hostDraw()) : Result<GLuint>(0u);
  Result<GLuint> perPixelPass = perVertexPass && mixed ? perPixelPassProgram(hostDraw()) : Result<GLuint>(0u);
  Result<GLuint> phong = perPixelPass && autoMode() ? phongProgram() : Result<GLuint>(0u);
  takeProgramBuilds();
  if (!patchProgram) return Error{patchProgram.error()};
  if (!plain) return Error{plain.error()};
  if (!perVertexPass) return Error{perVertexPass.error()};
  if (!perPixelPass) return Error{perPixelPass.error()};
  if (!phong) return Error{phong.error()};

  const shading::ClusterSet& set = mesh.clusters;
  const int highest = shading::highestLevel(config, context->info);
  shading::classifyClusters(set, {config, material, lights, camera, model}, clusterKinds, &clusterLevels, highest);
  const shading::FrameBlock frame = packFrame(model);
  if (autoMode() && !mesh.geometry.indices.empty()) {
    const shading::PatchCeilings mirror(mesh.geometry, frame, highest, config.cullBackFaces && !material.twoSided);
    shading::chooseAutoKinds(set, mirror, config.costs, int(std::min<std::size_t>(lights.size(), std::size_t(kMaxLights))),
                             userConfig.errorTarget, clusterKinds, clusterEstimates);
  }
  plainFlags.assign(mixed ? 0 : set.vertexCount, 0);  // mixed mode has no shared levels to keep
  for (std::size_t i = 0; i < set.clusters.size(); ++i) {
    const shading::Cluster& k = set.clusters[i];
    const shading::ClusterKind kind = clusterKinds[i];
    if (kind == shading::ClusterKind::Culled) ++stats.clustersCulled;
    else if (kind != shading::ClusterKind::Plain) ++stats.clustersPatch;  // Patch, Tested, Phong
    if (mixed && kind == shading::ClusterKind::Patch) stats.trianglesPerPixel += k.indexCount / 3;
    if (autoMode()) {
      stats.clustersGouraud += kind == shading::ClusterKind::Plain;
      stats.clustersPhong += kind == shading::ClusterKind::Phong;
      stats.clustersSubdiv += kind == shading::ClusterKind::Patch;
    }
    if (kind != shading::ClusterKind::Plain && kind != shading::ClusterKind::Phong) continue;
    if (kind == shading::ClusterKind::Plain) ++stats.clustersPlain;
    if (mixed) {
      stats.trianglesPerVertex += k.indexCount / 3;
      continue;
    }
    // 255: the attribute is a normalised unsigned byte, read as 1.0
    for (std::uint32_t v = 0; v < k.vertexCount; ++v) {
      const std::uint32_t id = set.vertices[k.firstVertex + v];
      plainFlags[id] = 255;
      for (std::uint32_t t = set.twinStart[id]; t < set.twinStart[id + 1]; ++t) plainFlags[set.twins[t]] = 255;
    }
  }
  Ranges ranges = rangesOf(set, clusterKinds, clusterLevels);
  if (!mixed) ranges.bounded = patchCeilings(mesh, frame, std::move(ranges.bounded));

  gl::ErrorScope errors(*context, "draw");
  gl::StateGuard guard(gl(), config.uniformBinding, config.atomicCounterBinding, config.textureUnit,
                       context->info.atomicCounters);
  const gl::Functions& g = gl();
  uploadFrame(frame);
  if (!mixed && plainFlags != mesh.plainUploaded) {
    g.BindBuffer(GL_ARRAY_BUFFER, mesh.plainFlags.id());
    g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(plainFlags.size()), plainFlags.data(), GL_STREAM_DRAW);
    mesh.plainUploaded = plainFlags;
  }
  shading::Measurements measure;
  // The patch variant's counters only when patches are drawn (zeroing and reading them costs a
  // buffer upload and a readback per draw).
  measure.counters = !ranges.patches.empty() && shading::usesPatchCounters(variant(request), context->info);
  measure.triangleCounters = !ranges.tested.empty() && shading::usesTriangleCounters(variant(request), context->info);
  measure.queries = config.collectStats;
  measure.invocations = measure.queries && context->info.pipelineStatistics && !mixed;
  if (measure.counters || measure.triangleCounters) queries.bindCounters(config.atomicCounterBinding);
  // The first program this draw runs (binding the patch program for nothing costs llvmpipe a
  // state validation of its tessellation stages).
  setPipelineState(ranges.plainCounts.empty() ? *patchProgram : *plain, mesh.vao.id());

  queries.begin(measure);
  if (!ranges.plainCounts.empty()) {
    const bool rasterCull = config.cullBackFaces && !material.twoSided;
    rasterCull ? g.Enable(GL_CULL_FACE) : g.Disable(GL_CULL_FACE);
    g.MultiDrawElements(GL_TRIANGLES, ranges.plainCounts.data(), GL_UNSIGNED_INT, ranges.plainOffsets.data(),
                        GLsizei(ranges.plainCounts.size()));
    ++stats.drawCalls;
  }
  if (!ranges.phong.empty()) {  // auto mode's per-pixel clusters, culled by the rasteriser as Phong is
    g.UseProgram(*phong);
    const bool rasterCull = config.cullBackFaces && !material.twoSided;
    rasterCull ? g.Enable(GL_CULL_FACE) : g.Disable(GL_CULL_FACE);
    drawTriangleRanges(g, ranges.phong);
    ++stats.drawCalls;
  }
  if (mixed) {
    // The clusters that may hold a highlight: small triangles per pixel, whole; large ones by the
    // per-triangle test, in its two passes. (Raster culling stays on, as for the plain clusters.)
    const std::pair<GLuint, const std::vector<std::pair<std::uint32_t, std::uint32_t>>*> passes[] = {
        {*patchProgram, &ranges.patches}, {*perVertexPass, &ranges.tested}, {*perPixelPass, &ranges.tested}};
    for (auto [program, list] : passes) {
      if (list->empty()) continue;
      g.UseProgram(program);
      drawTriangleRanges(g, *list);
      ++stats.drawCalls;
    }
    for (auto [first, count] : ranges.patches) stats.patches += count;
    for (auto [first, count] : ranges.tested) stats.patches += count;
  } else if (!ranges.patches.empty()) {
    if (!ranges.plainCounts.empty() || !ranges.phong.empty()) g.UseProgram(*patchProgram);
    g.Disable(GL_CULL_FACE);  // the control stage culls per patch
    g.PatchParameteri(GL_PATCH_VERTICES, 3);
    // Draws sized by each cluster's level bound, not by every patch at the highest level.
    submitPatches(ranges.bounded, 4);
    for (const shading::PatchRange& r : ranges.bounded) stats.patches += r.count;
  }
  if (!measure.counters && !mixed) {
    stats.patchesSubdivided = stats.patches;  // no per-patch filtering measured in this draw
    stats.patchCountsMeasured = ranges.patches.empty() && config.collectStats;  // no patches: all counts known (0)
  }
  queries.end(stats);
  if (std::string raised = errors.raised(); !raised.empty())
    return Error{std::string("draw (") + modeName(config.mode) + ", clusters) raised " + raised};
  return Status::success();
}

}  // namespace fdphong
