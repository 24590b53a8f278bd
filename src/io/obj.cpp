// Wavefront OBJ (+ MTL) through tinyobjloader. tinyobjloader tokenises; fdphong reads every
// number itself first (obj_numbers.cpp: complete, finite, positions kept in double), checks every
// index, value and face, triangulates polygons (ear clipping) and builds one SceneObject per
// (shape, material) pair, re-centred on its bounds with the offset in its transform
// (docs/loaders.md).
#include <fdphong/image_io.hpp>
#include <fdphong/io.hpp>

#include "load_util.hpp"
#include "obj_centres.hpp"
#include "obj_numbers.hpp"
#include "polygon.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace fdphong::io {
namespace {

constexpr std::uint64_t kMaxObjBytes = std::uint64_t(1) << 30;
constexpr std::uint64_t kMaxMtlBytes = std::uint64_t(64) << 20;

// Material libraries: only regular files next to the OBJ (or the text given for memory loads);
// never a device or FIFO that could hang the load.
class MtlReader : public tinyobj::MaterialReader {
 public:
  MtlReader(std::string baseDir, bool fromMemory, std::string text)
      : baseDir_(std::move(baseDir)), fromMemory_(fromMemory), text_(std::move(text)) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* matMap, std::string* warn, std::string* err) override {
    std::string content;
    if (fromMemory_) {
      if (text_.empty()) {
        missing.push_back("material library " + name + " is not available when loading from memory");
        return false;
      }
      content = text_;
    } else {
      std::filesystem::path p(name);
      if (p.is_relative()) p = std::filesystem::path(baseDir_) / p;
      std::vector<unsigned char> bytes;
      std::string why;
      if (!detail::readWholeFile(p.string(), bytes, kMaxMtlBytes, why)) {
        missing.push_back("material library " + name + " not loaded (" + why + "); default material used");
        return false;
      }
      content.assign(bytes.begin(), bytes.end());
    }
    std::istringstream in(content);
    tinyobj::LoadMtl(matMap, materials, &in, warn, err);
    return true;
  }

  std::vector<std::string> missing;

 private:
  std::string baseDir_;
  bool fromMemory_;
  std::string text_;
};

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) {
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
      if (!line.empty()) out.push_back(line);
    }
  return out;
}

float clampf(float v, float lo, float hi) {
  if (!std::isfinite(v)) return lo;
  return std::min(hi, std::max(lo, v));
}

Vec3 colour(const float* c) { return {clampf(c[0], 0, 1), clampf(c[1], 0, 1), clampf(c[2], 0, 1)}; }

// The documented MTL -> Phong mapping (docs/loaders.md, "Materials").
Material phongFromMtl(const tinyobj::material_t& m) {
  Material out;
  out.diffuse = colour(m.diffuse);
  out.specular = colour(m.specular);
  Vec3 ka = colour(m.ambient);
  out.ambient = (ka.x + ka.y + ka.z) > 0 ? ka * 0.1f : out.diffuse * 0.05f;
  out.shininess = clampf(m.shininess, 1.0f, 1024.0f);
  return out;
}

struct ObjectBuilder {
  MeshData mesh;  // positions are filled by recentre()
  std::vector<std::uint32_t> source;  // the file's vertex of each mesh vertex
  std::vector<std::uint32_t> corners;  // polygons (mesh vertex indices), one after another
  std::vector<std::uint32_t> sizes;  // corners of each polygon
  std::vector<std::uint8_t> fileNormal;  // 1 where the vertex's corner has `vn`
  bool anyTexCoords = false;
  std::unordered_map<std::uint64_t, std::uint32_t> remap;  // key: (v, vt, vn) packed
  std::unordered_map<std::uint64_t, std::uint32_t> smoothRemap;  // corners without vn, key: (v, vt, group) packed
};

// Re-centres one object on `centre`, its group's (obj_centres.hpp), in double: the positions
// become float(p - c), subtracted in double, and translation(c) is the transform. So a mesh 1e6
// units out keeps float precision relative to its group's size, transform * position is the file's
// position up to float rounding, and objects that share a position round it alike. Returns an
// error text, empty on success.
std::string recentre(ObjectBuilder& b, const std::vector<double>& filePositions, const std::array<float, 3>& centre,
                     Mat4& transform) {
  b.mesh.positions.resize(b.source.size());
  for (std::size_t i = 0; i < b.source.size(); ++i) {
    double d[3];
    for (int a = 0; a < 3; ++a) {
      d[a] = filePositions[3 * std::size_t(b.source[i]) + std::size_t(a)] - double(centre[a]);
      if (!(std::fabs(d[a]) <= double(FLT_MAX))) return "the object is larger than the float range";
    }
    b.mesh.positions[i] = {float(d[0]), float(d[1]), float(d[2])};
  }
  transform = translation(Vec3{centre[0], centre[1], centre[2]});
  return {};
}

