// glTF 2.0 (.gltf and .glb) through tinygltf, with fdphong's own validation of every accessor,
// buffer view, buffer, index and value before anything is read (docs/loaders.md).
#include <fdphong/image_io.hpp>
#include <fdphong/io.hpp>

#include "load_util.hpp"
#include "tinygltf_config.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fdphong::io {
namespace {

constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 30;   // 1 GiB
constexpr std::uint64_t kMaxElements = std::uint64_t(1) << 26;    // per accessor
constexpr std::uint64_t kMaxSceneVertices = std::uint64_t(1) << 26;
constexpr int kMaxJsonDepth = 64;
constexpr int kMaxNodeDepth = 256;

// Required extensions the loader handles: quantized attributes are read through the generic,
// normalisation-aware accessor path.
const std::set<std::string> kSupportedRequired = {"KHR_mesh_quantization"};

struct FsContext {
  bool allowExternal = true;
};

bool fsFileExists(const std::string& path, void* user) {
  auto* ctx = static_cast<FsContext*>(user);
  if (!ctx->allowExternal) return false;
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string fsExpand(const std::string& path, void*) { return path; }  // no shell expansion, ever

bool fsRead(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* ctx = static_cast<FsContext*>(user);
  if (!ctx->allowExternal) {
    if (err) *err += "external file '" + path + "' cannot be read when loading from memory\n";
    return false;
  }
  std::string why;
  if (!detail::readWholeFile(path, *out, kMaxFileBytes, why)) {
    if (err) *err += why + "\n";
    return false;
  }
  return true;
}

bool fsWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not supported\n";
  return false;
}

struct ImageContext {
  std::string file;
  std::vector<std::string>* warnings = nullptr;
};

// tinygltf calls this for every image. For an image in a buffer view (image->bufferView != -1)
// tinygltf does not check the view against its buffer, so the bytes are NOT touched here: those
// images are decoded after parsing, from a range fdphong validated itself.
bool loadImageCallback(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                       const unsigned char* bytes, int size, void* user) {
  auto* ctx = static_cast<ImageContext*>(user);
  if (image->bufferView != -1) return true;
  if (!bytes || size <= 0) {
    ctx->warnings->push_back("image " + std::to_string(index) + " is empty; its texture is ignored");
    return true;
  }
  auto decoded = decodeImage(bytes, std::size_t(size), "image " + std::to_string(index));
  if (!decoded) {
    ctx->warnings->push_back(decoded.error() + "; its texture is ignored");
    return true;
  }
  image->width = decoded->width;
  image->height = decoded->height;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image = std::move(decoded->pixels);
  return true;
}

std::string trimMessage(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  std::string out;
  for (char c : s)
    if (!(c == ' ' && !out.empty() && out.back() == ' ')) out += c;
  return out;
}

// Walks the JSON text once: brackets nested deeper than kMaxJsonDepth would make tinygltf's
// recursive value conversion overflow the stack, so such a file is refused up front.
bool jsonTooDeep(const char* text, std::size_t size) {
  int depth = 0;
  bool inString = false, escaped = false;
  for (std::size_t i = 0; i < size; ++i) {
    char c = text[i];
    if (inString) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') inString = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

std::uint32_t readU32(const unsigned char* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
}

// Checks the GLB container before tinygltf sees it, for errors that say what is wrong.
// On success jsonBegin/jsonSize give the JSON chunk.
std::string checkGlb(const unsigned char* bytes, std::size_t size, std::size_t& jsonBegin, std::size_t& jsonSize) {
  if (size < 12) return "truncated GLB: " + std::to_string(size) + " bytes, the header alone is 12";
  std::uint32_t version = readU32(bytes + 4), length = readU32(bytes + 8);
  if (version != 2) return "GLB version " + std::to_string(version) + " is not supported (only glTF 2.0)";
  if (length > size)
    return "truncated GLB: the header says " + std::to_string(length) + " bytes but the file has " +
           std::to_string(size);
  if (length < 20) return "truncated GLB: no JSON chunk";
  std::uint32_t chunkLength = readU32(bytes + 12), chunkType = readU32(bytes + 16);
  if (chunkType != 0x4E4F534Au) return "GLB: the first chunk is not JSON";
  if (std::uint64_t(chunkLength) + 20 > length)
    return "truncated GLB: the JSON chunk says " + std::to_string(chunkLength) + " bytes but only " +
           std::to_string(length - 20) + " follow";
  if (chunkLength == 0) return "GLB: the JSON chunk is empty";
  jsonBegin = 20;
  jsonSize = chunkLength;
  std::uint64_t next = 20 + std::uint64_t(chunkLength);
  if (next < length) {
    if (next + 8 > length) return "truncated GLB: a chunk header after the JSON chunk is cut short";
    std::uint32_t binLength = readU32(bytes + next);
    if (next + 8 + binLength > length)
      return "truncated GLB: the BIN chunk says " + std::to_string(binLength) + " bytes but only " +
             std::to_string(length - next - 8) + " follow";
  }
  return {};
}

// Reads "extensionsRequired" before tinygltf parses (tinygltf would otherwise fail first on the
// accessors a compression extension leaves without buffer views, with a less helpful message).
std::string checkRequiredExtensions(const char* text, std::size_t size) {
  auto json = nlohmann::json::parse(text, text + size, nullptr, false);
  if (json.is_discarded()) return "not valid JSON";
  if (!json.is_object()) return "the top-level JSON value is not an object";
  auto it = json.find("extensionsRequired");
  if (it == json.end()) return {};
  if (!it->is_array()) return "extensionsRequired is not an array";
  for (auto& e : *it) {
    if (!e.is_string()) return "extensionsRequired holds a value that is not a string";
    std::string name = e.get<std::string>();
    if (!kSupportedRequired.count(name))
      return "requires the extension " + name + ", which fdphong does not support" +
             (name == "KHR_draco_mesh_compression" ? " (Draco-compressed meshes)" : "");
  }
  return {};
}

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
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(p[0]) / 255.0f : float(p[0]);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      auto v = std::int8_t(p[0]);
      return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v; std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v; std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t v; std::memcpy(&v, p, 4); return float(v); }
    default: return 0.0f;
  }
}

