// The shader files of shaders/, embedded into the library at build time (generated
// embedded_shaders.cpp in the build tree), so an installed fdphong needs no files at run time.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace fdphong::gl {

struct EmbeddedShader {
  const char* path;  ///< relative to shaders/
  const char* text;
  std::size_t size;
};

/// All embedded files, in the order CMake listed them.
const EmbeddedShader* embeddedShaders(std::size_t& count);
std::optional<std::string_view> embeddedShader(std::string_view path);

}  // namespace fdphong::gl
