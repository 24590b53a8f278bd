#include <fdphong/metrics.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace fdphong {
namespace {

bool sameSize(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && !a.empty() && a.pixels.size() == b.pixels.size();
}

bool covered(const Image& image, int x, int y) { return image.at(x, y)[3] != 0; }

int pixelDifference(const std::uint8_t* a, const std::uint8_t* b, int channels) {
  int d = 0;
  for (int c = 0; c < channels; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

// The four directions through a pixel (each line once: across, down and the two diagonals).
constexpr std::pair<int, int> kLineDirections[] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};

// A feature one pixel wide at (x, y) of `image` across direction (dx, dy): both neighbours along it
// are covered, agree within 2 (`apart`), and the pixel jumps from both by more than kFlipThreshold
// and 4 times their disagreement (a line or dot narrower than a pixel). `a` and `b` are the
// neighbours; null when there is no such feature.
struct OnePixelFeature {
  const std::uint8_t* a = nullptr;
  const std::uint8_t* b = nullptr;
  int apart = 0;
};
OnePixelFeature onePixelFeature(const Image& image, int x, int y, int dx, int dy) {
  const int ax = x - dx, ay = y - dy, bx = x + dx, by = y + dy;
  const auto usable = [&](int px, int py) {
    return px >= 0 && py >= 0 && px < image.width && py < image.height && covered(image, px, py);
  };
  if (!usable(ax, ay) || !usable(bx, by)) return {};
  const std::uint8_t* a = image.at(ax, ay);
  const std::uint8_t* b = image.at(bx, by);
  const std::uint8_t* p = image.at(x, y);
  const int apart = pixelDifference(a, b, 3);
  const int jump = std::min(pixelDifference(p, a, 3), pixelDifference(p, b, 3));
  if (apart > 2 || jump <= kFlipThreshold || jump <= 4 * apart) return {};
  return {a, b, apart};
}

// Silhouette flips. A test pixel flips when it shows what the reference has across a step next to
// it: at one of its 8 neighbours n the reference has the test's coverage, and between (x, y) and n
// the reference steps (a change of coverage, or a colour jump more than 4 times the ones on either
// side, from (x, y) away from n and from n on: a smooth gradient, however steep, steps alike on both
// sides, so a shading error there is not taken for a moved edge); or when the reference has a
// feature one pixel wide at (x, y) (along one of the four directions through it both neighbours
// have the test's coverage, agree within 2, and the reference pixel jumps from both by more than
// kFlipThreshold and 4 times their disagreement: a line or dot narrower than a pixel, hit by one
// image's sample and missed by the other's) and the test has the neighbours' colour, or the mirror:
// the test has such a feature, and the reference has it one pixel along it.
// The flip's residual is the test's difference from the colour across the step (the neighbour's,
// less that surface's own step from n onwards, or the one-pixel feature's neighbours' less their
// disagreement): the shading error left once the edge is put back. Returns -1 where the pixel does
// not flip, or where the residual is not under half the pixel's own error `worst` (then its error
// is a shading error).
int flipResidual(const Image& reference, const Image& test, int x, int y, int worst) {
  const std::uint8_t* t = test.at(x, y);
  const std::uint8_t* r = reference.at(x, y);
  const bool inTest = covered(test, x, y);
  auto inside = [&](int px, int py) { return px >= 0 && py >= 0 && px < reference.width && py < reference.height; };
  int best = -1;
  const auto take = [&](int residual) { best = best < 0 ? residual : std::min(best, residual); };
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if ((dx == 0 && dy == 0) || !inside(nx, ny) || covered(reference, nx, ny) != inTest) continue;
      const std::uint8_t* n = reference.at(nx, ny);
      // The surface across the edge, shaded at (x, y) rather than at n: n plus that surface's own
      // step from n onwards.
      const int fx = nx + dx, fy = ny + dy;
      const bool further = inside(fx, fy) && covered(reference, fx, fy) == inTest;
      const int slope = further ? pixelDifference(n, reference.at(fx, fy), 3) : 0;
      const int residual = inTest ? std::max(0, pixelDifference(t, n, 3) - slope) : 0;
      if (covered(reference, nx, ny) != covered(reference, x, y)) {  // a silhouette
        take(residual);
        continue;
      }
      const int ox = x - dx, oy = y - dy;
      const int other = inside(ox, oy) ? pixelDifference(r, reference.at(ox, oy), 3) : 0;
      const int jump = pixelDifference(r, n, 3);
      if (jump > 4 * other && jump > 4 * slope) take(residual);
    }
  if (inTest)
    for (auto [dx, dy] : kLineDirections) {
      const OnePixelFeature f = onePixelFeature(reference, x, y, dx, dy);
      if (f.a) take(std::max(0, std::min(pixelDifference(t, f.a, 3), pixelDifference(t, f.b, 3)) - f.apart));
    }
  // The mirror of the rule above: the test has a feature one pixel wide at (x, y), and the reference
  // has it one pixel along it (the feature's end, or a step of its colour along it, moved by a pixel:
  // a face seen edge-on is a line whose colour varies with where the pixel centres cross it). The
  // residual: the test's difference from the reference's feature there, less the feature's own step
  // along it from there on.
  if (inTest)
    for (auto [dx, dy] : kLineDirections) {
      if (!onePixelFeature(test, x, y, dx, dy).a) continue;
      for (int side : {-1, 1}) {  // along the feature: perpendicular to (dx, dy)
        const int ex = x - side * dy, ey = y + side * dx;
        if (!inside(ex, ey) || !covered(reference, ex, ey) || !onePixelFeature(reference, ex, ey, dx, dy).a) continue;
        const std::uint8_t* e = reference.at(ex, ey);
        const int fx = ex - side * dy, fy = ey + side * dx;
        const bool further = inside(fx, fy) && covered(reference, fx, fy);
        const int slope = further ? pixelDifference(e, reference.at(fx, fy), 3) : 0;
        take(std::max(0, pixelDifference(t, e, 3) - slope));
      }
    }
  // A strip narrower than a pixel between two surfaces: at a step where both images agree on either
  // side (within a quarter of the jump), one image has a third colour at (x, y), jumping from both
  // sides by more than kFlipThreshold, and the other a side's. Two edges that nearly coincide (a wall
  // standing on a ledge's edge) leave such a strip, which one image's sample sees and the other's
  // does not. The residual: the test's side colour against the reference's, at (x, y) and beside it.
  if (inTest)
    for (auto [dx, dy] : kLineDirections) {
      const int ax = x - dx, ay = y - dy, bx = x + dx, by = y + dy;
      const auto both = [&](int px, int py) {
        return inside(px, py) && covered(reference, px, py) && covered(test, px, py);
      };
      if (!both(ax, ay) || !both(bx, by)) continue;
      const std::uint8_t *ra = reference.at(ax, ay), *rb = reference.at(bx, by);
      const std::uint8_t *ta = test.at(ax, ay), *tb = test.at(bx, by);
      const int agree = std::max(pixelDifference(ra, ta, 3), pixelDifference(rb, tb, 3));
      const int step = pixelDifference(ra, rb, 3);
      if (step <= kFlipThreshold || step <= 4 * agree) continue;
      // A third colour: outside the sides' range (a pixel of a gradient or of a side is inside it).
      const auto third = [&](const std::uint8_t* p, const std::uint8_t* a, const std::uint8_t* b) {
        int out = 0;
        for (int c = 0; c < 3; ++c)
          out = std::max({out, int(p[c]) - std::max(a[c], b[c]), std::min(a[c], b[c]) - int(p[c])});
        return out > kFlipThreshold && out > 4 * agree;
      };
      if (third(t, ta, tb)) take(std::min(pixelDifference(ta, r, 3), pixelDifference(tb, r, 3)));
      if (third(r, ra, rb)) take(std::min(pixelDifference(t, ra, 3), pixelDifference(t, rb, 3)));
    }
  return best >= 0 && 2 * best < worst ? best : -1;
}

// Both comparisons: `same` null tells flips by the colour rules of flipResidual, else by the test's
// own triangles lit per pixel.
ImageComparison compare(const Image& reference, const Image& test, const Image* same) {
  ImageComparison result;
  if (!sameSize(reference, test) || (same && !sameSize(reference, *same))) {
    result.maxError = 255;
    return result;
  }
  double sumSquared = 0, bothSquared = 0;
  long both = 0;
  long histogram[256] = {};
  for (int y = 0; y < reference.height; ++y) {
    for (int x = 0; x < reference.width; ++x) {
      const bool inTest = covered(test, x, y);
      if (!covered(reference, x, y)) {
        result.coverageDifferences += inTest;
        continue;
      }
      const std::uint8_t* r = reference.at(x, y);
      const std::uint8_t* t = test.at(x, y);
      ++result.coveredPixels;
      result.coverageDifferences += !inTest;
      both += inTest;
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        int d = std::abs(int(r[c]) - int(t[c]));
        sumSquared += double(d) * double(d);
        if (inTest) bothSquared += double(d) * double(d);
        worst = std::max(worst, d);
      }
      result.maxError = std::max(result.maxError, worst);
      // A flip's residual (-1: not a flip), and the pixel's shading error.
      int residual = -1, shading = worst;
      if (same) {
        // The test's own triangles lit per pixel: the shading error is the test's difference from
        // them; a pixel over kFlipThreshold that they explain for more than half is a flip.
        if (covered(*same, x, y) == inTest) {
          shading = inTest ? pixelDifference(t, same->at(x, y), 3) : 0;
          if (worst > kFlipThreshold && 2 * shading < worst) residual = shading;
        }
      } else if (worst > kFlipThreshold) {
        residual = flipResidual(reference, test, x, y, worst);
        if (residual >= 0) shading = residual;
      }
      if (residual >= 0) ++result.silhouetteFlips;
      result.maxShadingError = std::max(result.maxShadingError, shading);
      ++histogram[worst];
      if (worst > 2) ++result.pixelsOver2;
      if (worst > 8) ++result.pixelsOver8;
    }
  }
  if (result.coveredPixels > 0) {
    double mse = sumSquared / (3.0 * double(result.coveredPixels));
    result.rmse = std::sqrt(mse);
    result.psnr = mse == 0 ? 999.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
    if (both > 0) result.shadingRmse = std::sqrt(bothSquared / (3.0 * double(both)));
    // the smallest error e with at least 99% of the covered pixels at e or below
    long below = 0;
    for (int e = 0; e < 256; ++e) {
      below += histogram[e];
      if (100 * below >= 99 * result.coveredPixels) {
        result.p99Error = e;
        break;
      }
    }
  } else {
    result.psnr = 999.0;
  }
  result.crackPixels = crackPixels(reference, test);
  return result;
}

}  // namespace

