// src/io/gltf_input.hpp: the glTF loader's checks before tinygltf parses, and the callbacks
// through which tinygltf reads files and images (private to src/io).
#pragma once

#include "tinygltf_config.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fdphong::io::detail {

constexpr std::uint64_t kMaxGltfBytes = std::uint64_t(1) << 30;  // 1 GiB, the file and each buffer
constexpr int kMaxJsonDepth = 64;

/// What tinygltf's callbacks may do: read files next to the model (regular files only, no shell
/// expansion) when allowExternal; decode images through fdphong::decodeImage, a failure being a
/// warning in `warnings`.
struct GltfCallbacks {
  bool allowExternal = true;
  std::vector<std::string>* warnings = nullptr;
};
void installCallbacks(tinygltf::TinyGLTF& parser, GltfCallbacks& context);

/// tinygltf's multi-line messages on one line.
std::string trimMessage(std::string s);
/// True when brackets nest deeper than kMaxJsonDepth (tinygltf's recursive conversion would
/// overflow the stack).
bool jsonTooDeep(const char* text, std::size_t size);
/// Checks the GLB container; on success jsonBegin/jsonSize give the JSON chunk. Returns the
/// problem, empty when none.
std::string checkGlb(const unsigned char* bytes, std::size_t size, std::size_t& jsonBegin, std::size_t& jsonSize);
/// The top level is an object and every extensionsRequired entry is supported.
std::string checkRequiredExtensions(const nlohmann::json& json);
bool isSupportedRequiredExtension(const std::string& name);

}  // namespace fdphong::io::detail
