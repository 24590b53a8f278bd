// fdphong/image_io.hpp: PNG read and write (stb_image / stb_image_write), target fdphong::image.
#pragma once

#include <fdphong/image.hpp>
#include <fdphong/result.hpp>

#include <string>

namespace fdphong {

/// Reads a PNG (or any format stb_image reads) as RGBA8.
Result<Image> readPng(const std::string& path);

/// Writes RGBA8 as PNG. With keepAlpha false (the default) the alpha channel is written as 255,
/// so background pixels (alpha 0 in fdphong's renders) show their colour instead of transparency.
Status writePng(const std::string& path, const Image& image, bool keepAlpha = false);

}  // namespace fdphong