// Each warning once, at most 100 of them (a broken file must not flood the host's log).
class WarnOnce {
 public:
  explicit WarnOnce(std::vector<std::string>& out) : out_(out) {}
  void operator()(const std::string& warning) {
    if (seen_.insert(warning).second && out_.size() < 100) out_.push_back(warning);
  }

 private:
  std::vector<std::string>& out_;
  std::set<std::string> seen_;
};

// What tinyobjloader read, beside fdphong's own reading of the numbers.
struct ObjFile {
  detail::ObjNumbers numbers;
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warnings;  // tinyobjloader's, one a line
  std::size_t vertexCount = 0, normalCount = 0, texCoordCount = 0;
};

// Reads `text` twice: fdphong's number check first, then tinyobjloader. Returns an error text
// naming the file, empty on success.
std::string parseObj(std::string& text, const std::string& file, MtlReader& mtl, ObjFile& out) {
  // A UTF-8 byte order mark (Windows tools write one) would hide the first line from
  // tinyobjloader: a first `v` line would be lost and every index after it shifted.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  if (text.empty()) return file + ": the file is empty";
  if (text.find('\0') != std::string::npos) return file + ": contains NUL bytes; not an OBJ text file";
  if (std::string e = detail::readObjNumbers(text, file, out.numbers); !e.empty()) return e;
  std::string err;
  std::istringstream in(text);
  if (!tinyobj::LoadObj(&out.attrib, &out.shapes, &out.materials, &out.warnings, &err, &in, &mtl,
                        /*triangulate=*/false)) {
    auto lines = splitLines(err);
    return file + ": " + (lines.empty() ? "tinyobjloader could not parse the file" : lines.front());
  }
  out.vertexCount = out.attrib.vertices.size() / 3;
  out.normalCount = out.attrib.normals.size() / 3;
  out.texCoordCount = out.attrib.texcoords.size() / 2;
  return {};
}

// The vertex data, validated once. Returns an error text, empty when it is usable.
std::string checkVertexData(const ObjFile& f) {
  const tinyobj::attrib_t& a = f.attrib;
  if (a.vertices.size() % 3 != 0 || a.normals.size() % 3 != 0 || a.texcoords.size() % 2 != 0)
    return "vertex arrays have an odd length";
  // Positions come from fdphong's own reading (double, exact); tinyobjloader's vertex i must be
  // the same i-th `v` line.
  if (f.numbers.positions.size() != a.vertices.size() || f.numbers.normalLines != f.normalCount ||
      f.numbers.texCoordLines != f.texCoordCount)
    return "tinyobjloader read " + std::to_string(f.vertexCount) + " vertices, " + std::to_string(f.normalCount) +
           " normals and " + std::to_string(f.texCoordCount) + " texture coordinates, fdphong " +
           std::to_string(f.numbers.positions.size() / 3) + ", " + std::to_string(f.numbers.normalLines) + " and " +
           std::to_string(f.numbers.texCoordLines);
  for (std::size_t i = 0; i < a.normals.size(); ++i)
    if (!std::isfinite(a.normals[i])) return "normal " + std::to_string(i / 3 + 1) + " is not finite (NaN or Inf)";
  for (std::size_t i = 0; i < a.texcoords.size(); ++i)
    if (!std::isfinite(a.texcoords[i]))
      return "texture coordinate " + std::to_string(i / 2 + 1) + " is not finite (NaN or Inf)";
  return {};
}

// Textures from map_Kd, loaded once per material, the first time an object needs one.
class MaterialTextures {
 public:
  MaterialTextures(const std::vector<tinyobj::material_t>& materials, const std::string& baseDir, Scene& scene,
                   WarnOnce& warn)
      : materials_(materials), baseDir_(baseDir), scene_(scene), warn_(warn), slots_(materials.size(), kNotLoaded) {}

