// How many patches one draw range takes (the ranges of a patch step are drawn by one
// glMultiDrawElements; Mesa's draw module runs each range alone). Two limits: the driver's (Mesa's
// software renderers wrap the evaluation stage's 16-bit indices past 65536 vertices in one run:
// ContextInfo::maxTessellatedVerticesPerRun), for the worst case of every patch at the variant's
// highest level; and a budget of generated triangles per range, sized from what the last draw
// measured, because llvmpipe's cost per run grows faster than what the run generates.
#pragma once

#include <fdphong/renderer.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace fdphong::shading {

/// The highest level any edge or interior of this configuration can get on this context.
int highestLevel(const Config& config, const ContextInfo& info);

/// Vertices the tessellator generates for one patch with every level at `level`.
std::uint32_t verticesPerPatch(const Config& config, int level);

/// Whether two configurations can give different levels (so a measured size is stale).
bool levelsMayDiffer(const Config& a, const Config& b);

/// Patches whose levels are bounded: `count` patches from triangle `first` of the index buffer,
/// none with any level above `level`.
struct PatchRange {
  std::uint32_t first = 0, count = 0;
  int level = 1;
};

/// Draw calls (first triangle, patches) for `ranges`, in their order: ranges that follow each
/// other in the index buffer share a draw while every patch of it at its range's bound stays under
/// the driver's per-run vertex limit (ContextInfo::maxTessellatedVerticesPerRun, the whole draw
/// counted as one run) and the draw holds at most `budgetPatches` patches (0: no limit).
std::vector<std::pair<std::uint32_t, std::uint32_t>> patchDraws(const std::vector<PatchRange>& ranges,
                                                                const Config& config, const ContextInfo& info,
                                                                std::uint32_t budgetPatches);

class BatchSizer {
 public:
  /// Patches per draw call by the triangle budget (patchDraws' `budgetPatches`); 0 = no limit.
  std::uint32_t budgetPatches(const Config& config, const ContextInfo& info) const;
  /// Learns the triangles per patch from a draw's resolved counts. `counters`: the patch kinds
  /// were counted, so the size is per *subdivided* patch.
  void observe(const Stats& stats, bool counters);
  void forget() { trianglesPerPatch_ = 0; }

 private:
  double trianglesPerPatch_ = 0;  // measured; 0 = not yet, use the estimate
};

}  // namespace fdphong::shading
