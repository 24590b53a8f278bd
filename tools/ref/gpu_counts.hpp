// fdphong-ref table1 --gpu: the GPU's counts per patch of both tessellation patterns, measured
// with a headless context, as extra Table 1 rows (source "gpu") beside the CPU model's counts.
#pragma once

#include <fdphong/headless.hpp>
#include <fdphong/reference/pipeline.hpp>
#include <fdphong/result.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace fdphong::reftool {

/// One patch at one uniform level: Stats::evaluationInvocations and Stats::primitivesGenerated.
struct GpuPatchCounts {
  std::uint64_t nativeInvocations = 0;
  std::uint64_t nativePrimitives = 0;
  std::uint64_t latticeInvocations = 0;
  std::uint64_t latticePrimitives = 0;
};

struct GpuCounts {
  std::string backend;  ///< "egl" / "osmesa"
  std::string renderer;  ///< GL_RENDERER
  std::string version;  ///< GL_VERSION
  bool invocationsMeasured = false;  ///< ARB_pipeline_statistics_query present
  bool exactInvocations = false;  ///< software renderer: invocation counts are exact
  int maxLevel = 0;  ///< GL_MAX_TESS_GEN_LEVEL
  std::map<int, GpuPatchCounts> levels;
};

/// Creates a headless context on `backend` and draws one front-facing triangle (H-test, culling
/// and clipping off, so it is subdivided at the uniform level) once per level and pattern.
/// Levels above GL_MAX_TESS_GEN_LEVEL are left out.
Result<GpuCounts> measureGpuCounts(HeadlessBackend backend, const std::vector<int>& levels);

/// Appends the rows "gpu_evaluation_invocations" and "gpu_primitives_generated" (conventional
/// column = native pattern, proposed column = lattice pattern, source "gpu") when `counts` has
/// the report's level.
void appendGpuRows(reference::Table1Report& report, const GpuCounts& counts);

}  // namespace fdphong::reftool
