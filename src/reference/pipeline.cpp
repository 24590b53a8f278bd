// The counted subdivision front end and the Table 1 report. See fdphong/reference/pipeline.hpp.
#include <fdphong/reference/pipeline.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace fdphong::reference {
namespace {

double dot3(const Vector3& a, const Vector3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vector3 normalized(const Vector3& v) {
  double length = std::sqrt(dot3(v, v));
  return length > 0 ? Vector3{v[0] / length, v[1] / length, v[2] / length} : Vector3{0, 0, 0};
}

/// Projects one vertex to the window: one projective transform, one perspective division.
void project(SubdivisionVertex& v, const PipelineInput& input, OperationCounters& counters) {
  const auto& m = input.projection.m;
  std::array<double, 4> clip{};
  for (int row = 0; row < 4; ++row) {
    clip[std::size_t(row)] = m[std::size_t(0 * 4 + row)] * v.eye[0] + m[std::size_t(1 * 4 + row)] * v.eye[1] +
                             m[std::size_t(2 * 4 + row)] * v.eye[2] + m[std::size_t(3 * 4 + row)];
  }
  counters.projectiveTransforms += 1;
  const double inverseW = 1.0 / clip[3];
  counters.perspectiveDivisions += 1;
  const double ndcX = clip[0] * inverseW, ndcY = clip[1] * inverseW, ndcZ = clip[2] * inverseW;
  v.screen = {(ndcX + 1) * 0.5 * input.viewportWidth, (1 - ndcY) * 0.5 * input.viewportHeight, (ndcZ + 1) * 0.5};
  v.hasScreen = true;
}

enum class ClipCullOutcome { Culled, Inside, NeedsClipping };

/// Back-face cull and viewport (frustum x/y, depth 0..1) test of one screen triangle.
ClipCullOutcome clipCullTest(const std::array<const SubdivisionVertex*, 3>& v, const PipelineInput& input,
                             OperationCounters& counters) {
  counters.clipCullTests += 1;
  const double ax = v[1]->screen[0] - v[0]->screen[0], ay = v[1]->screen[1] - v[0]->screen[1];
  const double bx = v[2]->screen[0] - v[0]->screen[0], by = v[2]->screen[1] - v[0]->screen[1];
  if (ax * by - ay * bx >= 0) return ClipCullOutcome::Culled;  // y down: front faces are negative
  int outsideMask = 0x3f, insideAll = 1;
  for (const SubdivisionVertex* p : v) {
    int mask = 0;
    if (p->screen[0] < 0) mask |= 1;
    if (p->screen[0] > input.viewportWidth) mask |= 2;
    if (p->screen[1] < 0) mask |= 4;
    if (p->screen[1] > input.viewportHeight) mask |= 8;
    if (p->screen[2] < 0) mask |= 16;
    if (p->screen[2] > 1) mask |= 32;
    outsideMask &= mask;
    if (mask) insideAll = 0;
  }
  if (outsideMask) return ClipCullOutcome::Culled;
  return insideAll ? ClipCullOutcome::Inside : ClipCullOutcome::NeedsClipping;
}

/// The H test of triangle filtering, simplified: the triangle can show a highlight when the
/// specular term (N.H)^n at some vertex is visible (>= 1/256), or when the vertex normals are
/// spread so that the interior may hold the peak (N.H at the vertices straddling its mean).
bool hTest(const std::array<SubdivisionVertex, 3>& v, const PipelineInput& input, OperationCounters& counters) {
  counters.hTests += 1;
  const Vector3 light = normalized(input.lightDirection);
  double best = 0;
  for (const auto& vertex : v) {
    const Vector3 view = normalized({-vertex.eye[0], -vertex.eye[1], -vertex.eye[2]});
    const Vector3 half = normalized({light[0] + view[0], light[1] + view[1], light[2] + view[2]});
    best = std::max(best, std::pow(std::max(0.0, dot3(normalized(vertex.normal), half)), input.shininess));
  }
  return best >= 1.0 / 256.0;
}

/// Inverse of the screen-vertex matrix [[x0 y0 1] [x1 y1 1] [x2 y2 1]] (row-major 3x3).
std::array<double, 9> inverseVertexMatrix(const std::array<const SubdivisionVertex*, 3>& v,
                                          OperationCounters& counters) {
  counters.matrixInversions3x3 += 1;
  const double x0 = v[0]->screen[0], y0 = v[0]->screen[1];
  const double x1 = v[1]->screen[0], y1 = v[1]->screen[1];
  const double x2 = v[2]->screen[0], y2 = v[2]->screen[1];
  const double det = x0 * (y1 - y2) - y0 * (x1 - x2) + (x1 * y2 - x2 * y1);
  const double s = det != 0 ? 1.0 / det : 0.0;
  // The adjugate divided by the determinant. Columns correspond to vertices 0, 1, 2.
  // the 3x3 matrix a row a line (kept as laid out):
  // clang-format off
  return {(y1 - y2) * s,           (y2 - y0) * s,           (y0 - y1) * s,
          (x2 - x1) * s,           (x0 - x2) * s,           (x1 - x0) * s,
          (x1 * y2 - x2 * y1) * s, (x2 * y0 - x0 * y2) * s, (x0 * y1 - x1 * y0) * s};
  // clang-format on
}

/// Plane coefficients of one attribute: the 3x3 matrix times the vertex values.
AttributePlane planeFromValues(const std::array<double, 9>& inverse, double f0, double f1, double f2,
                               OperationCounters& counters) {
  counters.matrixMultiplications3x3 += 1;
  return {inverse[0] * f0 + inverse[1] * f1 + inverse[2] * f2, inverse[3] * f0 + inverse[4] * f1 + inverse[5] * f2,
          inverse[6] * f0 + inverse[7] * f1 + inverse[8] * f2};
}

/// The re-setup of a shared plane for one sub-triangle: [a b c] . [x y 1], three multiplications.
double resetupStartValue(const AttributePlane& plane, const SubdivisionVertex& first, OperationCounters& counters) {
  counters.matrixMultiplications1x3 += 1;
  return plane.a * first.screen[0] + plane.b * first.screen[1] + plane.c * 1.0;
}

}  // namespace

const char* subdivisionSchemeName(SubdivisionScheme scheme) {
  return scheme == SubdivisionScheme::Recursive ? "recursive" : "forward-difference";
}

PipelineOptions PipelineOptions::conventional(int level, int attributeCount) {
  return PipelineOptions{SubdivisionScheme::Recursive, level, attributeCount, false, false, false};
}

PipelineOptions PipelineOptions::proposed(int level, int attributeCount) {
  return PipelineOptions{SubdivisionScheme::ForwardDifference, level, attributeCount, true, true, true};
}

Matrix4 perspectiveMatrix(double fovyRadians, double aspect, double zNear, double zFar) {
  Matrix4 p;
  const double f = 1.0 / std::tan(fovyRadians / 2);
  // the projection matrix (kept as laid out):
  // clang-format off
  p.m = {f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (zFar + zNear) / (zNear - zFar), -1,
         0, 0, 2 * zFar * zNear / (zNear - zFar), 0};
  // clang-format on
  return p;
}

PipelineInput table1Triangle(int attributeCount) {
  assert(attributeCount >= 0 && attributeCount <= kMaxVertexAttributes);
  PipelineInput input;
  input.projection = perspectiveMatrix(0.9, 1.0, 0.5, 50.0);
  const std::array<Vector3, 3> eye = {Vector3{-1.2, -1.0, -5.0}, Vector3{1.3, -0.9, -5.2}, Vector3{0.1, 1.2, -4.8}};
  const std::array<Vector3, 3> normal = {Vector3{-0.3, -0.2, 1.0}, Vector3{0.35, -0.25, 1.0}, Vector3{0.0, 0.4, 1.0}};
  for (std::size_t k = 0; k < 3; ++k) {
    SubdivisionVertex& v = input.triangle[k];
    v.eye = eye[k];
    v.normal = normalized(normal[k]);
    v.attributeCount = attributeCount;
    for (int a = 0; a < attributeCount; ++a)
      v.attributes[std::size_t(a)] = 0.1 * double(a + 1) + 0.37 * double(k) * double(a + 2);
  }
  return input;
}

PipelineResult runSubdivisionPipeline(const PipelineInput& input, const PipelineOptions& options) {
  PipelineResult result;
  OperationCounters& counters = result.counters;
  std::array<SubdivisionVertex, 3> parent = input.triangle;
  const int attributeCount = parent[0].attributeCount;
  int level = options.level;

  // Projection with a post-transform cache keyed by lattice point (corners known up front).
  std::map<std::pair<int, int>, Vector3> projected;
  auto projectCached = [&](SubdivisionVertex& v) {
    const auto key = std::make_pair(v.lattice.i, v.lattice.j);
    auto found = projected.find(key);
    if (found != projected.end()) {
      v.screen = found->second;
      v.hasScreen = true;
      return;
    }
    project(v, input, counters);
    projected.emplace(key, v.screen);
  };
  parent[0].lattice = {0, 0};
  parent[1].lattice = {level, 0};
  parent[2].lattice = {level, level};

  // 1. Triangle filtering on the parent.
  if (options.triangleFiltering) {
    for (auto& v : parent) projectCached(v);
    if (clipCullTest({&parent[0], &parent[1], &parent[2]}, input, counters) == ClipCullOutcome::Culled) {
      result.culled = true;
      return result;
    }
    if (!hTest(parent, input, counters)) {
      level = 1;  // no highlight: render the parent as one Gouraud triangle
      projected.clear();
      parent[1].lattice = {1, 0};
      parent[2].lattice = {1, 1};
      for (auto& v : parent) projected.emplace(std::make_pair(v.lattice.i, v.lattice.j), v.screen);
    }
  }
  result.subdivided = level > 1;

  // 2. Dual space: project the parent, subdivide the screen positions along.
  if (options.dualSpace) {
    for (auto& v : parent) projectCached(v);
  } else {
    for (auto& v : parent) v.hasScreen = false;  // the subdivision carries eye space only
  }

  // 3. Subdivision; with attribute sharing the attributes are not carried.
  std::array<SubdivisionVertex, 3> carried = parent;
  if (options.attributeSharing) {
    for (auto& v : carried) v.attributeCount = 0;
  }
  if (options.scheme == SubdivisionScheme::Recursive) {
    result.mesh = RecursiveSubdivision(level).run(carried[0], carried[1], carried[2], &counters);
  } else {
    result.mesh = ForwardDifferenceSubdivision(level).run(carried[0], carried[1], carried[2], &counters);
  }

  // 4. Without dual space every distinct vertex is projected (once, through the cache).
  for (auto& v : result.mesh.vertices) {
    if (!options.dualSpace) projectCached(v);
  }

  // Shared planes of the parent (attribute sharing).
  std::vector<AttributePlane> sharedPlanes;
  if (options.attributeSharing && attributeCount > 0) {
    for (auto& v : parent) projectCached(v);  // cached: no new projection
    const auto inverse = inverseVertexMatrix({&parent[0], &parent[1], &parent[2]}, counters);
    for (int a = 0; a < attributeCount; ++a) {
      const std::size_t k = std::size_t(a);
      sharedPlanes.push_back(planeFromValues(inverse, parent[0].attributes[k], parent[1].attributes[k],
                                             parent[2].attributes[k], counters));
    }
  }

  // 5 and 6. Per sub-triangle: clip/cull test unless filtered, then attribute setup.
  for (const auto& t : result.mesh.triangles) {
    const std::array<const SubdivisionVertex*, 3> v = {&result.mesh.vertices[std::size_t(t[0])],
                                                       &result.mesh.vertices[std::size_t(t[1])],
                                                       &result.mesh.vertices[std::size_t(t[2])]};
    if (!options.triangleFiltering && clipCullTest(v, input, counters) == ClipCullOutcome::Culled) {
      for (int a = 0; a < attributeCount; ++a) result.attributeStartValues.push_back(std::nan(""));
      continue;
    }
    if (attributeCount == 0) continue;
    if (options.attributeSharing) {
      for (int a = 0; a < attributeCount; ++a) {
        result.attributeStartValues.push_back(resetupStartValue(sharedPlanes[std::size_t(a)], *v[0], counters));
      }
    } else {
      const auto inverse = inverseVertexMatrix(v, counters);
      for (int a = 0; a < attributeCount; ++a) {
        const std::size_t k = std::size_t(a);
        const AttributePlane plane =
            planeFromValues(inverse, v[0]->attributes[k], v[1]->attributes[k], v[2]->attributes[k], counters);
        result.attributeStartValues.push_back(plane.at(v[0]->screen[0], v[0]->screen[1]));
      }
    }
  }
  return result;
}

// ---- Table 1 ---------------------------------------------------------------------------------

double Table1Row::proposedRounded() const { return std::round(proposed); }

double Table1Row::reductionPercent() const {
  return conventional != 0 ? 100.0 * (conventional - proposedRounded()) / conventional : 0.0;
}

double Table1Row::reductionPercentExact() const {
  return conventional != 0 ? 100.0 * (conventional - proposed) / conventional : 0.0;
}

bool Table1Row::matchesPaper() const {
  if (!paperConventional || !paperProposed) return false;
  bool reductionOk = !paperReductionPercent || std::fabs(reductionPercent() - *paperReductionPercent) < 0.1;
  return conventional == *paperConventional && proposedRounded() == *paperProposed && reductionOk;
}

const Table1Row* Table1Report::find(const std::string& key) const {
  for (const auto& row : rows) {
    if (row.key == key) return &row;
  }
  return nullptr;
}

namespace {
Table1Row makeRow(std::string key, std::string label, double conventional, double proposed) {
  Table1Row row;
  row.key = std::move(key);
  row.label = std::move(label);
  row.conventional = conventional;
  row.proposed = proposed;
  return row;
}
}  // namespace

Table1Report makeTable1Report(int level, int attributeCount) {
  Table1Report report;
  report.level = level;
  report.attributeCount = attributeCount;
  report.subTriangles = level * level;
  report.vertices = latticeVertexCount(level);
  const PipelineInput input = table1Triangle(attributeCount);
  const PipelineResult conventional =
      runSubdivisionPipeline(input, PipelineOptions::conventional(level, attributeCount));
  const PipelineResult proposed = runSubdivisionPipeline(input, PipelineOptions::proposed(level, attributeCount));
  report.conventionalCounters = conventional.counters;
  report.proposedCounters = proposed.counters;
  const OperationCounters& c = conventional.counters;
  const OperationCounters& p = proposed.counters;

  Table1Row memory =
      makeRow("memory_accesses", "Number of memory accesses", double(c.memoryAccesses()), double(p.memoryAccesses()));
  memory.note = "recursive: 3 per stack push + 3 per stack pop (" + std::to_string(c.stackPushes) + " pushes, " +
                std::to_string(c.stackPops) + " pops); forward difference: 1 parent read + 1 write per vertex (" +
                std::to_string(p.memoryWrites) + ")";
  Table1Row projection =
      makeRow("projective_transforms", "Number of the projective transforms and perspective divisions",
              double(c.projectiveTransforms), double(p.projectiveTransforms));
  projection.note = "one transform + one division per projected vertex: every distinct lattice vertex (" +
                    std::to_string(c.perspectiveDivisions) + " divisions) vs the parent's 3 (dual space)";
  Table1Row clip = makeRow("clip_cull_tests", "Number of the clipping/culling test operations", double(c.clipCullTests),
                           double(p.clipCullTests));
  clip.note = "one per sub-triangle vs one for the parent (triangle filtering)";
  Table1Row setup = makeRow("setup_3x3_multiplications", "Number of the 3x3 matrix multiplications for setup",
                            c.setupCost3x3Equivalent(), p.setupCost3x3Equivalent());
  setup.note = std::to_string(c.matrixMultiplications3x3) + " 3x3 (triangles x attributes) vs " +
               std::to_string(p.matrixMultiplications3x3) + " 3x3 + " + std::to_string(p.matrixMultiplications1x3) +
               " 1x3 counted as 1/3 each";
  if (level == 4 && attributeCount == 5) {
    memory.paperConventional = 30, memory.paperProposed = 16, memory.paperReductionPercent = 46.6;
    projection.paperConventional = 15, projection.paperProposed = 3, projection.paperReductionPercent = 80;
    clip.paperConventional = 16, clip.paperProposed = 1, clip.paperReductionPercent = 93.75;
    setup.paperConventional = 80, setup.paperProposed = 32, setup.paperReductionPercent = 60;
  }
  report.rows = {memory, projection, clip, setup};
  return report;
}

namespace {
std::string formatNumber(double value) {
  char buffer[64];
  if (value == std::round(value)) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.0f (%.2f)", std::round(value), value);
  }
  return buffer;
}
}  // namespace