std::uint32_t readIndex(const unsigned char* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    default: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
  }
}

// A validated, readable range: element i is at base + i * stride, elementSize bytes long.
struct Range {
  const unsigned char* base = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
};

class Reader {
 public:
  Reader(const tinygltf::Model& model) : model_(model) {}

  // Resolves a buffer view window of `count` elements of `elementSize` bytes at `offset`,
  // with the view's stride when `strided`. Returns an error text, empty on success.
  std::string window(int viewIndex, std::uint64_t offset, std::uint64_t count, std::uint64_t elementSize,
                     bool strided, std::uint64_t alignment, Range& out) const {
    if (viewIndex < 0 || std::size_t(viewIndex) >= model_.bufferViews.size())
      return "buffer view " + std::to_string(viewIndex) + " does not exist (the file has " +
             std::to_string(model_.bufferViews.size()) + ")";
    const auto& view = model_.bufferViews[std::size_t(viewIndex)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size())
      return "buffer view " + std::to_string(viewIndex) + " names buffer " + std::to_string(view.buffer) +
             ", which does not exist";
    const auto& buffer = model_.buffers[std::size_t(view.buffer)];
    if (buffer.data.empty())
      return "buffer " + std::to_string(view.buffer) + " has no data (missing or empty)";
    if (!fits(view.byteOffset, view.byteLength, buffer.data.size()))
      return "buffer view " + std::to_string(viewIndex) + " (offset " + std::to_string(view.byteOffset) +
             ", length " + std::to_string(view.byteLength) + ") runs past the end of buffer " +
             std::to_string(view.buffer) + " (" + std::to_string(buffer.data.size()) + " bytes)";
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
      return "needs " + std::to_string(span) + " bytes at offset " + std::to_string(offset) +
             " of buffer view " + std::to_string(viewIndex) + ", which has " + std::to_string(view.byteLength);
    out.base = buffer.data.data() + view.byteOffset + offset;
    out.stride = std::size_t(stride);
    out.count = std::size_t(count);
    return {};
  }

