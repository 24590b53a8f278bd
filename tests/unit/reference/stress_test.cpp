// The stress harness and the Fig. 3-like picture.
#include <fdphong/reference/stress.hpp>

#include <gtest/gtest.h>

namespace ref = fdphong::reference;

TEST(Stress, SmallRunIsCleanWithRecoveryAndNotWithout) {
  ref::StressOptions options;
  options.maxLevel = 12;
  options.randomCases = 3;
  options.randomPairs = 2;
  options.windowSize = 24;
  options.tileSize = 4;
  const ref::StressReport report = ref::runStress(options);
  EXPECT_TRUE(report.recoveryClean());
  EXPECT_EQ(report.cells.size(), std::size_t(4 * 2 * 12));
  const auto naive16 = report.total(ref::Arithmetic::Float16, ref::StressScheme::Naive);
  EXPECT_GT(naive16.counts.lost, 0u);
  EXPECT_GT(naive16.counts.doubleHits, 0u);
  for (ref::Arithmetic a : ref::kAllArithmetics) {
    const auto r = report.total(a, ref::StressScheme::Recovery);
    EXPECT_EQ(r.counts.lost + r.counts.doubleHits + r.counts.spill, 0u) << ref::arithmeticName(a);
    EXPECT_EQ(r.counts.inside, report.total(a, ref::StressScheme::Naive).counts.inside);
  }
  const std::string text = ref::formatStressReport(report);
  EXPECT_NE(text.find("OK"), std::string::npos);
}

TEST(Stress, CasesIncludeEveryAdversarialKind) {
  ref::StressOptions options;
  for (ref::Arithmetic a : ref::kAllArithmetics) {
    const auto cases = ref::makeStressCases(options, a);
    for (const char* kind : {"random", "pair", "sliver", "tiny", "huge", "huge-pair", "near-degenerate",
                             "lattice-on-centres", "fan", "grid"}) {
      bool found = false;
      for (const auto& c : cases) found = found || c.kind == kind;
      EXPECT_TRUE(found) << kind;
    }
  }
}

TEST(Stress, Figure3MarksLostPixels) {
  std::uint64_t lost = 0, doubles = 0;
  const fdphong::Image image = ref::renderFigure3(96, 8, ref::Arithmetic::Float16, &lost, &doubles);
  EXPECT_EQ(image.width, 2 * 96 + 8);
  EXPECT_EQ(image.height, 96);
  EXPECT_GT(lost, 0u);
  int green = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < 96; ++x) {
      const std::uint8_t* p = image.at(x, y);
      green += p[0] == 0 && p[1] == 255 && p[2] == 0;
    }
  }
  EXPECT_EQ(std::uint64_t(green), lost);
  for (int y = 0; y < image.height; ++y) {  // the recovery panel has none
    for (int x = 96 + 8; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      EXPECT_FALSE(p[0] == 0 && p[1] == 255 && p[2] == 0);
    }
  }
}