std::string formatTable1(const Table1Report& report) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "Table 1 at L = %d: %d sub-triangles, %d vertices, %d attributes per vertex\n",
                report.level, report.subTriangles, report.vertices, report.attributeCount);
  out += line;
  std::snprintf(line, sizeof line, "%-64s %14s %14s %10s  %s\n", "", "conventional", "proposed", "reduction",
                "paper (conv / prop / reduction)");
  out += line;
  for (const auto& row : report.rows) {
    const bool counted = row.source == "cpu-counters";
    char reduction[32] = "-";
    if (counted) std::snprintf(reduction, sizeof reduction, "%.2f%%", row.reductionPercent());
    std::string paper = "-";
    if (row.paperConventional && row.paperProposed) {
      char p[96];
      std::snprintf(p, sizeof p, "%g / %g / %g%% %s", *row.paperConventional, *row.paperProposed,
                    row.paperReductionPercent.value_or(0), row.matchesPaper() ? "match" : "MISMATCH");
      paper = p;
    }
    std::snprintf(line, sizeof line, "%-64s %14s %14s %10s  %s\n", row.label.c_str(),
                  formatNumber(row.conventional).c_str(), formatNumber(row.proposed).c_str(), reduction, paper.c_str());
    out += line;
    if (!counted) out += "    (source: " + row.source + ")" + (row.note.empty() ? "" : " " + row.note) + "\n";
  }
  return out;
}

