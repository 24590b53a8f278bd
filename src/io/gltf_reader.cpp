// glTF accessors, buffer views and buffers: every range and value checked before it is read.
#include "gltf_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fdphong::io::detail {
namespace {

constexpr std::uint64_t kMaxElements = std::uint64_t(1) << 26;  // per accessor

bool fits(std::uint64_t offset, std::uint64_t length, std::uint64_t size) {
  return offset <= size && length <= size - offset;
}

int componentSize(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

const char* componentName(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "DOUBLE";
    default: return "unknown";
  }
}

const char* typeName(int components) {
  switch (components) {
    case 1: return "SCALAR";
    case 2: return "VEC2";
    case 3: return "VEC3";
    case 4: return "VEC4";
    default: return "?";
  }
}

float readComponent(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(p[0]) / 255.0f : float(p[0]);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      auto v = std::int8_t(p[0]);
      return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return float(v);
    }
    default: return 0.0f;
  }
}

std::uint32_t readIndex(const unsigned char* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

std::string Reader::window(int viewIndex, std::uint64_t offset, std::uint64_t count, std::uint64_t elementSize,
                           bool strided, std::uint64_t alignment, Range& out) const {
  if (viewIndex < 0 || std::size_t(viewIndex) >= model_.bufferViews.size())
    return "buffer view " + std::to_string(viewIndex) + " does not exist (the file has " +
           std::to_string(model_.bufferViews.size()) + ")";
  const auto& view = model_.bufferViews[std::size_t(viewIndex)];
  if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size())
    return "buffer view " + std::to_string(viewIndex) + " names buffer " + std::to_string(view.buffer) +
           ", which does not exist";
  const auto& buffer = model_.buffers[std::size_t(view.buffer)];
  if (buffer.data.empty()) return "buffer " + std::to_string(view.buffer) + " has no data (missing or empty)";
  if (!fits(view.byteOffset, view.byteLength, buffer.data.size()))
    return "buffer view " + std::to_string(viewIndex) + " (offset " + std::to_string(view.byteOffset) + ", length " +
           std::to_string(view.byteLength) + ") runs past the end of buffer " + std::to_string(view.buffer) + " (" +
           std::to_string(buffer.data.size()) + " bytes)";
  std::uint64_t stride = elementSize;
  if (strided && view.byteStride != 0) {
    if (view.byteStride < elementSize)
      return "buffer view " + std::to_string(viewIndex) + " has byteStride " + std::to_string(view.byteStride) +
             ", smaller than its " + std::to_string(elementSize) + "-byte elements";
    if (view.byteStride > 252 || view.byteStride % alignment != 0)
      return "buffer view " + std::to_string(viewIndex) + " has an invalid byteStride " +
             std::to_string(view.byteStride);
    stride = view.byteStride;
  }
  if (count > kMaxElements) return std::to_string(count) + " elements is more than fdphong loads";
  std::uint64_t span = count == 0 ? 0 : stride * (count - 1) + elementSize;
  if (!fits(offset, span, view.byteLength))
    return "needs " + std::to_string(span) + " bytes at offset " + std::to_string(offset) + " of buffer view " +
           std::to_string(viewIndex) + ", which has " + std::to_string(view.byteLength);
  out.base = buffer.data.data() + view.byteOffset + offset;
  out.stride = std::size_t(stride);
  out.count = std::size_t(count);
  return {};
}

