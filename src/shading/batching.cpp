#include "shading/batching.hpp"

#include "shading/draw_path.hpp"

#include <algorithm>

namespace fdphong::shading {

int highestLevel(const Config& config, const ContextInfo& info) {
  return std::min(config.adaptive ? config.maxLevel : config.level, maxTessellationLevel(info));
}

std::uint32_t verticesPerPatch(const Config& config, int level) {
  // The native triangle domain's concentric rings (3h(h+1)+1 for L = 2h, 3(h+1)^2 for L = 2h+1),
  // or the quad domain's (L+1)^2 grid. Lower outer levels only remove vertices.
  std::uint32_t l = std::uint32_t(std::max(level, 1));
  if (config.pattern == TessellationPattern::Lattice && pathOf(config) != DrawPath::Conventional)
    return (l + 1) * (l + 1);
  std::uint32_t h = l / 2;
  return l % 2 == 0 ? 3 * h * (h + 1) + 1 : 3 * (h + 1) * (h + 1);
}

bool levelsMayDiffer(const Config& a, const Config& b) {
  return a.mode != b.mode || a.level != b.level || a.adaptive != b.adaptive || a.pattern != b.pattern ||
         a.hTest != b.hTest || a.errorTarget != b.errorTarget || a.pixelsPerEdge != b.pixelsPerEdge ||
         a.maxLevel != b.maxLevel || pathOf(a) != pathOf(b);
}

std::uint32_t BatchSizer::budgetPatches(const Config& config, const ContextInfo& info) const {
  int budget = config.batchTriangleBudget;
  if (budget == 0) budget = info.softwareRenderer ? 32768 : 0;
  if (budget <= 0) return 0;
  double level = config.level;
  double perPatch = config.pattern == TessellationPattern::Lattice ? 2 * level * level : 1.5 * level * level;
  if (trianglesPerPatch_ > 0) perPatch = std::max(trianglesPerPatch_, 1.0);
  return std::uint32_t(std::min(double(1u << 30), std::max(1.0, double(budget) / std::max(perPatch, 1.0))));
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> patchDraws(const std::vector<PatchRange>& ranges,
                                                                const Config& config, const ContextInfo& info,
                                                                std::uint32_t budgetPatches) {
  // Mesa's draw module (llvmpipe, softpipe) keeps the evaluation stage's output connectivity in
  // 16-bit indices (draw_tess.c: `uint16_t *elts`, one array for all the patches of one run of the
  // stage, each patch's vertices padded to a multiple of 4). A run whose patches generate more than
  // 65536 vertices wraps those indices: its triangles connect the wrong vertices and whole wedges
  // of the mesh vanish. The draw module cuts a draw into runs of at most 1024 indices (341
  // patches) but no smaller, so every draw stays under the limit with each patch at its range's
  // bound (the highest level, where nothing bounds it better). Which patches are culled or left
  // whole is only known on the GPU, so that cannot count here.
  const std::uint64_t limit = info.maxTessellatedVerticesPerRun;  // 0: none
  const int highest = std::max(highestLevel(config, info), 1);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> draws;
  std::uint64_t vertices = 0;  // of the last draw
  for (const PatchRange& r : ranges) {
    const std::uint64_t per = (verticesPerPatch(config, std::clamp(r.level, 1, highest)) + 3) / 4 * 4;
    // How many more patches of this range the last draw takes, after `vertices` and `patches`.
    const auto room = [&](std::uint64_t used, std::uint64_t patches) {
      std::uint64_t n = r.count;
      if (limit) n = std::min(n, (limit - std::min(limit, used)) / per);
      if (budgetPatches) n = std::min(n, budgetPatches - std::min<std::uint64_t>(budgetPatches, patches));
      return n;
    };
    for (std::uint32_t done = 0; done < r.count;) {
      const std::uint32_t at = r.first + done;
      const bool follows = !draws.empty() && draws.back().first + draws.back().second == at;
      std::uint64_t n = follows ? room(vertices, draws.back().second) : 0;
      if (n == 0) {  // a new draw; one patch at least, whatever its size
        draws.emplace_back(at, 0);
        vertices = 0;
        n = std::max<std::uint64_t>(room(0, 0), 1);
      }
      n = std::min<std::uint64_t>(n, r.count - done);
      draws.back().second += std::uint32_t(n);
      vertices += n * per;
      done += std::uint32_t(n);
    }
  }
  return draws;
}

void BatchSizer::observe(const Stats& stats, bool counters) {
  if (stats.patches == 0) return;
  // With the patch counters, triangles per *subdivided* patch: subdivided patches cluster in the
  // index buffer (a highlight, a band of slivers), so a draw may hold nothing else, and an average
  // over culled and whole patches would let such a draw grow far past the budget
  // (docs/benchmarks.md, "Batch sizes from subdivided patches").
  if (counters && stats.patchesSubdivided > 0)
    trianglesPerPatch_ =
        double(stats.primitivesGenerated - std::min<std::uint64_t>(stats.patchesWhole, stats.primitivesGenerated)) /
        double(stats.patchesSubdivided);
  else if (counters)
    trianglesPerPatch_ = 1;  // every patch culled or whole
  else
    trianglesPerPatch_ = double(stats.primitivesGenerated) / double(stats.patches);
}

}  // namespace fdphong::shading
