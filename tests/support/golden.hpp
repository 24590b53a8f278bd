// Golden-image comparison. On the renderer recorded in tests/golden/RENDERER (the llvmpipe build
// that made the goldens, which renders them bit for bit) the comparison is exact: one changed
// channel of one pixel fails. On any other renderer (after piglit and Filament) an image passes
// when no more than `maxFraction` of its pixels differ from the golden by more than `tolerance`
// in any channel, and none by more than `hardLimit`. Thresholds are stated and justified where
// each test calls this (docs/testing.md lists them).
//
// FDPHONG_UPDATE_GOLDENS=1 writes the actual image into tests/golden/ (the one reviewed path to
// new goldens), with the GL_RENDERER string in tests/golden/RENDERER, and then FAILS: a run that
// rewrote the goldens has compared nothing and must never be green.
#pragma once

#include <fdphong/image.hpp>

#include <gtest/gtest.h>

#include <string>

namespace fdphong::testing {

struct GoldenTolerance {
  int tolerance = 3;  ///< per-channel difference a pixel may have and still match
  double maxFraction = 0.001;  ///< fraction of pixels allowed beyond `tolerance`
  int hardLimit = 24;  ///< no pixel may differ by more than this, on any renderer
};

/// Compares with tests/golden/<name>.png; on failure writes <name>.actual.png and <name>.diff.png
/// into outputDirectory() and says where. Returns a gtest assertion result.
::testing::AssertionResult matchesGolden(const std::string& name, const Image& actual, GoldenTolerance tolerance = {});

}  // namespace fdphong::testing