  /// Index into Scene::textures, -1 when the material has none or it could not be loaded.
  int textureFor(int materialId) {
    if (materialId < 0 || std::size_t(materialId) >= materials_.size()) return -1;
    int& slot = slots_[std::size_t(materialId)];
    if (slot == kNotLoaded) slot = load(materials_[std::size_t(materialId)].diffuse_texname);
    return slot;
  }

 private:
  static constexpr int kNotLoaded = -2;

  int load(std::string tex) {
    std::replace(tex.begin(), tex.end(), '\\', '/');  // files written on Windows say .\\tex.jpg
    if (tex.empty()) return -1;
    if (baseDir_.empty()) {  // loading from memory: no files are read
      warn_("texture " + tex + " is not available when loading from memory; ignored");
      return -1;
    }
    std::filesystem::path p(tex);
    if (p.is_relative()) p = std::filesystem::path(baseDir_) / p;
    std::vector<unsigned char> bytes;
    std::string why;
    if (!detail::readWholeFile(p.string(), bytes, kMaxMtlBytes, why)) {
      warn_("texture " + tex + " not loaded (" + why + "); ignored");
      return -1;
    }
    auto image = decodeImage(bytes.data(), bytes.size(), p.string());
    if (!image) {
      warn_(image.error() + "; texture ignored");
      return -1;
    }
    scene_.textures.push_back(std::move(image.value()));
    return int(scene_.textures.size() - 1);
  }

  const std::vector<tinyobj::material_t>& materials_;
  std::string baseDir_;
  Scene& scene_;
  WarnOnce& warn_;
  std::vector<int> slots_;
};

// Every corner of face `face` (corners [first, first + count)) indexes existing data. Returns an
// error text, empty when they all do.
std::string checkFace(const ObjFile& f, const tinyobj::shape_t& shape, std::size_t face, std::size_t first,
                      std::size_t count) {
  auto outOfRange = [&](const char* what, int index, std::size_t available) {
    return "face " + std::to_string(face + 1) + " of shape '" + shape.name + "' uses " + what + " " +
           std::to_string(index + 1) + ", out of range (the file has " + std::to_string(available) + ")";
  };
  for (std::size_t c = first; c < first + count; ++c) {
    const tinyobj::index_t& ix = shape.mesh.indices[c];
    if (ix.vertex_index < 0 || std::size_t(ix.vertex_index) >= f.vertexCount)
      return outOfRange("vertex", ix.vertex_index, f.vertexCount);
    if (ix.normal_index >= 0 && std::size_t(ix.normal_index) >= f.normalCount)
      return outOfRange("normal", ix.normal_index, f.normalCount);
    if (ix.texcoord_index >= 0 && std::size_t(ix.texcoord_index) >= f.texCoordCount)
      return outOfRange("texture coordinate", ix.texcoord_index, f.texCoordCount);
    if (ix.normal_index < -1 || ix.texcoord_index < -1)
      return "face " + std::to_string(face + 1) + " has an invalid relative index";
  }
  return {};
}

// The object's vertex for one (v, vt, vn) corner of a face in smoothing group `smoothing`: an
// existing one when the same triple was seen, else a new vertex with the file's normal and texture
// coordinate. A corner without `vn` gets its normal computed (detail::finishNormals) from the faces
// that share its vertex, so the smoothing group decides which faces those are, as the format
// defines it: in group 0 (no `s`, `s 0`, `s off`) none, the face is flat and its corners are its own;
// in group g > 0 the faces of g at that (v, vt).
std::uint32_t addCorner(ObjectBuilder& b, const tinyobj::index_t& ix, unsigned smoothing,
                        const tinyobj::attrib_t& attrib) {
  const bool computed = ix.normal_index < 0;
  std::uint64_t key = (std::uint64_t(std::uint32_t(ix.vertex_index)) << 40) ^
                      (std::uint64_t(std::uint32_t(ix.texcoord_index + 1)) << 20) ^
                      std::uint64_t(computed ? smoothing : std::uint32_t(ix.normal_index + 1));
  // The packing is exact below 2^20 normals/texcoords/groups and 2^24 vertices; beyond that a full
  // comparison would be needed, so fall back to never merging.
  bool exact = ix.texcoord_index + 1 < (1 << 20) && ix.vertex_index < (1 << 24) &&
               (computed ? smoothing > 0 && smoothing < (1u << 20) : ix.normal_index + 1 < (1 << 20));
  auto& remap = computed ? b.smoothRemap : b.remap;
  if (auto it = exact ? remap.find(key) : remap.end(); it != remap.end()) return it->second;
  const std::uint32_t vi = std::uint32_t(b.source.size());
  b.source.push_back(std::uint32_t(ix.vertex_index));
  if (ix.normal_index >= 0) {
    std::size_t n = std::size_t(ix.normal_index);
    b.mesh.normals.push_back({attrib.normals[3 * n], attrib.normals[3 * n + 1], attrib.normals[3 * n + 2]});
    b.fileNormal.push_back(1);
  } else {
    b.mesh.normals.push_back({0, 0, 0});
    b.fileNormal.push_back(0);
  }
  if (ix.texcoord_index >= 0) {
    std::size_t t = std::size_t(ix.texcoord_index);
    // OBJ puts v = 0 at the bottom of the image; fdphong (like glTF) at the top row.
    b.mesh.texCoords.push_back({attrib.texcoords[2 * t], 1.0f - attrib.texcoords[2 * t + 1]});
    b.anyTexCoords = true;
  } else {
    b.mesh.texCoords.push_back({0, 0});
  }
  if (exact) remap.emplace(key, vi);
  return vi;
}

