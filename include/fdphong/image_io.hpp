// fdphong/image_io.hpp: PNG read and write (stb_image / stb_image_write), target fdphong::image.
#pragma once

#include <fdphong/image.hpp>
#include <fdphong/result.hpp>

#include <cstddef>
#include <string>

namespace fdphong {

/// Reads a PNG (or any format stb_image reads) as RGBA8.
Result<Image> readPng(const std::string& path);

/// Decodes an encoded image (PNG, JPEG, ... whatever stb_image reads) held in memory as RGBA8.
/// `name` is used in the error text. Images wider or taller than 16384 pixels are refused.
Result<Image> decodeImage(const unsigned char* bytes, std::size_t size, const std::string& name);

/// Writes RGBA8 as PNG. With keepAlpha false (the default) the alpha channel is written as 255,
/// so background pixels (alpha 0 in fdphong's renders) show their colour instead of transparency.
Status writePng(const std::string& path, const Image& image, bool keepAlpha = false);

}  // namespace fdphong
