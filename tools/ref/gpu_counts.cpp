// fdphong-ref table1 --gpu: see gpu_counts.hpp.
#include "gpu_counts.hpp"

#include <fdphong/fdphong.hpp>

#include <utility>

namespace fdphong::reftool {

namespace {

// Looks at the triangle of measureGpuCounts from 4 units away, a 16x16 viewport.
Camera patchCamera() {
  Camera camera;
  camera.view = translation({0, 0, -4});
  camera.projection = perspective(40.0f * 3.14159265358979f / 180.0f, 1.0f, 0.05f, 100.0f);
  camera.viewportWidth = camera.viewportHeight = 16;
  return camera;
}

// One draw of the patch per pattern at `level`; `measured` stays true while invocations are counted.
Status measureLevel(Renderer& renderer, const Mesh& mesh, OffscreenTarget& target, Config config, int level,
                    GpuPatchCounts& counts, bool& measured) {
  for (TessellationPattern pattern : {TessellationPattern::Native, TessellationPattern::Lattice}) {
    config.level = level;
    config.pattern = pattern;
    if (Status s = renderer.setConfig(config); !s) return s;
    target.bind();
    if (Status s = renderer.draw(mesh); !s) return s;
    const Stats& stats = renderer.stats();
    if (stats.patchesSubdivided + stats.patchesWhole != 1) {
      return Error{"level " + std::to_string(level) + ": the patch was culled"};
    }
    measured = measured && stats.invocationsMeasured;
    if (pattern == TessellationPattern::Native) {
      counts.nativeInvocations = stats.evaluationInvocations;
      counts.nativePrimitives = stats.primitivesGenerated;
    } else {
      counts.latticeInvocations = stats.evaluationInvocations;
      counts.latticePrimitives = stats.primitivesGenerated;
    }
  }
  return Status::success();
}

// A Table 1 row of GPU counts: the native pattern in the conventional column, the lattice in the proposed.
reference::Table1Row gpuRow(std::string key, std::string label, std::uint64_t native, std::uint64_t lattice,
                            std::string note) {
  reference::Table1Row row;
  row.key = std::move(key);
  row.label = std::move(label);
  row.conventional = double(native);
  row.proposed = double(lattice);
  row.source = "gpu";
  row.note = std::move(note);
  return row;
}

}  // namespace

Result<GpuCounts> measureGpuCounts(HeadlessBackend backend, const std::vector<int>& levels) {
  Result<HeadlessContext> headless = HeadlessContext::create(backend);
  if (!headless) return Error{headless.error()};
  Result<Context> context = Context::create(headless->getProcAddress());
  if (!context) return Error{context.error()};
  GpuCounts out;
  out.backend = backendName(backend);
  out.renderer = context->info().renderer;
  out.version = context->info().version;
  out.exactInvocations = context->info().softwareRenderer;
  out.maxLevel = context->info().maxTessGenLevel;

  MeshData data;  // eye space z = -4 with the camera below: in front, inside the frustum, front-facing
  data.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  data.normals = {{-0.3f, -0.3f, 1}, {0.3f, -0.3f, 1}, {0, 0.4f, 1}};
  data.texCoords = {{0, 0}, {1, 0}, {0.5f, 1}};
  data.indices = {0, 1, 2};
  Result<Mesh> mesh = Mesh::create(*context, data);
  if (!mesh) return Error{mesh.error()};
  Result<OffscreenTarget> target = OffscreenTarget::create(*context, 16, 16);
  if (!target) return Error{target.error()};
  Config config;
  config.mode = ShadingMode::Subdivision;
  config.hTest = false;  // the patch is subdivided at the uniform level whatever it looks like
  config.cullBackFaces = false;
  config.clip = false;
  config.collectStats = true;
  Result<Renderer> renderer = Renderer::create(*context, config);
  if (!renderer) return Error{renderer.error()};
  renderer->setCamera(patchCamera());
  if (Status s = renderer->setLights({Light{}}); !s) return Error{s.error()};

  bool measured = true;
  for (int level : levels) {
    if (level < 1 || level > out.maxLevel) continue;
    GpuPatchCounts counts;
    if (Status s = measureLevel(*renderer, *mesh, *target, config, level, counts, measured); !s)
      return Error{s.error()};
    out.levels[level] = counts;
  }
  out.invocationsMeasured = measured;
  return out;
}

void appendGpuRows(reference::Table1Report& report, const GpuCounts& counts) {
  auto it = counts.levels.find(report.level);
  if (it == counts.levels.end()) return;
  const GpuPatchCounts& c = it->second;
  const std::string columns = "columns: native pattern / lattice pattern; " + counts.backend + ", " + counts.renderer;
  const std::string invocationsNote =
      columns + "; GL_TESS_EVALUATION_SHADER_INVOCATIONS" +
      (counts.invocationsMeasured ? (counts.exactInvocations ? "" : " (an upper bound off llvmpipe)")
                                  : " not available: 0") +
      "; the CPU lattice has " + std::to_string(report.vertices) + " vertices, the quad domain (L+1)^2 before folding";
  const std::string primitivesNote = columns + "; GL_PRIMITIVES_GENERATED; the CPU lattice has " +
                                     std::to_string(report.subTriangles) +
                                     " sub-triangles, the folded quad domain 2 L^2 of which L^2 are degenerate";
  report.rows.push_back(gpuRow("gpu_evaluation_invocations", "GPU evaluation invocations per patch (native / lattice)",
                               c.nativeInvocations, c.latticeInvocations, invocationsNote));
  report.rows.push_back(gpuRow("gpu_primitives_generated", "GPU primitives generated per patch (native / lattice)",
                               c.nativePrimitives, c.latticePrimitives, primitivesNote));
}

}  // namespace fdphong::reftool
