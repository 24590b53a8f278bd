// PNG I/O through Debian's stb (stb_image, stb_image_write). The implementations are compiled
// here, once, and stay private to fdphong::image.
#include <fdphong/image_io.hpp>

#include <cstring>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#endif
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image.h>
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace fdphong {
namespace {

// stb's RGBA8 pixels as an Image (stb's copy freed), or stb's reason after `failure` when the
// decode failed.
Result<Image> takeStbPixels(unsigned char* data, int w, int h, const std::string& failure) {
  if (!data) {
    const char* why = stbi_failure_reason();
    return Error{failure + (why ? why : "unknown error")};
  }
  Image image(w, h);
  std::memcpy(image.pixels.data(), data, image.pixels.size());
  stbi_image_free(data);
  return image;
}

}  // namespace

Result<Image> readPng(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  return takeStbPixels(data, w, h, path + ": cannot read image: ");
}

Result<Image> decodeImage(const unsigned char* bytes, std::size_t size, const std::string& name) {
  const std::string failure = name + ": cannot decode image: ";
  if (!bytes || size == 0) return Error{failure + "no data"};
  if (size > std::size_t(0x7fffffff)) return Error{failure + "more than 2 GiB of data"};
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, int(size), &w, &h, &channels)) {
    const char* why = stbi_failure_reason();
    return Error{failure + (why ? why : "unknown format")};
  }
  if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
    return Error{failure + "size " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1..16384"};
  unsigned char* data = stbi_load_from_memory(bytes, int(size), &w, &h, &channels, 4);
  return takeStbPixels(data, w, h, failure);
}

Status writePng(const std::string& path, const Image& image, bool keepAlpha) {
  if (image.empty() || image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
    return Error{path + ": cannot write an empty or malformed image"};
  const Image* source = &image;
  Image opaque;
  if (!keepAlpha) {
    opaque = image;
    for (std::size_t i = 3; i < opaque.pixels.size(); i += 4) opaque.pixels[i] = 255;
    source = &opaque;
  }
  if (!stbi_write_png(path.c_str(), source->width, source->height, 4, source->pixels.data(), source->width * 4))
    return Error{path + ": cannot write PNG (directory missing or not writable?)"};
  return Status::success();
}

}  // namespace fdphong
