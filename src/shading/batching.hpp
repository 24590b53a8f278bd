// How many patches one draw call takes. Two limits: the driver's (Mesa's software renderers wrap
// the evaluation stage's 16-bit indices past 65536 vertices in one run: ContextInfo::
// maxTessellatedVerticesPerRun), for the worst case of every patch at the variant's highest level;
// and a budget of generated triangles per draw, sized from what the last draw measured, because
// llvmpipe's cost per draw grows faster than what the draw generates.
#pragma once

#include <fdphong/renderer.hpp>

#include <cstdint>

namespace fdphong::shading {

/// The highest level any edge or interior of this configuration can get on this context.
int highestLevel(const Config& config, const ContextInfo& info);

/// Vertices the tessellator generates for one patch with every level at `level`.
std::uint32_t verticesPerPatch(const Config& config, int level);

/// Whether two configurations can give different levels (so a measured size is stale).
bool levelsMayDiffer(const Config& a, const Config& b);

class BatchSizer {
 public:
  /// Patches per draw call; 0 = no limit (one draw).
  std::uint32_t patchesPerBatch(const Config& config, const ContextInfo& info) const;
  /// Learns the triangles per patch from a draw's resolved counts. `counters`: the patch kinds
  /// were counted, so the size is per *subdivided* patch.
  void observe(const Stats& stats, bool counters);
  void forget() { trianglesPerPatch_ = 0; }

 private:
  double trianglesPerPatch_ = 0;  // measured; 0 = not yet, use the estimate
};

}  // namespace fdphong::shading