// Sorts the faces of one shape into one builder per material. Returns an error text naming the
// shape, empty on success.
std::string groupFaces(const ObjFile& f, const tinyobj::shape_t& shape, std::map<int, ObjectBuilder>& byMaterial,
                       WarnOnce& warn) {
  const tinyobj::mesh_t& m = shape.mesh;
  std::size_t total = 0;
  for (unsigned char k : m.num_face_vertices) total += k;
  if (total != m.indices.size() || m.material_ids.size() != m.num_face_vertices.size())
    return "shape " + shape.name + ": a face has more than 255 vertices";
  if (m.smoothing_group_ids.size() != m.num_face_vertices.size())
    return "shape " + shape.name + ": tinyobjloader gave " + std::to_string(m.smoothing_group_ids.size()) +
           " smoothing groups for " + std::to_string(m.num_face_vertices.size()) + " faces";
  std::size_t corner = 0;
  for (std::size_t face = 0; face < m.num_face_vertices.size(); ++face) {
    const std::size_t k = m.num_face_vertices[face];
    if (std::string e = checkFace(f, shape, face, corner, k); !e.empty()) return e;
    if (k < 3) {
      warn("faces with fewer than 3 vertices are skipped");
      corner += k;
      continue;
    }
    int materialId = m.material_ids[face];
    if (materialId < -1 || materialId >= int(f.materials.size())) materialId = -1;
    ObjectBuilder& b = byMaterial[materialId];
    for (std::size_t c = 0; c < k; ++c, ++corner)
      b.corners.push_back(addCorner(b, m.indices[corner], m.smoothing_group_ids[face], f.attrib));
    b.sizes.push_back(std::uint32_t(k));
  }
  return {};
}

// Turns one builder into a SceneObject: re-centred, triangulated, normals finished, validated.
// Returns an error text; `obj.mesh` is left without indices when the object has no triangles.
std::string buildObject(ObjectBuilder& b, const ObjFile& f, const std::string& shapeName,
                        const std::array<float, 3>& centre, SceneObject& obj, WarnOnce& warn) {
  if (std::string e = recentre(b, f.numbers.positions, centre, obj.transform); !e.empty())
    return "shape '" + shapeName + "': " + e;
  // Triangulated relative to the centre, where float resolves the polygon's own size.
  std::vector<std::uint32_t> poly;
  for (std::size_t i = 0, at = 0; i < b.sizes.size(); at += b.sizes[i], ++i) {
    poly.assign(b.corners.begin() + std::ptrdiff_t(at), b.corners.begin() + std::ptrdiff_t(at + b.sizes[i]));
    triangulatePolygon(b.mesh.positions, poly, b.mesh.indices);
  }
  if (b.mesh.indices.empty()) return {};
  if (!b.anyTexCoords) b.mesh.texCoords.clear();
  // Corners without `vn` hold (0, 0, 0), which finishNormals replaces by the computed normal as it
  // does a zero-length file normal: where some corners have `vn`, those keep theirs, and the warning
  // counts only the file's own zero-length ones.
  const bool anyNormals = std::find(b.fileNormal.begin(), b.fileNormal.end(), 1) != b.fileNormal.end();
  std::string fixed = detail::finishNormals(b.mesh, anyNormals, &b.fileNormal);
  if (!fixed.empty()) warn("shape '" + shapeName + "': " + fixed);
  if (Status valid = b.mesh.validate(); !valid) return valid.error();
  obj.mesh = std::move(b.mesh);
  return {};
}