ImageComparison compareImages(const Image& reference, const Image& test) { return compare(reference, test, nullptr); }

ImageComparison compareImages(const Image& reference, const Image& test, const Image& sameTriangles) {
  return compare(reference, test, &sameTriangles);
}

long crackPixels(const Image& reference, const Image& test) { return crackPixels(reference, test, 1); }

long crackPixels(const Image& reference, const Image& test, int radius) {
  if (!sameSize(reference, test) || radius < 0) return 0;
  long cracks = 0;
  for (int y = radius; y + radius < reference.height; ++y) {
    for (int x = radius; x + radius < reference.width; ++x) {
      if (covered(test, x, y)) continue;
      bool interior = true;
      for (int dy = -radius; dy <= radius && interior; ++dy)
        for (int dx = -radius; dx <= radius && interior; ++dx) interior = covered(reference, x + dx, y + dy);
      if (interior) ++cracks;
    }
  }
  return cracks;
}

int maxChannelDifference(const Image& a, const Image& b) {
  if (!sameSize(a, b)) return 255;
  int worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
  return worst;
}

long pixelsOverTolerance(const Image& a, const Image& b, int tolerance) {
  if (!sameSize(a, b)) return long(std::max(a.width * a.height, b.width * b.height));
  long count = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4)
    if (pixelDifference(&a.pixels[i], &b.pixels[i], 4) > tolerance) ++count;
  return count;
}

Image differenceImage(const Image& a, const Image& b, int gain) {
  if (!sameSize(a, b)) return Image();
  Image diff(a.width, a.height);
  for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
    for (int c = 0; c < 3; ++c)
      diff.pixels[i + c] = std::uint8_t(std::min(255, gain * std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c]))));
    diff.pixels[i + 3] = 255;
  }
  return diff;
}

long countColour(const Image& image, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  long count = 0;
  for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4)
    if (image.pixels[i] == r && image.pixels[i + 1] == g && image.pixels[i + 2] == b && image.pixels[i + 3] != 0)
      ++count;
  return count;
}

}  // namespace fdphong
