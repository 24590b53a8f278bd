// src/io/gltf_reader.hpp: reading glTF accessors through validated ranges (private to src/io).
//
// tinygltf checks little of what an accessor points at; every buffer view, buffer, offset,
// stride, count, component type and value is checked here before a byte is read.
#pragma once

#include "tinygltf_config.hpp"

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace fdphong::io::detail {

/// A validated, readable range: element i is at base + i * stride, elementSize bytes long.
struct Range {
  const unsigned char* base = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
};

class Reader {
 public:
  explicit Reader(const tinygltf::Model& model) : model_(model) {}

  /// Resolves a buffer view window of `count` elements of `elementSize` bytes at `offset`,
  /// with the view's stride when `strided`. Returns an error text, empty on success.
  std::string window(int viewIndex, std::uint64_t offset, std::uint64_t count, std::uint64_t elementSize, bool strided,
                     std::uint64_t alignment, Range& out) const;
  /// Reads accessor `index` as floats: `components` per element, component types from `allowed`
  /// (normalised integers as the accessor says), sparse values applied, every value finite.
  std::string floats(int index, int components, std::initializer_list<int> allowed, std::vector<float>& out,
                     std::size_t& count) const;
  /// Reads index accessor `index` (UNSIGNED_BYTE, _SHORT or _INT scalars).
  std::string indices(int index, std::vector<std::uint32_t>& out) const;

 private:
  const tinygltf::Model& model_;
};

}  // namespace fdphong::io::detail
