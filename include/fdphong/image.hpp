// fdphong/image.hpp: an 8-bit RGBA image in memory, rows top to bottom. Used for readback,
// golden images and error metrics. PNG I/O and metrics live in fdphong::image
// (fdphong/image_io.hpp, fdphong/metrics.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fdphong {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< width * height * 4 bytes, RGBA, first row at the top

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 4, 0) {}

  bool empty() const { return width <= 0 || height <= 0; }
  std::uint8_t* at(int x, int y) { return &pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4]; }
  const std::uint8_t* at(int x, int y) const {
    return &pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
  }
};

}  // namespace fdphong
