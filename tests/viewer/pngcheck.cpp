// pngcheck: the viewer tests' image checker (fdphong::image: readPng + metrics).
//   pngcheck size A W H              A is W x H
//   pngcheck nonblank A N            at least N pixels differ from the top-left pixel by more than 8
//   pngcheck differ A B N            at least N pixels differ by more than 8 in some channel
//   pngcheck same A B TOL N          at most N pixels differ by more than TOL
//   pngcheck closer REF A B          A is closer to REF than B is (RMSE)
//   pngcheck same-region A B X0 Y0 X1 Y1 TOL N   `same` over the pixels X0 <= x < X1, Y0 <= y < Y1
// Prints what it measured; exit 0 when the check holds, 1 when not, 2 on bad use.
#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using fdphong::Image;

namespace {
Image load(const char* path) {
  auto image = fdphong::readPng(path);
  if (!image) {
    std::fprintf(stderr, "pngcheck: %s\n", image.error().c_str());
    std::exit(2);
  }
  return std::move(image).value();
}

Image crop(const Image& a, int x0, int y0, int x1, int y1) {
  Image out(x1 - x0, y1 - y0);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) std::memcpy(out.at(x - x0, y - y0), a.at(x, y), 4);
  return out;
}

int verdict(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  return ok ? 0 : 1;
}

int same(const Image& a, const Image& b, int tolerance, long allowed) {
  if (a.width != b.width || a.height != b.height) return verdict(false, "sizes differ");
  long n = fdphong::pixelsOverTolerance(a, b, tolerance);
  return verdict(n <= allowed, std::to_string(n) + " pixels differ by more than " + std::to_string(tolerance) +
                                   " (allowed " + std::to_string(allowed) + "), max difference " +
                                   std::to_string(fdphong::maxChannelDifference(a, b)));
}
}  // namespace

int main(int argc, char** argv) {
  std::string cmd = argc > 1 ? argv[1] : "";
  auto need = [&](int n) {
    if (argc != n) {
      std::fprintf(stderr, "pngcheck %s: wrong number of arguments\n", cmd.c_str());
      std::exit(2);
    }
  };
  if (cmd == "size") {
    need(5);
    Image a = load(argv[2]);
    int w = std::atoi(argv[3]), h = std::atoi(argv[4]);
    return verdict(a.width == w && a.height == h, std::to_string(a.width) + "x" + std::to_string(a.height));
  }
  if (cmd == "nonblank") {
    need(4);
    Image a = load(argv[2]);
    Image flat(a.width, a.height);
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) std::memcpy(flat.at(x, y), a.at(0, 0), 4);
    long n = fdphong::pixelsOverTolerance(a, flat, 8);
    return verdict(n >= std::atol(argv[3]), std::to_string(n) + " pixels differ from the background");
  }
  if (cmd == "differ") {
    need(5);
    Image a = load(argv[2]), b = load(argv[3]);
    if (a.width != b.width || a.height != b.height) return verdict(true, "sizes differ");
    long n = fdphong::pixelsOverTolerance(a, b, 8);
    return verdict(n >= std::atol(argv[4]), std::to_string(n) + " pixels differ by more than 8");
  }
  if (cmd == "same") {
    need(6);
    return same(load(argv[2]), load(argv[3]), std::atoi(argv[4]), std::atol(argv[5]));
  }
  if (cmd == "closer") {
    need(5);
    Image ref = load(argv[2]), a = load(argv[3]), b = load(argv[4]);
    double ra = fdphong::compareImages(ref, a).rmse, rb = fdphong::compareImages(ref, b).rmse;
    return verdict(ra < rb, "rmse " + std::to_string(ra) + " < " + std::to_string(rb));
  }
  if (cmd == "same-region") {
    need(10);
    Image a = load(argv[2]), b = load(argv[3]);
    int x0 = std::atoi(argv[4]), y0 = std::atoi(argv[5]), x1 = std::atoi(argv[6]), y1 = std::atoi(argv[7]);
    if (x0 < 0 || y0 < 0 || x1 > a.width || y1 > a.height || x1 > b.width || y1 > b.height || x0 >= x1 || y0 >= y1)
      return verdict(false, "region outside the images");
    return same(crop(a, x0, y0, x1, y1), crop(b, x0, y0, x1, y1), std::atoi(argv[8]), std::atol(argv[9]));
  }
  std::fprintf(stderr, "usage: pngcheck size|nonblank|differ|same|closer|same-region ... (see the source)\n");
  return 2;
}
