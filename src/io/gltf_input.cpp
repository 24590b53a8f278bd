// What happens before and around tinygltf's parse: the GLB container and JSON checks, and the
// file and image callbacks tinygltf calls.
#include "gltf_input.hpp"

#include <fdphong/image_io.hpp>

#include "load_util.hpp"

#include <filesystem>
#include <set>

namespace fdphong::io::detail {
namespace {

// Required extensions the loader handles: quantized attributes are read through the generic,
// normalisation-aware accessor path.
const std::set<std::string> kSupportedRequired = {"KHR_mesh_quantization"};

bool fsFileExists(const std::string& path, void* user) {
  auto* ctx = static_cast<GltfCallbacks*>(user);
  if (!ctx->allowExternal) return false;
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string fsExpand(const std::string& path, void*) { return path; }  // no shell expansion, ever

bool fsRead(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* ctx = static_cast<GltfCallbacks*>(user);
  if (!ctx->allowExternal) {
    if (err) *err += "external file '" + path + "' cannot be read when loading from memory\n";
    return false;
  }
  std::string why;
  if (!detail::readWholeFile(path, *out, kMaxGltfBytes, why)) {
    if (err) *err += why + "\n";
    return false;
  }
  return true;
}

bool fsWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not supported\n";
  return false;
}

// tinygltf calls this for every image. For an image in a buffer view (image->bufferView != -1)
// tinygltf does not check the view against its buffer, so the bytes are NOT touched here: those
// images are decoded after parsing, from a range fdphong validated itself.
bool loadImageCallback(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                       const unsigned char* bytes, int size, void* user) {
  auto* ctx = static_cast<GltfCallbacks*>(user);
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

std::uint32_t readU32(const unsigned char* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
}

}  // namespace

void installCallbacks(tinygltf::TinyGLTF& parser, GltfCallbacks& context) {
  parser.SetFsCallbacks(tinygltf::FsCallbacks{&fsFileExists, &fsExpand, &fsRead, &fsWrite, &context});
  parser.SetImageLoader(&loadImageCallback, &context);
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
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"')
      inString = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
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

bool isSupportedRequiredExtension(const std::string& name) { return kSupportedRequired.count(name) != 0; }

// Reads "extensionsRequired" before tinygltf parses (tinygltf would otherwise fail first on the
// accessors a compression extension leaves without buffer views, with a less helpful message).
std::string checkRequiredExtensions(const nlohmann::json& json) {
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

}  // namespace fdphong::io::detail
