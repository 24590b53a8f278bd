// Minimal glTF / OBJ / MTL writers for fdphong-assetgen and the tests (one mesh, one material).
#include <fdphong/io.hpp>

#include <nlohmann/json.hpp>

#include <cstring>
#include <iomanip>
#include <sstream>
#include <utility>

namespace fdphong::io {
namespace {

std::string base64(const std::vector<unsigned char>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < data.size(); i += 3) {
    std::uint32_t v = std::uint32_t(data[i]) << 16;
    if (i + 1 < data.size()) v |= std::uint32_t(data[i + 1]) << 8;
    if (i + 2 < data.size()) v |= data[i + 2];
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < data.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < data.size() ? table[v & 63] : '=';
  }
  return out;
}

void append(std::vector<unsigned char>& bin, const void* data, std::size_t size) {
  auto* p = static_cast<const unsigned char*>(data);
  bin.insert(bin.end(), p, p + size);
  while (bin.size() % 4) bin.push_back(0);
}

void put32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
}

// The GLB container: header, the JSON chunk (space-padded to 4 bytes), the BIN chunk.
std::vector<unsigned char> glbContainer(std::string json, const std::vector<unsigned char>& bin) {
  while (json.size() % 4) json += ' ';
  std::vector<unsigned char> out;
  const std::uint32_t total = std::uint32_t(12 + 8 + json.size() + 8 + bin.size());
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  put32(out, 2);
  put32(out, total);
  put32(out, std::uint32_t(json.size()));
  put32(out, 0x4E4F534Au);
  out.insert(out.end(), json.begin(), json.end());
  put32(out, std::uint32_t(bin.size()));
  put32(out, 0x004E4942u);
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

}  // namespace

std::string dataUri(const std::vector<unsigned char>& bytes, const std::string& mediaType) {
  return "data:" + mediaType + ";base64," + base64(bytes);
}

std::vector<unsigned char> encodeGltf(const MeshData& mesh, const GltfWriteOptions& options) {
  using nlohmann::json;
  std::vector<unsigned char> bin;
  json views = json::array(), accessors = json::array(), attributes = json::object();
  auto addView = [&](const void* data, std::size_t size, int target) {
    std::size_t offset = bin.size();
    append(bin, data, size);
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}, {"target", target}});
    return int(views.size() - 1);
  };
  Vec3 lo = mesh.positions.empty() ? Vec3{} : mesh.positions[0], hi = lo;
  for (auto& p : mesh.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  int v = addView(mesh.positions.data(), mesh.positions.size() * sizeof(Vec3), 34962);
  accessors.push_back({{"bufferView", v},
                       {"componentType", 5126},
                       {"count", mesh.positions.size()},
                       {"type", "VEC3"},
                       {"min", {lo.x, lo.y, lo.z}},
                       {"max", {hi.x, hi.y, hi.z}}});
  attributes["POSITION"] = int(accessors.size() - 1);
  if (!mesh.normals.empty()) {
    v = addView(mesh.normals.data(), mesh.normals.size() * sizeof(Vec3), 34962);
    accessors.push_back({{"bufferView", v}, {"componentType", 5126}, {"count", mesh.normals.size()}, {"type", "VEC3"}});
    attributes["NORMAL"] = int(accessors.size() - 1);
  }
  if (!mesh.texCoords.empty()) {
    v = addView(mesh.texCoords.data(), mesh.texCoords.size() * sizeof(Vec2), 34962);
    accessors.push_back(
        {{"bufferView", v}, {"componentType", 5126}, {"count", mesh.texCoords.size()}, {"type", "VEC2"}});
    attributes["TEXCOORD_0"] = int(accessors.size() - 1);
  }
  v = addView(mesh.indices.data(), mesh.indices.size() * 4, 34963);
  accessors.push_back({{"bufferView", v}, {"componentType", 5125}, {"count", mesh.indices.size()}, {"type", "SCALAR"}});
  int indexAccessor = int(accessors.size() - 1);

  json buffer = {{"byteLength", bin.size()}};
  if (!options.binary) buffer["uri"] = dataUri(bin);
  json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "fdphong-assetgen"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}, {"name", options.name}}}},
      {"meshes",
       {{{"name", options.name},
         {"primitives", {{{"attributes", attributes}, {"indices", indexAccessor}, {"material", 0}, {"mode", 4}}}}}}},
      {"materials",
       {{{"name", options.name + "-material"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {options.baseColour.x, options.baseColour.y, options.baseColour.z, 1.0}},
           {"metallicFactor", options.metallic},
           {"roughnessFactor", options.roughness}}}}}},
      {"buffers", {buffer}},
      {"bufferViews", views},
      {"accessors", accessors}};
  std::string text = doc.dump();
  if (!options.binary) return std::vector<unsigned char>(text.begin(), text.end());
  return glbContainer(std::move(text), bin);
}

std::string encodeObj(const MeshData& mesh, const std::string& mtlFile, const std::string& materialName) {
  std::ostringstream out;
  out << std::setprecision(7);
  out << "# written by fdphong-assetgen\n";
  if (!mtlFile.empty()) out << "mtllib " << mtlFile << "\n";
  for (auto& p : mesh.positions) out << "v " << p.x << ' ' << p.y << ' ' << p.z << "\n";
  for (auto& t : mesh.texCoords) out << "vt " << t.x << ' ' << 1.0f - t.y << "\n";
  for (auto& n : mesh.normals) out << "vn " << n.x << ' ' << n.y << ' ' << n.z << "\n";
  if (!mtlFile.empty()) out << "usemtl " << materialName << "\n";
  const bool uv = !mesh.texCoords.empty(), nrm = !mesh.normals.empty();
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    out << 'f';
    for (int c = 0; c < 3; ++c) {
      std::uint32_t k = mesh.indices[i + std::size_t(c)] + 1;
      out << ' ' << k;
      if (uv || nrm) out << '/';
      if (uv) out << k;
      if (nrm) out << '/' << k;
    }
    out << "\n";
  }
  return out.str();
}

std::string encodeMtl(const std::string& materialName, const Material& m) {
  std::ostringstream out;
  out << std::setprecision(6);
  out << "# written by fdphong-assetgen\nnewmtl " << materialName << "\n";
  out << "Ka " << m.ambient.x * 10 << ' ' << m.ambient.y * 10 << ' ' << m.ambient.z * 10 << "\n";
  out << "Kd " << m.diffuse.x << ' ' << m.diffuse.y << ' ' << m.diffuse.z << "\n";
  out << "Ks " << m.specular.x << ' ' << m.specular.y << ' ' << m.specular.z << "\n";
  out << "Ns " << m.shininess << "\n";
  return out.str();
}

}  // namespace fdphong::io