  // Reads accessor `index` as floats: `components` per element, component types from `allowed`.
  std::string floats(int index, int components, std::initializer_list<int> allowed, std::vector<float>& out,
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
      e = window(sp.values.bufferView, std::uint64_t(sp.values.byteOffset), std::uint64_t(sp.count), elementSize,
                 false, 1, rv);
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

  std::string indices(int index, std::vector<std::uint32_t>& out) const {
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

 private:
  const tinygltf::Model& model_;
};

struct Built {
  bool valid = false;
  MeshData mesh;
  int material = -1;
  bool hasTexCoords = false;
};

float clampf(double v, float lo, float hi) {
  if (!std::isfinite(v)) return lo;
  return float(std::min(double(hi), std::max(double(lo), v)));
}

// The documented metallic-roughness -> Phong mapping (docs/loaders.md, "Materials").
Material phongFromPbr(const tinygltf::Material& m) {
  const auto& pbr = m.pbrMetallicRoughness;
  Vec3 base{0.8f, 0.8f, 0.8f};
  if (pbr.baseColorFactor.size() >= 3)
    base = {clampf(pbr.baseColorFactor[0], 0, 1), clampf(pbr.baseColorFactor[1], 0, 1),
            clampf(pbr.baseColorFactor[2], 0, 1)};
  float metallic = clampf(pbr.metallicFactor, 0, 1);
  float roughness = clampf(pbr.roughnessFactor, 0, 1);
  Material out;
  out.diffuse = base * (1.0f - metallic);
  float dielectric = 0.04f + 0.46f * (1.0f - roughness);   // 0.04 (rough) .. 0.5 (mirror-smooth)
  out.specular = Vec3{dielectric, dielectric, dielectric} * (1.0f - metallic) + base * metallic;
  out.ambient = base * 0.05f;
  float alpha = std::max(roughness * roughness, 1e-3f);
  out.shininess = clampf(2.0 / double(alpha * alpha) - 2.0, 1.0f, 1024.0f);
  out.twoSided = m.doubleSided;
  return out;
}

class GltfLoader {
 public:
  GltfLoader(std::string file, tinygltf::Model& model, Scene& scene)
      : file_(std::move(file)), model_(model), scene_(scene), reader_(model) {}

  std::string run() {
    for (auto& ext : model_.extensionsRequired)
      if (!kSupportedRequired.count(ext)) return "requires the extension " + ext + ", which fdphong does not support";
    built_.resize(model_.meshes.size());
    imageToTexture_.assign(model_.images.size(), -2);
    std::vector<int> roots;
    if (!model_.scenes.empty()) {
      int s = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (std::size_t(s) >= model_.scenes.size()) return "the default scene " + std::to_string(s) + " does not exist";
      roots = model_.scenes[std::size_t(s)].nodes;
    } else {
      // No scene: every node that is nobody's child is a root.
      std::vector<char> isChild(model_.nodes.size(), 0);
      for (auto& n : model_.nodes)
        for (int c : n.children)
          if (c >= 0 && std::size_t(c) < isChild.size()) isChild[std::size_t(c)] = 1;
      for (std::size_t i = 0; i < model_.nodes.size(); ++i)
        if (!isChild[i]) roots.push_back(int(i));
      if (!model_.nodes.empty() || !model_.meshes.empty()) scene_.warnings.push_back("the file has no scene; showing its root nodes");
    }
    state_.assign(model_.nodes.size(), 0);
    for (int r : roots) {
      std::string e = visit(r, Mat4::identity(), 0);
      if (!e.empty()) return e;
    }
    if (model_.scenes.empty() && model_.nodes.empty()) {
      for (std::size_t m = 0; m < model_.meshes.size(); ++m) {
        std::string e = instance(int(m), Mat4::identity(), "mesh " + std::to_string(m));
        if (!e.empty()) return e;
      }
    }
    if (scene_.objects.empty()) return "contains no triangles to show";
    scene_.computeBounds();
    return {};
  }

 private:
  std::string visit(int index, const Mat4& parent, int depth) {
    if (index < 0 || std::size_t(index) >= model_.nodes.size())
      return "node " + std::to_string(index) + " does not exist (the file has " + std::to_string(model_.nodes.size()) + ")";
    if (depth > kMaxNodeDepth) return "the node hierarchy is deeper than " + std::to_string(kMaxNodeDepth);
    auto& st = state_[std::size_t(index)];
    if (st == 1) return "node " + std::to_string(index) + " is its own ancestor (a cycle in the node hierarchy)";
    if (st == 2) return "node " + std::to_string(index) + " has more than one parent (glTF nodes must form trees)";
    st = 1;
    const auto& node = model_.nodes[std::size_t(index)];
    Mat4 local;
    std::string e = localTransform(node, index, local);
    if (!e.empty()) return e;
    Mat4 world = parent * local;
    if (node.mesh >= 0) {
      std::string name = node.name.empty() ? "node " + std::to_string(index) : node.name;
      e = instance(node.mesh, world, name);
      if (!e.empty()) return e;
    }
    for (int c : node.children) {
      e = visit(c, world, depth + 1);
      if (!e.empty()) return e;
    }
    st = 2;
    return {};
  }

  std::string localTransform(const tinygltf::Node& node, int index, Mat4& out) {
    std::string where = "node " + std::to_string(index) + ": ";
    auto finite = [](const std::vector<double>& v) {
      return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x) && std::fabs(x) < 1e30; });
    };
    if (!node.matrix.empty()) {
      if (node.matrix.size() != 16) return where + "matrix does not have 16 numbers";
      if (!finite(node.matrix)) return where + "matrix is not finite";
      for (int i = 0; i < 16; ++i) out.m[i] = float(node.matrix[std::size_t(i)]);
      return {};
    }
    Vec3 t{0, 0, 0}, s{1, 1, 1};
    double q[4] = {0, 0, 0, 1};
    if (!node.translation.empty()) {
      if (node.translation.size() != 3 || !finite(node.translation)) return where + "invalid translation";
      t = {float(node.translation[0]), float(node.translation[1]), float(node.translation[2])};
    }
    if (!node.scale.empty()) {
      if (node.scale.size() != 3 || !finite(node.scale)) return where + "invalid scale";
      s = {float(node.scale[0]), float(node.scale[1]), float(node.scale[2])};
    }
    if (!node.rotation.empty()) {
      if (node.rotation.size() != 4 || !finite(node.rotation)) return where + "invalid rotation";
      double len = std::sqrt(node.rotation[0] * node.rotation[0] + node.rotation[1] * node.rotation[1] +
                             node.rotation[2] * node.rotation[2] + node.rotation[3] * node.rotation[3]);
      if (!(len > 1e-12)) return where + "rotation quaternion has zero length";
      for (int i = 0; i < 4; ++i) q[i] = node.rotation[std::size_t(i)] / len;
    }
    double x = q[0], y = q[1], z = q[2], w = q[3];
    double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                      {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                      {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    const float sc[3] = {s.x, s.y, s.z};
    out = Mat4::identity();
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) out(row, col) = float(r[row][col]) * sc[col];
    out(0, 3) = t.x;
    out(1, 3) = t.y;
    out(2, 3) = t.z;
    return {};
  }

