// fdphong/metrics.hpp: image error metrics, target fdphong::image (no GL).
//
// Coverage convention: fdphong renders clear the background to alpha 0 and every shaded fragment
// writes alpha 1, so "covered" means alpha > 0. Whole-image PSNR is dominated by background; all
// error metrics here are over the pixels the reference covers.
#pragma once

#include <fdphong/image.hpp>

#include <cstdint>

namespace fdphong {

struct ImageComparison {
  double psnr = 0;  ///< dB over covered RGB channels; 999 when identical (JSON has no infinity)
  double rmse = 0;  ///< in 0..255 units, over covered RGB channels
  int maxError = 0;  ///< largest per-channel absolute difference over covered pixels, 0..255
  long pixelsOver2 = 0;  ///< covered pixels whose largest channel difference exceeds 2
  long pixelsOver8 = 0;  ///< covered pixels whose largest channel difference exceeds 8
  long coveredPixels = 0;  ///< pixels covered in the reference
  /// RMSE (0..255 units) over the pixels covered in both images: the shading error alone, without
  /// the pixels a silhouette moved to or from (a single background pixel inside a small frame's
  /// coverage outweighs all the shading error there)
  double shadingRmse = 0;
  long coverageDifferences = 0;  ///< pixels covered in exactly one of the two images
  int p99Error = 0;  ///< 99th percentile over covered pixels of the largest channel difference, 0..255
  long crackPixels = 0;  ///< see crackPixels()
  /// Covered pixels of the reference that differ by more than kFlipThreshold because an edge moved
  /// by a pixel: the test has there (same coverage) nearly what the reference has at one of the 8
  /// neighbours, across a step of the reference (coverage, or a colour jump 4x the one on the other
  /// side), or the reference has a feature one pixel wide there (a dot or line narrower than a
  /// pixel) and the test its neighbours' colour, or the mirror (the test has such a feature and the
  /// reference has it one pixel along it: a line's end, or a step of its colour, moved).
  /// "Nearly": the residual, the test's difference from that colour less the surface's own step
  /// beyond it, is under half the pixel's error. A silhouette against the background or against
  /// another object (a sub-pixel difference in where an edge or a depth tie falls: the rasteriser
  /// snaps generated vertices, which lie on a base edge only up to rounding, to its own grid) flips
  /// such pixels; so does a texture or shading step moved by one pixel. A smooth gradient does not.
  long silhouetteFlips = 0;
  /// The shading error: maxError over the covered pixels that are not silhouette flips, and the
  /// flips' residuals.
  int maxShadingError = 0;
};

/// Differences above this (0..255) are told apart as silhouette flips or shading errors.
constexpr int kFlipThreshold = 8;

/// Compares `test` against `reference` (same size required; returns psnr 0 and maxError 255 if not).
ImageComparison compareImages(const Image& reference, const Image& test);
/// As above, told apart by `sameTriangles`: the test's own triangles lit per pixel
/// (Config::lightPerPixel), which cover exactly what the test covers, with the reference's shading.
/// Where both cover a pixel or neither does, its shading error is the test's difference from
/// `sameTriangles` (what lighting the vertices instead of the pixels costs, on the test's own
/// triangles), and a pixel over kFlipThreshold whose shading error is under half its error is a
/// silhouette flip (an edge or a depth tie that fell otherwise than in the reference, a strip
/// narrower than a pixel seen or missed: coverage, not shading). What the reference's other
/// triangles change below kFlipThreshold (a texture filtered on other triangles rounds otherwise)
/// is in maxError alone. No colour rule is needed, and none is used. All three images must have one
/// size.
ImageComparison compareImages(const Image& reference, const Image& test, const Image& sameTriangles);

/// Pixels that are background in `test` while the reference's coverage, eroded by one pixel
/// (8-neighbourhood), is covered there: holes between patches, not silhouette differences.
long crackPixels(const Image& reference, const Image& test);
/// As above with the reference's coverage eroded by `radius` pixels (square neighbourhood), for
/// renders whose silhouette may legitimately move by up to radius - 1 pixels.
long crackPixels(const Image& reference, const Image& test, int radius);

/// Largest per-channel (RGBA) absolute difference over all pixels.
int maxChannelDifference(const Image& a, const Image& b);

/// Pixels whose largest RGBA channel difference exceeds `tolerance`.
long pixelsOverTolerance(const Image& a, const Image& b, int tolerance);

/// A visual diff: |a - b| per channel scaled by `gain`, alpha 255.
Image differenceImage(const Image& a, const Image& b, int gain = 8);

/// Pixels of exactly this RGB colour with non-zero alpha (e.g. the marker colour a test shader
/// writes for a NaN or Inf value).
long countColour(const Image& image, std::uint8_t r, std::uint8_t g, std::uint8_t b);

}  // namespace fdphong
