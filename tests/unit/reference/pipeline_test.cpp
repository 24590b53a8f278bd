// The counted pipeline and Table 1.
#include <fdphong/reference/pipeline.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace ref = fdphong::reference;

TEST(Table1, PaperCaseFromCounters) {
  const ref::Table1Report r = ref::makeTable1Report(4, 5);
  ASSERT_EQ(r.rows.size(), 4u);
  EXPECT_EQ(r.subTriangles, 16);
  EXPECT_EQ(r.vertices, 15);
  const ref::OperationCounters& c = r.conventionalCounters;
  const ref::OperationCounters& p = r.proposedCounters;
  EXPECT_EQ(c.memoryAccesses(), 30u);
  EXPECT_EQ(p.memoryAccesses(), 16u);
  EXPECT_EQ(c.projectiveTransforms, 15u);
  EXPECT_EQ(c.perspectiveDivisions, 15u);
  EXPECT_EQ(p.projectiveTransforms, 3u);
  EXPECT_EQ(p.perspectiveDivisions, 3u);
  EXPECT_EQ(c.clipCullTests, 16u);
  EXPECT_EQ(p.clipCullTests, 1u);
  EXPECT_EQ(c.matrixMultiplications3x3, 80u);
  EXPECT_EQ(c.matrixMultiplications1x3, 0u);
  EXPECT_EQ(p.matrixMultiplications3x3, 5u);
  EXPECT_EQ(p.matrixMultiplications1x3, 80u);
  EXPECT_NEAR(p.setupCost3x3Equivalent(), 80.0 / 3 + 5, 1e-12);
  for (const auto& row : r.rows) EXPECT_TRUE(row.matchesPaper()) << row.key;
  EXPECT_NEAR(r.find("memory_accesses")->reductionPercent(), 46.666666, 1e-4);  // the paper prints 46.6
  EXPECT_DOUBLE_EQ(r.find("projective_transforms")->reductionPercent(), 80.0);
  EXPECT_DOUBLE_EQ(r.find("clip_cull_tests")->reductionPercent(), 93.75);
  EXPECT_DOUBLE_EQ(r.find("setup_3x3_multiplications")->reductionPercent(), 60.0);
  EXPECT_DOUBLE_EQ(r.find("setup_3x3_multiplications")->proposedRounded(), 32.0);
}

TEST(Table1, EveryLevelFollowsTheModel) {
  for (int level = 2; level <= 64; ++level) {
    const ref::Table1Report r = ref::makeTable1Report(level, 5);
    const double vertices = (level + 1) * (level + 2) / 2.0, triangles = double(level) * level;
    EXPECT_EQ(r.find("memory_accesses")->proposed, vertices + 1) << level;
    EXPECT_EQ(r.find("projective_transforms")->conventional, vertices) << level;
    EXPECT_EQ(r.find("projective_transforms")->proposed, 3) << level;
    EXPECT_EQ(r.find("clip_cull_tests")->conventional, triangles) << level;
    EXPECT_EQ(r.find("clip_cull_tests")->proposed, 1) << level;
    EXPECT_EQ(r.find("setup_3x3_multiplications")->conventional, 5 * triangles) << level;
    EXPECT_NEAR(r.find("setup_3x3_multiplications")->proposed, 5 + 5 * triangles / 3, 1e-9) << level;
    EXPECT_FALSE(r.find("memory_accesses")->paperConventional.has_value() && level != 4);
  }
}

TEST(Table1, ReportTakesExtraRows) {
  ref::Table1Report r = ref::makeTable1Report(4, 5);
  ref::Table1Row gpu;
  gpu.key = "gpu_evaluation_invocations";
  gpu.label = "GPU evaluation-shader invocations per patch";
  gpu.conventional = 15;
  gpu.proposed = 15;
  gpu.source = "gpu";
  r.rows.push_back(gpu);
  const std::string text = ref::formatTable1(r);
  EXPECT_NE(text.find("GPU evaluation-shader invocations per patch"), std::string::npos);
  EXPECT_NE(text.find("(source: gpu)"), std::string::npos);
  EXPECT_NE(text.find("32 (31.67)"), std::string::npos);
  ASSERT_NE(r.find("gpu_evaluation_invocations"), nullptr);
  EXPECT_FALSE(r.find("gpu_evaluation_invocations")->matchesPaper());
}

TEST(Pipeline, AttributeSharingGivesTheSameStartValues) {
  const ref::PipelineInput input = ref::table1Triangle(5);
  for (int level : {2, 4, 7}) {
    ref::PipelineOptions own = ref::PipelineOptions::proposed(level, 5);
    own.attributeSharing = false;
    const auto a = ref::runSubdivisionPipeline(input, own);
    const auto b = ref::runSubdivisionPipeline(input, ref::PipelineOptions::proposed(level, 5));
    ASSERT_EQ(a.attributeStartValues.size(), std::size_t(level * level * 5));
    ASSERT_EQ(a.attributeStartValues.size(), b.attributeStartValues.size());
    for (std::size_t k = 0; k < a.attributeStartValues.size(); ++k) {
      EXPECT_NEAR(a.attributeStartValues[k], b.attributeStartValues[k], 1e-9);
    }
  }
}

TEST(Pipeline, DualSpaceScreenPositionsAreInterpolatedNotProjected) {
  // Dual space subdivides the projected parent: exact at the corners, linear (not perspective
  // correct) inside, so it differs from projecting the eye-space lattice point.
  const ref::PipelineInput input = ref::table1Triangle(0);
  const auto dual = ref::runSubdivisionPipeline(input, ref::PipelineOptions::proposed(4, 0));
  ref::PipelineOptions single = ref::PipelineOptions::proposed(4, 0);
  single.dualSpace = false;
  const auto projected = ref::runSubdivisionPipeline(input, single);
  EXPECT_EQ(projected.counters.projectiveTransforms, 15u);
  EXPECT_NEAR(dual.mesh.vertices[0].screen[0], projected.mesh.vertices[0].screen[0], 1e-9);
  const auto& a = dual.mesh.vertices[4].screen;  // P(2, 1), an interior point
  const auto& b = projected.mesh.vertices[4].screen;
  EXPECT_GT(std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]), 1e-6);
  EXPECT_LT(std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]), 5.0);
}

TEST(Pipeline, FilteringCullsABackFacingParentWithOneTest) {
  ref::PipelineInput input = ref::table1Triangle(5);
  std::swap(input.triangle[1], input.triangle[2]);
  const auto r = ref::runSubdivisionPipeline(input, ref::PipelineOptions::proposed(8, 5));
  EXPECT_TRUE(r.culled);
  EXPECT_EQ(r.counters.clipCullTests, 1u);
  EXPECT_EQ(r.counters.memoryAccesses(), 0u);
  const auto conventional = ref::runSubdivisionPipeline(input, ref::PipelineOptions::conventional(8, 5));
  EXPECT_EQ(conventional.counters.clipCullTests, 64u);  // every sub-triangle tested, all culled
  EXPECT_EQ(conventional.counters.matrixMultiplications3x3, 0u);
}

TEST(Pipeline, HTestFailureSkipsSubdivision) {
  ref::PipelineInput input = ref::table1Triangle(5);
  input.lightDirection = {0, 1, -1};  // light from behind-above: no highlight on the triangle
  const auto r = ref::runSubdivisionPipeline(input, ref::PipelineOptions::proposed(8, 5));
  EXPECT_FALSE(r.culled);
  EXPECT_FALSE(r.subdivided);
  EXPECT_EQ(r.counters.hTests, 1u);
  EXPECT_EQ(r.mesh.triangles.size(), 1u);
}