// The objects of one shape (one per material its faces use), appended to the scene.
std::string addShape(const ObjFile& f, std::size_t s, const std::array<float, 3>& centre, Scene& scene,
                     MaterialTextures& textures, WarnOnce& warn) {
  const tinyobj::shape_t& shape = f.shapes[s];
  std::map<int, ObjectBuilder> byMaterial;
  if (std::string e = groupFaces(f, shape, byMaterial, warn); !e.empty()) return e;
  for (auto& [materialId, b] : byMaterial) {
    SceneObject obj;
    if (std::string e = buildObject(b, f, shape.name, centre, obj, warn); !e.empty()) return e;
    if (obj.mesh.indices.empty()) continue;
    obj.name = shape.name.empty() ? "shape " + std::to_string(s) : shape.name;
    if (materialId >= 0) {
      const tinyobj::material_t& material = f.materials[std::size_t(materialId)];
      obj.material = phongFromMtl(material);
      obj.name += " (" + material.name + ")";
      if (!obj.mesh.texCoords.empty()) obj.textureIndex = textures.textureFor(materialId);
    }
    scene.objects.push_back(std::move(obj));
  }
  return {};
}

Result<Scene> loadText(std::string text, const std::string& file, MtlReader& mtl, const std::string& baseDir) {
  ObjFile f;
  if (std::string e = parseObj(text, file, mtl, f); !e.empty()) return Error{e};
  Scene scene;
  WarnOnce warn(scene.warnings);
  for (auto& m : mtl.missing) warn(m);
  for (auto& l : splitLines(f.warnings))
    if (l.find("not found in a path") == std::string::npos) warn(l);  // MtlReader said it better
  if (std::string e = checkVertexData(f); !e.empty()) return Error{file + ": " + e};
  MaterialTextures textures(f.materials, baseDir, scene, warn);
  std::size_t lineShapes = 0, pointShapes = 0;
  std::vector<std::vector<std::uint32_t>> shapeVertices(f.shapes.size());
  for (std::size_t s = 0; s < f.shapes.size(); ++s)
    for (const tinyobj::index_t& ix : f.shapes[s].mesh.indices)
      if (ix.vertex_index >= 0) shapeVertices[s].push_back(std::uint32_t(ix.vertex_index));
  const std::vector<std::array<float, 3>> centres = detail::sharedCentres(f.numbers.positions, shapeVertices);
  for (std::size_t s = 0; s < f.shapes.size(); ++s) {
    if (!f.shapes[s].lines.indices.empty()) ++lineShapes;
    if (!f.shapes[s].points.indices.empty()) ++pointShapes;
    if (std::string e = addShape(f, s, centres[s], scene, textures, warn); !e.empty()) return Error{file + ": " + e};
  }
  if (lineShapes) warn("lines are skipped (fdphong draws triangles)");
  if (pointShapes) warn("points are skipped (fdphong draws triangles)");
  if (scene.objects.empty()) return Error{file + ": contains no faces to show"};
  markSharedEdges(scene);
  scene.computeBounds();
  return scene;
}

}  // namespace

Result<Scene> loadObj(const std::string& path) {
  return detail::loadModelFile(path, kMaxObjBytes,
                               [&](const std::vector<unsigned char>& bytes, const std::string& folder) {
                                 const std::string base = folder.empty() ? "." : folder;
                                 MtlReader mtl(base, false, {});
                                 return loadText(std::string(bytes.begin(), bytes.end()), path, mtl, base);
                               });
}

Result<Scene> loadObjFromMemory(const void* bytes, std::size_t size, const std::string& name,
                                const std::string& mtlText) {
  return detail::catchLoadErrors(name, [&]() -> Result<Scene> {
    if (!bytes && size) return Error{name + ": no data"};
    MtlReader mtl({}, true, mtlText);
    return loadText(std::string(static_cast<const char*>(bytes), size), name, mtl, {});
  });
}

}  // namespace fdphong::io