std::string Reader::floats(int index, int components, std::initializer_list<int> allowed, std::vector<float>& out,
                           std::size_t& count) const {
  if (index < 0 || std::size_t(index) >= model_.accessors.size())
    return "accessor " + std::to_string(index) + " does not exist";
  const auto& acc = model_.accessors[std::size_t(index)];
  std::string where = "accessor " + std::to_string(index) + ": ";
  const int expectedType = components == 1   ? TINYGLTF_TYPE_SCALAR
                           : components == 2 ? TINYGLTF_TYPE_VEC2
                           : components == 3 ? TINYGLTF_TYPE_VEC3
                                             : TINYGLTF_TYPE_VEC4;
  if (acc.type != expectedType) return where + "expected type " + typeName(components);
  if (std::find(allowed.begin(), allowed.end(), acc.componentType) == allowed.end())
    return where + "component type " + componentName(acc.componentType) + " is not allowed here";
  if (acc.count > kMaxElements) return where + "count " + std::to_string(acc.count) + " is more than fdphong loads";
  const int csize = componentSize(acc.componentType);
  const std::size_t elementSize = std::size_t(csize) * std::size_t(components);
  out.assign(acc.count * std::size_t(components), 0.0f);
  count = acc.count;
  if (acc.bufferView >= 0) {
    Range r;
    std::string e = window(acc.bufferView, acc.byteOffset, acc.count, elementSize, true, std::uint64_t(csize), r);
    if (!e.empty()) return where + e;
    for (std::size_t i = 0; i < r.count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * std::size_t(components) + std::size_t(c)] =
            readComponent(r.base + i * r.stride + std::size_t(c * csize), acc.componentType, acc.normalized);
  } else if (acc.byteOffset != 0) {
    return where + "has a byteOffset but no buffer view";
  }
  if (acc.sparse.isSparse) {
    const auto& sp = acc.sparse;
    if (sp.count < 1 || std::uint64_t(sp.count) > acc.count)
      return where + "sparse count " + std::to_string(sp.count) + " is outside 1.." + std::to_string(acc.count);
    int itype = sp.indices.componentType;
    if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      return where + "sparse indices have component type " + componentName(itype);
    if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0) return where + "negative sparse byteOffset";
    Range ri, rv;
    std::string e = window(sp.indices.bufferView, std::uint64_t(sp.indices.byteOffset), std::uint64_t(sp.count),
                           std::uint64_t(componentSize(itype)), false, 1, ri);
    if (!e.empty()) return where + "sparse indices: " + e;
    e = window(sp.values.bufferView, std::uint64_t(sp.values.byteOffset), std::uint64_t(sp.count), elementSize, false,
               1, rv);
    if (!e.empty()) return where + "sparse values: " + e;
    for (std::size_t k = 0; k < ri.count; ++k) {
      std::uint32_t target = readIndex(ri.base + k * ri.stride, itype);
      if (target >= acc.count)
        return where + "sparse index " + std::to_string(target) + " is out of range (count " +
               std::to_string(acc.count) + ")";
      for (int c = 0; c < components; ++c)
        out[std::size_t(target) * std::size_t(components) + std::size_t(c)] =
            readComponent(rv.base + k * rv.stride + std::size_t(c * csize), acc.componentType, acc.normalized);
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i]))
      return where + "element " + std::to_string(i / std::size_t(components)) + " is not finite (NaN or Inf)";
  return {};
}

std::string Reader::indices(int index, std::vector<std::uint32_t>& out) const {
  if (index < 0 || std::size_t(index) >= model_.accessors.size())
    return "accessor " + std::to_string(index) + " does not exist";
  const auto& acc = model_.accessors[std::size_t(index)];
  std::string where = "index accessor " + std::to_string(index) + ": ";
  if (acc.type != TINYGLTF_TYPE_SCALAR) return where + "expected type SCALAR";
  int t = acc.componentType;
  if (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return where + "component type " + componentName(t) + " is not an index type (UNSIGNED_BYTE, SHORT or INT)";
  if (acc.sparse.isSparse) return where + "sparse index accessors are not supported";
  if (acc.bufferView < 0) return where + "has no buffer view";
  Range r;
  std::string e = window(acc.bufferView, acc.byteOffset, acc.count, std::uint64_t(componentSize(t)), false,
                         std::uint64_t(componentSize(t)), r);
  if (!e.empty()) return where + e;
  out.resize(r.count);
  for (std::size_t i = 0; i < r.count; ++i) out[i] = readIndex(r.base + i * r.stride, t);
  return {};
}

}  // namespace fdphong::io::detail