  std::string instance(int meshIndex, const Mat4& world, const std::string& name) {
    if (meshIndex < 0 || std::size_t(meshIndex) >= model_.meshes.size())
      return "mesh " + std::to_string(meshIndex) + " does not exist";
    auto& list = built_[std::size_t(meshIndex)];
    if (!list.built) {
      std::string e = buildMesh(meshIndex, list.primitives);
      if (!e.empty()) return e;
      list.built = true;
    }
    const auto& mesh = model_.meshes[std::size_t(meshIndex)];
    for (std::size_t p = 0; p < list.primitives.size(); ++p) {
      const Built& b = list.primitives[p];
      if (!b.valid) continue;
      sceneVertices_ += b.mesh.positions.size();
      if (sceneVertices_ > kMaxSceneVertices) return "the scene has more vertices than fdphong loads";
      SceneObject obj;
      obj.name = name + (mesh.name.empty() ? "" : " (" + mesh.name + ")") +
                 (list.primitives.size() > 1 ? " primitive " + std::to_string(p) : "");
      obj.mesh = b.mesh;
      obj.transform = world;
      std::string e = material(b, obj);
      if (!e.empty()) return e;
      scene_.objects.push_back(std::move(obj));
    }
    return {};
  }

  std::string material(const Built& b, SceneObject& obj) {
    if (b.material < 0) return {};
    if (std::size_t(b.material) >= model_.materials.size()) return "material " + std::to_string(b.material) + " does not exist";
    const auto& m = model_.materials[std::size_t(b.material)];
    obj.material = phongFromPbr(m);
    int texIndex = m.pbrMetallicRoughness.baseColorTexture.index;
    if (texIndex < 0) return {};
    if (std::size_t(texIndex) >= model_.textures.size()) return "texture " + std::to_string(texIndex) + " does not exist";
    if (m.pbrMetallicRoughness.baseColorTexture.texCoord != 0) {
      warnOnce("material " + std::to_string(b.material) + ": base colour texture uses TEXCOORD_" +
               std::to_string(m.pbrMetallicRoughness.baseColorTexture.texCoord) + "; only TEXCOORD_0 is read, texture ignored");
      return {};
    }
    if (!b.hasTexCoords) {
      warnOnce("material " + std::to_string(b.material) + ": base colour texture on a primitive without TEXCOORD_0; ignored");
      return {};
    }
    int source = model_.textures[std::size_t(texIndex)].source;
    if (source < 0) return {};
    if (std::size_t(source) >= model_.images.size()) return "texture " + std::to_string(texIndex) + " names image " + std::to_string(source) + ", which does not exist";
    int& slot = imageToTexture_[std::size_t(source)];
    if (slot == -2) slot = decodeTexture(source);
    if (slot < 0) return {};
    obj.textureIndex = slot;
    // The texture carries the colour; baseColorFactor still tints it (the renderer multiplies).
    return {};
  }

