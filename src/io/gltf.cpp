// glTF 2.0 (.gltf and .glb) through tinygltf, with fdphong's own validation of every accessor,
// buffer view, buffer, index and value before anything is read (docs/loaders.md): the container
// and JSON checks and tinygltf's callbacks are in gltf_input.cpp, the JSON field types in
// gltf_fields.cpp, the accessor reads in gltf_reader.cpp; this file builds the scene.
#include <fdphong/image_io.hpp>
#include <fdphong/io.hpp>

#include "gltf_fields.hpp"
#include "gltf_input.hpp"
#include "gltf_reader.hpp"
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
#include <type_traits>
#include <vector>

namespace fdphong::io {
namespace {

using detail::kMaxGltfBytes;
using detail::kMaxJsonDepth;
constexpr std::uint64_t kMaxSceneVertices = std::uint64_t(1) << 26;
constexpr int kMaxNodeDepth = 256;

struct Built {
  bool valid = false;
  MeshData mesh;
  int material = -1;
  bool hasTexCoords = false;
};

class GltfLoader {
 public:
  GltfLoader(std::string file, tinygltf::Model& model, Scene& scene)
      : file_(std::move(file)), model_(model), scene_(scene), reader_(model) {}

  std::string run() {
    for (auto& ext : model_.extensionsRequired)
      if (!detail::isSupportedRequiredExtension(ext))
        return "requires the extension " + ext + ", which fdphong does not support";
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
      if (!model_.nodes.empty() || !model_.meshes.empty())
        scene_.warnings.push_back("the file has no scene; showing its root nodes");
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
    markSharedEdges(scene_);
    scene_.computeBounds();
    return {};
  }