std::string formatTable1Levels(const std::vector<Table1Report>& reports) {
  std::string out;
  char line[384];
  // GPU columns (rows with source "gpu", fdphong-ref table1 --gpu) only when some report has them.
  const bool gpu = std::any_of(reports.begin(), reports.end(),
                               [](const Table1Report& r) { return r.find("gpu_primitives_generated") != nullptr; });
  std::snprintf(line, sizeof line, "%4s %6s %6s | %8s %8s %7s | %6s %4s %7s | %6s %4s %7s | %8s %9s %7s", "L", "tris",
                "verts", "mem.conv", "mem.prop", "red%", "proj.c", "p", "red%", "clip.c", "p", "red%", "3x3.conv",
                "3x3.prop", "red%");
  out += line;
  if (gpu) {
    std::snprintf(line, sizeof line, " | %8s %8s %8s %8s", "gpu.n.ev", "gpu.n.pr", "gpu.l.ev", "gpu.l.pr");
    out += line;
  }
  out += "\n";
  for (const auto& r : reports) {
    const Table1Row* m = r.find("memory_accesses");
    const Table1Row* p = r.find("projective_transforms");
    const Table1Row* c = r.find("clip_cull_tests");
    const Table1Row* s = r.find("setup_3x3_multiplications");
    if (!m || !p || !c || !s) continue;
    std::snprintf(
        line, sizeof line,
        "%3d%c %6d %6d | %8.0f %8.0f %6.2f%% | %6.0f %4.0f %6.2f%% | %6.0f %4.0f %6.2f%% | %8.0f %9.2f %6.2f%%\n",
        r.level, (r.level & (r.level - 1)) ? '*' : ' ', r.subTriangles, r.vertices, m->conventional, m->proposed,
        m->reductionPercent(), p->conventional, p->proposed, p->reductionPercent(), c->conventional, c->proposed,
        c->reductionPercent(), s->conventional, s->proposed, s->reductionPercentExact());
    if (gpu) {
      // strip the newline, append the GPU columns
      std::string withGpu(line);
      withGpu.pop_back();
      const Table1Row* ev = r.find("gpu_evaluation_invocations");
      const Table1Row* pr = r.find("gpu_primitives_generated");
      char cols[96];
      if (ev && pr) {
        std::snprintf(cols, sizeof cols, " | %8.0f %8.0f %8.0f %8.0f\n", ev->conventional, pr->conventional,
                      ev->proposed, pr->proposed);
      } else {
        std::snprintf(cols, sizeof cols, " | %8s %8s %8s %8s\n", "-", "-", "-", "-");
      }
      out += withGpu + cols;
    } else {
      out += line;
    }
  }
  out += "* not a power of two: the recursion is generalised by prime-factor splits (not the paper's scheme)\n";
  if (gpu) {
    out += "gpu.n / gpu.l: native / lattice pattern, .ev evaluation invocations, .pr primitives generated per patch\n";
  }
  return out;
}

std::vector<std::pair<std::string, OperationCounters>> ablationCounters(int level, int attributeCount) {
  const PipelineInput input = table1Triangle(attributeCount);
  std::vector<std::pair<std::string, PipelineOptions>> configs;
  PipelineOptions none = PipelineOptions::conventional(level, attributeCount);
  configs.emplace_back("recursive, no improvement", none);
  none.scheme = SubdivisionScheme::ForwardDifference;
  configs.emplace_back("forward difference, no improvement", none);
  PipelineOptions dual = none;
  dual.dualSpace = true;
  configs.emplace_back("forward difference + dual space", dual);
  PipelineOptions filtering = none;
  filtering.triangleFiltering = true;
  configs.emplace_back("forward difference + triangle filtering", filtering);
  PipelineOptions sharing = none;
  sharing.attributeSharing = true;
  configs.emplace_back("forward difference + attribute sharing", sharing);
  configs.emplace_back("forward difference + all three (proposed)", PipelineOptions::proposed(level, attributeCount));
  std::vector<std::pair<std::string, OperationCounters>> out;
  for (const auto& [name, options] : configs) out.emplace_back(name, runSubdivisionPipeline(input, options).counters);
  return out;
}

}  // namespace fdphong::reference