  int decodeTexture(int source) {
    auto& img = model_.images[std::size_t(source)];
    std::string name = "image " + std::to_string(source);
    if (img.bufferView >= 0) {
      Range r;
      const std::uint64_t length = std::size_t(img.bufferView) < model_.bufferViews.size()
                                       ? model_.bufferViews[std::size_t(img.bufferView)].byteLength
                                       : 0;
      std::string e = reader_.window(img.bufferView, 0, length, 1, false, 1, r);
      if (!e.empty()) {
        warnOnce(name + ": " + e + "; texture ignored");
        return -1;
      }
      auto decoded = decodeImage(r.base, r.count, name);
      if (!decoded) {
        warnOnce(decoded.error() + "; texture ignored");
        return -1;
      }
      scene_.textures.push_back(std::move(decoded.value()));
      return int(scene_.textures.size() - 1);
    }
    if (img.width <= 0 || img.height <= 0 || img.component != 4 || img.bits != 8 ||
        img.image.size() != std::size_t(img.width) * std::size_t(img.height) * 4)
      return -1;  // a warning was recorded when decoding failed
    Image out;
    out.width = img.width;
    out.height = img.height;
    out.pixels = img.image;
    scene_.textures.push_back(std::move(out));
    return int(scene_.textures.size() - 1);
  }