 private:
  std::string visit(int index, const Mat4& parent, int depth) {
    if (index < 0 || std::size_t(index) >= model_.nodes.size())
      return "node " + std::to_string(index) + " does not exist (the file has " + std::to_string(model_.nodes.size()) +
             ")";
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

  // The node's matrix, or T * R * S, in double. Each element is stored in Mat4's own element
  // type (double: exact) without a float temporary, and the hierarchy is composed with Mat4's
  // operator*, so a large translation high up the tree is not rounded before it is applied.
  std::string localTransform(const tinygltf::Node& node, int index, Mat4& out) {
    using Element = std::remove_reference_t<decltype(out(0, 0))>;
    std::string where = "node " + std::to_string(index) + ": ";
    auto finite = [](const std::vector<double>& v) {
      return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x) && std::fabs(x) < 1e30; });
    };
    out = Mat4::identity();
    if (!node.matrix.empty()) {
      if (node.matrix.size() != 16) return where + "matrix does not have 16 numbers";
      if (!finite(node.matrix)) return where + "matrix is not finite";
      for (int col = 0; col < 4; ++col)  // glTF matrices are column-major, as Mat4
        for (int row = 0; row < 4; ++row) out(row, col) = Element(node.matrix[std::size_t(col * 4 + row)]);
      return {};
    }
    double t[3] = {0, 0, 0}, s[3] = {1, 1, 1}, q[4] = {0, 0, 0, 1};
    if (!node.translation.empty()) {
      if (node.translation.size() != 3 || !finite(node.translation)) return where + "invalid translation";
      for (int i = 0; i < 3; ++i) t[i] = node.translation[std::size_t(i)];
    }
    if (!node.scale.empty()) {
      if (node.scale.size() != 3 || !finite(node.scale)) return where + "invalid scale";
      for (int i = 0; i < 3; ++i) s[i] = node.scale[std::size_t(i)];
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
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) out(row, col) = Element(r[row][col] * s[col]);
      out(row, 3) = Element(t[row]);
    }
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
    if (std::size_t(b.material) >= model_.materials.size())
      return "material " + std::to_string(b.material) + " does not exist";
    const auto& m = model_.materials[std::size_t(b.material)];
    obj.material = detail::phongFromPbr(m);
    int texIndex = m.pbrMetallicRoughness.baseColorTexture.index;
    if (texIndex < 0) return {};
    if (std::size_t(texIndex) >= model_.textures.size())
      return "texture " + std::to_string(texIndex) + " does not exist";
    if (m.pbrMetallicRoughness.baseColorTexture.texCoord != 0) {
      warnOnce("material " + std::to_string(b.material) + ": base colour texture uses TEXCOORD_" +
               std::to_string(m.pbrMetallicRoughness.baseColorTexture.texCoord) +
               "; only TEXCOORD_0 is read, texture ignored");
      return {};
    }
    if (!b.hasTexCoords) {
      warnOnce("material " + std::to_string(b.material) +
               ": base colour texture on a primitive without TEXCOORD_0; ignored");
      return {};
    }
    int source = model_.textures[std::size_t(texIndex)].source;
    if (source < 0) return {};
    if (std::size_t(source) >= model_.images.size())
      return "texture " + std::to_string(texIndex) + " names image " + std::to_string(source) +
             ", which does not exist";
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
      detail::Range r;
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
    std::string e = reader_.floats(
        pos->second, 3,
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
      e = reader_.floats(nrm->second, 3,
                         {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT},
                         values, n);
      if (!e.empty()) return "NORMAL " + e;
      if (n != count) return "NORMAL has " + std::to_string(n) + " elements but POSITION has " + std::to_string(count);
      mesh.normals.resize(count);
      for (std::size_t i = 0; i < count; ++i) mesh.normals[i] = {values[3 * i], values[3 * i + 1], values[3 * i + 2]};
      hasNormals = true;
    }
    auto uv = prim.attributes.find("TEXCOORD_0");
    if (uv != prim.attributes.end()) {
      std::size_t n = 0;
      e = reader_.floats(
          uv->second, 2,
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
    mesh.indices = detail::toTriangleList(idx,
                                          mode == TINYGLTF_MODE_TRIANGLE_STRIP ? detail::Topology::Strip
                                          : mode == TINYGLTF_MODE_TRIANGLE_FAN ? detail::Topology::Fan
                                                                               : detail::Topology::List,
                                          warning);
    if (!warning.empty()) warnOnce(where + warning);
    if (mesh.indices.empty()) {
      warnOnce(where + "has no complete triangle; skipped");
      return {};
    }
    // A primitive without NORMAL is flat: "client implementations MUST calculate flat normals"
    // (glTF 2.0, 3.7.2.1), so each triangle gets corners of its own and their computed normal is
    // its face normal, also where the file shares a vertex between faces.
    if (!hasNormals) detail::unweldTriangles(mesh);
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
  detail::Reader reader_;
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
  if (size > kMaxGltfBytes) return fail("the file is larger than 1 GiB");
  const bool binary = size >= 4 && std::memcmp(bytes, "glTF", 4) == 0;
  std::size_t jsonBegin = 0, jsonSize = size;
  if (binary) {
    std::string e = detail::checkGlb(bytes, size, jsonBegin, jsonSize);
    if (!e.empty()) return fail(e);
  }
  const char* json = reinterpret_cast<const char*>(bytes + jsonBegin);
  if (detail::jsonTooDeep(json, jsonSize))
    return fail("JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  // fdphong's own reading of the JSON: required extensions, then every geometry field's type
  // (gltf_fields.cpp); the material fields are checked against it after tinygltf.
  auto doc = nlohmann::json::parse(json, json + jsonSize, nullptr, false);
  if (doc.is_discarded()) return fail("not valid JSON");
  if (std::string e = detail::checkRequiredExtensions(doc); !e.empty()) return fail(e);
  if (std::string e = detail::checkGeometryFields(doc); !e.empty()) return fail(e);
  // What the material check needs stays; embedded buffers and images (large base64 strings) go.
  doc.erase("buffers");
  if (auto images = doc.find("images"); images != doc.end())
    for (auto& image : *images) image.erase("uri");

  Scene scene;
  tinygltf::Model model;
  tinygltf::TinyGLTF parser;
  detail::GltfCallbacks callbacks{allowExternal, &scene.warnings};
  detail::installCallbacks(parser, callbacks);
  std::string err, warn;
  bool ok = binary ? parser.LoadBinaryFromMemory(&model, &err, &warn, bytes, unsigned(size), baseDir)
                   : parser.LoadASCIIFromString(&model, &err, &warn, json, unsigned(jsonSize), baseDir);
  if (!ok) return fail(err.empty() ? "tinygltf could not parse the file" : detail::trimMessage(err));
  if (!warn.empty()) scene.warnings.push_back(detail::trimMessage(warn));
  detail::checkAppearanceFields(doc, model, scene.warnings);
  GltfLoader loader(file, model, scene);
  std::string e = loader.run();
  if (!e.empty()) return fail(e);
  return scene;
}

}  // namespace

Result<Scene> loadGltf(const std::string& path) {
  return detail::loadModelFile(path, kMaxGltfBytes,
                               [&](const std::vector<unsigned char>& bytes, const std::string& folder) {
                                 return loadBytes(bytes.data(), bytes.size(), path, folder, true);
                               });
}

Result<Scene> loadGltfFromMemory(const void* bytes, std::size_t size, const std::string& name) {
  return detail::catchLoadErrors(
      name, [&] { return loadBytes(static_cast<const unsigned char*>(bytes), size, name, "", false); });
}

}  // namespace fdphong::io
