#include "golden.hpp"

#include "gl_fixture.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fdphong::testing {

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
    return ::testing::AssertionSuccess();
  }
  std::ifstream recorded(goldenDir + "/RENDERER");
  std::string goldenRenderer;
  std::getline(recorded, goldenRenderer);
  if (goldenRenderer != renderer)
    std::printf("NOTE: goldens were made with GL_RENDERER \"%s\"; this is \"%s\". Comparing by the stated "
                "thresholds anyway.\n", goldenRenderer.c_str(), renderer.c_str());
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
  double fraction = double(over) / double(actual.width * actual.height);
  std::ostringstream summary;
  summary << over << " pixels (" << fraction * 100 << "%) differ by more than " << t.tolerance << ", max difference "
          << worst;
  if (fraction > t.maxFraction || worst > t.hardLimit)
    return fail(summary.str() + " (allowed: " + std::to_string(t.maxFraction * 100) + "% over " +
                std::to_string(t.tolerance) + ", none over " + std::to_string(t.hardLimit) + ")");
  return ::testing::AssertionSuccess() << summary.str();
}

}  // namespace fdphong::testing