  struct MeshList {
    bool built = false;
    std::vector<Built> primitives;
  };

  std::string buildMesh(int meshIndex, std::vector<Built>& out) {
    const auto& mesh = model_.meshes[std::size_t(meshIndex)];
    out.resize(mesh.primitives.size());
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      std::string where = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(p) + ": ";
      std::string e = buildPrimitive(mesh.primitives[p], where, out[p]);
      if (!e.empty()) return where + e;
    }
    return {};
  }

  std::string buildPrimitive(const tinygltf::Primitive& prim, const std::string& where, Built& out) {
    int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
        mode == TINYGLTF_MODE_LINE_STRIP) {
      warnOnce(where + (mode == TINYGLTF_MODE_POINTS ? "points" : "lines") + " are skipped (fdphong draws triangles)");
      return {};
    }
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
      return "unknown primitive mode " + std::to_string(mode);
    if (prim.extensions.count("KHR_draco_mesh_compression"))
      return "is Draco-compressed (KHR_draco_mesh_compression), which fdphong does not support";
    auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) return "has no POSITION attribute";
    std::vector<float> values;
    std::size_t count = 0;
    std::string e = reader_.floats(pos->second, 3,
                                   {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                    TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                   values, count);
    if (!e.empty()) return "POSITION " + e;
    if (count == 0) {
      warnOnce(where + "has no vertices; skipped");
      return {};
    }
    MeshData& mesh = out.mesh;
    mesh.positions.resize(count);
    for (std::size_t i = 0; i < count; ++i) mesh.positions[i] = {values[3 * i], values[3 * i + 1], values[3 * i + 2]};

    bool hasNormals = false;
    auto nrm = prim.attributes.find("NORMAL");
    if (nrm != prim.attributes.end()) {
      std::size_t n = 0;
      e = reader_.floats(nrm->second, 3, {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT},
                         values, n);
      if (!e.empty()) return "NORMAL " + e;
      if (n != count)
        return "NORMAL has " + std::to_string(n) + " elements but POSITION has " + std::to_string(count);
      mesh.normals.resize(count);
      for (std::size_t i = 0; i < count; ++i) mesh.normals[i] = {values[3 * i], values[3 * i + 1], values[3 * i + 2]};
      hasNormals = true;
    }
    auto uv = prim.attributes.find("TEXCOORD_0");
    if (uv != prim.attributes.end()) {
      std::size_t n = 0;
      e = reader_.floats(uv->second, 2,
                         {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                          TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT},
                         values, n);
      if (!e.empty()) return "TEXCOORD_0 " + e;
      if (n != count)
        return "TEXCOORD_0 has " + std::to_string(n) + " elements but POSITION has " + std::to_string(count);
      mesh.texCoords.resize(count);
      for (std::size_t i = 0; i < count; ++i) mesh.texCoords[i] = {values[2 * i], values[2 * i + 1]};
      out.hasTexCoords = true;
    }

    std::vector<std::uint32_t> idx;
    if (prim.indices >= 0) {
      e = reader_.indices(prim.indices, idx);
      if (!e.empty()) return e;
      for (std::size_t i = 0; i < idx.size(); ++i)
        if (idx[i] >= count)
          return "index " + std::to_string(idx[i]) + " at position " + std::to_string(i) +
                 " is out of range (the primitive has " + std::to_string(count) + " vertices)";
    } else {
      idx.resize(count);
      for (std::size_t i = 0; i < count; ++i) idx[i] = std::uint32_t(i);
    }
    std::string warning;
    mesh.indices = detail::toTriangleList(idx, mode == TINYGLTF_MODE_TRIANGLE_STRIP ? detail::Topology::Strip
                                              : mode == TINYGLTF_MODE_TRIANGLE_FAN ? detail::Topology::Fan
                                                                                   : detail::Topology::List,
                                          warning);
    if (!warning.empty()) warnOnce(where + warning);
    if (mesh.indices.empty()) {
      warnOnce(where + "has no complete triangle; skipped");
      return {};
    }
    std::string fixed = detail::finishNormals(mesh, hasNormals);
    if (!fixed.empty()) warnOnce(where + fixed);
    Status valid = mesh.validate();
    if (!valid) return valid.error();
    out.material = prim.material;
    out.valid = true;
    return {};
  }

  void warnOnce(const std::string& w) {
    if (warned_.insert(w).second && scene_.warnings.size() < 100) scene_.warnings.push_back(w);
  }

  std::string file_;
  tinygltf::Model& model_;
  Scene& scene_;
  Reader reader_;
  std::vector<MeshList> built_;
  std::vector<int> imageToTexture_;
  std::vector<char> state_;
  std::set<std::string> warned_;
  std::uint64_t sceneVertices_ = 0;
};

