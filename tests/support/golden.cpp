#include "golden.hpp"

#include "gl_fixture.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fdphong::testing {
namespace {

// Largest channel difference over pixels whose 3x3 neighbourhood in the golden has one coverage
// (alpha) throughout: the pixels no coverage flip at a silhouette can reach.
int interiorMaxDifference(const Image& golden, const Image& actual) {
  int worst = 0;
  for (int y = 1; y + 1 < golden.height; ++y)
    for (int x = 1; x + 1 < golden.width; ++x) {
      bool uniform = true;
      for (int dy = -1; dy <= 1 && uniform; ++dy)
        for (int dx = -1; dx <= 1 && uniform; ++dx) uniform = golden.at(x + dx, y + dy)[3] == golden.at(x, y)[3];
      if (!uniform) continue;
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(golden.at(x, y)[c]) - int(actual.at(x, y)[c])));
    }
  return worst;
}

}  // namespace

::testing::AssertionResult matchesGolden(const std::string& name, const Image& actual, GoldenTolerance t) {
  const std::string goldenDir = sourceDirectory() + "/tests/golden";
  const std::string goldenPath = goldenDir + "/" + name + ".png";
  const std::string renderer = context().info().renderer;
  const char* update = std::getenv("FDPHONG_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    Status written = writePng(goldenPath, actual, true);
    if (!written) return ::testing::AssertionFailure() << written.error();
    std::ofstream(goldenDir + "/RENDERER") << renderer << "\n";
    std::printf("golden updated: %s\n", goldenPath.c_str());
    return ::testing::AssertionFailure()
           << "FDPHONG_UPDATE_GOLDENS=1 rewrote " << goldenPath
           << " instead of comparing: review the images (git diff), then rerun without it";
  }
  std::ifstream recorded(goldenDir + "/RENDERER");
  std::string goldenRenderer;
  std::getline(recorded, goldenRenderer);
  const bool exact = goldenRenderer == renderer;
  if (!exact) {
    std::printf(
        "NOTE: goldens were made with GL_RENDERER \"%s\"; this is \"%s\". Comparing by the stated "
        "thresholds (%d/255, %.2f%% of pixels, none over %d) instead of exactly.\n",
        goldenRenderer.c_str(), renderer.c_str(), t.tolerance, t.maxFraction * 100, t.hardLimit);
  } else {
    t = GoldenTolerance{0, 0.0, 0};  // the recorded renderer renders the goldens bit for bit
  }
  Result<Image> golden = readPng(goldenPath);
  if (!golden)
    return ::testing::AssertionFailure() << "no golden " << goldenPath << " (" << golden.error()
                                         << "); make it with FDPHONG_UPDATE_GOLDENS=1 after review";
  const std::string out = outputDirectory();
  auto fail = [&](const std::string& why) {
    (void)writePng(out + "/" + name + ".actual.png", actual, true);
    if (golden->width == actual.width && golden->height == actual.height)
      (void)writePng(out + "/" + name + ".diff.png", differenceImage(*golden, actual));
    return ::testing::AssertionFailure() << name << ": " << why << "; actual and diff images written to " << out << "/"
                                         << name << ".{actual,diff}.png";
  };
  if (golden->width != actual.width || golden->height != actual.height)
    return fail("size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " differs from golden " +
                std::to_string(golden->width) + "x" + std::to_string(golden->height));
  long over = pixelsOverTolerance(*golden, actual, t.tolerance);
  int worst = maxChannelDifference(*golden, actual);
  int worstInterior = interiorMaxDifference(*golden, actual);
  double fraction = double(over) / double(actual.width * actual.height);
  std::ostringstream summary;
  summary << over << " pixels (" << fraction * 100 << "%) differ by more than " << t.tolerance << ", max difference "
          << worst << " (" << worstInterior << " away from silhouettes)";
  // The hard limit holds away from silhouettes: there another renderer may flip a pixel's coverage
  // (object against background: any difference), which only the failing-pixel budget bounds.
  if (fraction > t.maxFraction || worstInterior > t.hardLimit || (t.hardLimit == 0 && worst > 0))
    return fail(summary.str() + " (allowed: " + std::to_string(t.maxFraction * 100) + "% over " +
                std::to_string(t.tolerance) + ", none over " + std::to_string(t.hardLimit) + " away from silhouettes)");
  return ::testing::AssertionSuccess() << summary.str();
}

}  // namespace fdphong::testing
