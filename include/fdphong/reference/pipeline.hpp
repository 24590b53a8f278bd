// fdphong/reference/pipeline.hpp: the subdivision shading front end whose operations Table 1
// counts, with the paper's three improvements (§III) switchable, and the Table 1 report.
//
// runSubdivisionPipeline() takes one eye-space triangle through
//   1. triangle filtering (§III-B), when on: one clip/cull test and one H test on the parent; a
//      culled parent stops here, a parent failing the H test is not subdivided (level 1);
//   2. dual-space subdivision (§III-A), when on: the 3 parent vertices are projected (3
//      projective transforms + 3 perspective divisions) and the screen positions are subdivided
//      beside the eye-space ones;
//   3. subdivision by the chosen scheme (RecursiveSubdivision or ForwardDifferenceSubdivision),
//      carrying the vertex attributes unless attribute sharing is on;
//   4. without dual space: projection of every distinct generated vertex (a post-transform cache
//      by lattice point, so a midpoint the recursion generates twice is projected once);
//   5. without triangle filtering: one clip/cull test per sub-triangle;
//   6. attribute setup (§III-C). Without sharing, per sub-triangle: one 3x3 inversion of its
//      screen-vertex matrix and, per attribute, one 3x3 multiplication (plane coefficients
//      M^-1 f). With sharing: the parent's planes once (1 inversion, one 3x3 multiplication per
//      attribute), then per sub-triangle and attribute one 1x3 multiplication: the shared plane
//      evaluated at the sub-triangle's first vertex (the re-setup a tiled traverser needs).
// Every count comes from OperationCounters incremented in that code. docs/paper-model.md maps
// each Table 1 number onto these counters.
#pragma once

#include <fdphong/reference/counters.hpp>
#include <fdphong/reference/subdivision.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace fdphong::reference {

enum class SubdivisionScheme { Recursive, ForwardDifference };

const char* subdivisionSchemeName(SubdivisionScheme scheme);

struct PipelineOptions {
  SubdivisionScheme scheme = SubdivisionScheme::ForwardDifference;
  int level = 4;  ///< L: L*L sub-triangles
  int attributeCount = 5;  ///< scalar attributes set up per vertex (Table 1 uses 5)
  bool dualSpace = true;  ///< §III-A
  bool triangleFiltering = true;  ///< §III-B (pre-culling / pre-clipping / H test)
  bool attributeSharing = true;  ///< §III-C

  /// The paper's "conventional subdivision algorithm": recursive, no improvements.
  static PipelineOptions conventional(int level, int attributeCount);
  /// The paper's "proposed subdivision algorithm": forward difference, all three improvements.
  static PipelineOptions proposed(int level, int attributeCount);
};

/// A column-major 4x4 matrix in double (m[column * 4 + row]), used for the projection.
struct Matrix4 {
  std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

/// gluPerspective-style projection to GL clip space.
Matrix4 perspectiveMatrix(double fovyRadians, double aspect, double zNear, double zFar);

struct PipelineInput {
  std::array<SubdivisionVertex, 3> triangle;  ///< eye space; attributes in attributes[0..n)
  Matrix4 projection;
  int viewportWidth = 512;
  int viewportHeight = 512;
  Vector3 lightDirection{0, 0, 1};  ///< towards the light, eye space (H test, directional light)
  double shininess = 32;  ///< specular exponent (H test threshold)
};

/// The standard triangle for Table 1: front-facing, inside the frustum, with a highlight so it
/// passes the H test; `attributeCount` attributes with distinct linear values.
PipelineInput table1Triangle(int attributeCount);

/// Plane equation f(x, y) = a x + b y + c of one attribute over one (sub-)triangle, in pixels.
struct AttributePlane {
  double a = 0, b = 0, c = 0;
  double at(double x, double y) const { return a * x + b * y + c; }
};

struct PipelineResult {
  OperationCounters counters;
  bool culled = false;  ///< the parent failed the clip/cull test (filtering on)
  bool subdivided = false;  ///< false when culled or when the H test failed
  SubdivisionResult mesh;  ///< the sub-triangles (screen positions filled in)
  /// For each sub-triangle and attribute: the start value at its first vertex that rasterizer
  /// setup produced (from its own plane, or the shared plane re-set-up). Row-major [tri][attr].
  std::vector<double> attributeStartValues;
};

PipelineResult runSubdivisionPipeline(const PipelineInput& input, const PipelineOptions& options);

// ---- Table 1 --------------------------------------------------------------------------------

/// One row of the comparison. Rows come from the CPU counters; the report takes extra rows
/// (for example GPU measurements) through Table1Report::rows.push_back with their own `source`.
struct Table1Row {
  std::string key;  ///< stable machine name, e.g. "memory_accesses"
  std::string label;  ///< the paper's row title
  double conventional = 0;
  double proposed = 0;  ///< exact value (the setup row is fractional: 31.67)
  std::string source = "cpu-counters";  ///< where the numbers come from
  std::string note;  ///< how they arise (counter names), for the report
  std::optional<double> paperConventional;  ///< Table 1's printed value, where it has one
  std::optional<double> paperProposed;
  std::optional<double> paperReductionPercent;

  /// The proposed value as Table 1 prints it: rounded to the nearest integer ("80*(1/3)+5 ≅ 32").
  double proposedRounded() const;
  /// 100 * (conventional - proposedRounded) / conventional; 0 when conventional is 0.
  double reductionPercent() const;
  /// Same from the unrounded proposed value.
  double reductionPercentExact() const;
  /// True when the row has paper values and the counted (rounded) values equal them.
  bool matchesPaper() const;
};

struct Table1Report {
  int level = 4;
  int attributeCount = 5;
  int subTriangles = 16;
  int vertices = 15;
  OperationCounters conventionalCounters;
  OperationCounters proposedCounters;
  std::vector<Table1Row> rows;

  const Table1Row* find(const std::string& key) const;
};

/// Runs the conventional and the proposed pipeline on table1Triangle() and fills the four
/// Table 1 rows from their counters. For level 4 and 5 attributes the paper's values are
/// attached (paperConventional etc.).
Table1Report makeTable1Report(int level, int attributeCount);

/// Human-readable table, one line per row, paper values beside counted ones where present.
std::string formatTable1(const Table1Report& report);

/// One line per level (2..64 in the tool): L, triangles, vertices and the four rows' values.
std::string formatTable1Levels(const std::vector<Table1Report>& reports);

/// The ablation at one level: the proposed pipeline with each improvement alone, as Table 1
/// style rows (key, conventional = all off with forward difference, proposed = that one on).
std::vector<std::pair<std::string, OperationCounters>> ablationCounters(int level, int attributeCount);

}  // namespace fdphong::reference