Result<Scene> loadBytes(const unsigned char* bytes, std::size_t size, const std::string& file,
                        const std::string& baseDir, bool allowExternal) {
  auto fail = [&](const std::string& why) { return Error{file + ": " + why}; };
  if (!bytes || size == 0) return fail("the file is empty");
  if (size > kMaxFileBytes) return fail("the file is larger than 1 GiB");
  const bool binary = size >= 4 && std::memcmp(bytes, "glTF", 4) == 0;
  std::size_t jsonBegin = 0, jsonSize = size;
  if (binary) {
    std::string e = checkGlb(bytes, size, jsonBegin, jsonSize);
    if (!e.empty()) return fail(e);
  }
  const char* json = reinterpret_cast<const char*>(bytes + jsonBegin);
  if (jsonTooDeep(json, jsonSize)) return fail("JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  {
    std::string e = checkRequiredExtensions(json, jsonSize);
    if (!e.empty()) return fail(e);
  }

  Scene scene;
  tinygltf::Model model;
  tinygltf::TinyGLTF parser;
  FsContext fsContext{allowExternal};
  parser.SetFsCallbacks(tinygltf::FsCallbacks{&fsFileExists, &fsExpand, &fsRead, &fsWrite, &fsContext});
  ImageContext imageContext{file, &scene.warnings};
  parser.SetImageLoader(&loadImageCallback, &imageContext);
  std::string err, warn;
  bool ok = binary ? parser.LoadBinaryFromMemory(&model, &err, &warn, bytes, unsigned(size), baseDir)
                   : parser.LoadASCIIFromString(&model, &err, &warn, json, unsigned(jsonSize), baseDir);
  if (!ok) return fail(err.empty() ? "tinygltf could not parse the file" : trimMessage(err));
  if (!warn.empty()) scene.warnings.push_back(trimMessage(warn));
  GltfLoader loader(file, model, scene);
  std::string e = loader.run();
  if (!e.empty()) return fail(e);
  return scene;
}

}  // namespace

Result<Scene> loadGltf(const std::string& path) {
  try {
    std::vector<unsigned char> bytes;
    std::string why;
    if (!detail::readWholeFile(path, bytes, kMaxFileBytes, why)) return Error{why};
    std::string base = std::filesystem::path(path).parent_path().string();
    return loadBytes(bytes.data(), bytes.size(), path, base, true);
  } catch (const std::bad_alloc&) {
    return Error{path + ": out of memory while loading"};
  } catch (const std::exception& e) {
    return Error{path + ": " + e.what()};
  }
}

Result<Scene> loadGltfFromMemory(const void* bytes, std::size_t size, const std::string& name) {
  try {
    return loadBytes(static_cast<const unsigned char*>(bytes), size, name, "", false);
  } catch (const std::bad_alloc&) {
    return Error{name + ": out of memory while loading"};
  } catch (const std::exception& e) {
    return Error{name + ": " + e.what()};
  }
}

}  // namespace fdphong::io
