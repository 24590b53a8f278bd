#include "gltf_fields.hpp"

#include <climits>
#include <cstdint>
#include <functional>
#include <utility>

namespace fdphong::io::detail {
namespace {

using json = nlohmann::json;

constexpr std::size_t kMaxWarnings = 100;  // as the loader's own warnOnce

// A JSON value as it appears in the file, cut short when long.
std::string show(const json& v) {
  std::string s = v.dump();
  return s.size() > 48 ? s.substr(0, 45) + "..." : s;
}

// What tinygltf reads as an int (GetInt: integer JSON numbers, cast to int) restricted to what is
// an index: 0..INT_MAX. 1.0, "1", -1 and 2^32 (which tinygltf would turn into 0) are not.
bool isIndex(const json& v) { return v.is_number_unsigned() && v.get<std::uint64_t>() <= std::uint64_t(INT_MAX); }
// What tinygltf reads as size_t (ParseUnsignedProperty): a non-negative integer.
bool isSize(const json& v) { return v.is_number_unsigned(); }

const json* member(const json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

std::string item(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string count(std::size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

class Geometry {
 public:
  explicit Geometry(const json& doc) : doc_(doc) {}

  std::string run() {
    for (const char* name :
         {"scenes", "nodes", "meshes", "accessors", "bufferViews", "buffers", "materials", "textures", "images"}) {
      const json* list = member(doc_, name);
      if (!list) continue;
      if (!list->is_array()) {
        bad(name, *list, "an array");
        return error_;
      }
      for (std::size_t i = 0; i < list->size(); ++i)
        if (!(*list)[i].is_object()) {
          bad(item(name, i), (*list)[i], "an object");
          return error_;
        }
    }
    if (const json* s = member(doc_, "scene"); s && !isIndex(*s)) {
      bad("scene", *s, "a scene index");
      return error_;
    }
    if (!each("scenes", [&](const json& o, const std::string& p) { return indexList(o, p, "nodes", "a node index"); }))
      return error_;
    if (!each("nodes", [&](const json& o, const std::string& p) { return node(o, p); })) return error_;
    if (!each("meshes", [&](const json& o, const std::string& p) { return mesh(o, p); })) return error_;
    if (!each("accessors", [&](const json& o, const std::string& p) { return accessor(o, p); })) return error_;
    if (!each("bufferViews", [&](const json& o, const std::string& p) {
          return index(o, p, "buffer", "a buffer index") && size(o, p, "byteOffset", "a byte offset") &&
                 size(o, p, "byteLength", "a byte length") && size(o, p, "byteStride", "a byte stride");
        }))
      return error_;
    each("buffers", [&](const json& o, const std::string& p) {
      return size(o, p, "byteLength", "a byte length") && string(o, p, "uri");
    });
    return error_;
  }

 private:
  bool bad(const std::string& path, const json& v, const std::string& what) {
    if (error_.empty()) error_ = path + ": " + show(v) + " is not " + what;
    return false;
  }
  bool missing(const std::string& path, const char* what) {
    if (error_.empty()) error_ = path + ": has no " + what;
    return false;
  }

  bool each(const char* name, const std::function<bool(const json&, const std::string&)>& check) {
    const json* list = member(doc_, name);
    if (!list) return true;
    for (std::size_t i = 0; i < list->size(); ++i)
      if (!check((*list)[i], item(name, i))) return false;
    return true;
  }

  // Optional fields: absent is fine, present must have the type.
  bool index(const json& o, const std::string& p, const char* key, const char* what) {
    const json* v = member(o, key);
    return !v || isIndex(*v) || bad(p + "." + key, *v, what);
  }
  bool size(const json& o, const std::string& p, const char* key, const char* what) {
    const json* v = member(o, key);
    return !v || isSize(*v) || bad(p + "." + key, *v, what);
  }
  bool boolean(const json& o, const std::string& p, const char* key) {
    const json* v = member(o, key);
    return !v || v->is_boolean() || bad(p + "." + key, *v, "a boolean");
  }
  bool string(const json& o, const std::string& p, const char* key) {
    const json* v = member(o, key);
    return !v || v->is_string() || bad(p + "." + key, *v, "a string");
  }
  bool numbers(const json& o, const std::string& p, const char* key, std::size_t n) {
    const json* v = member(o, key);
    if (!v) return true;
    bool ok = v->is_array() && v->size() == n;
    for (std::size_t i = 0; ok && i < n; ++i) ok = (*v)[i].is_number();
    return ok || bad(p + "." + key, *v, "an array of " + std::to_string(n) + " numbers");
  }
  bool indexList(const json& o, const std::string& p, const char* key, const char* what) {
    const json* v = member(o, key);
    if (!v) return true;
    if (!v->is_array()) return bad(p + "." + key, *v, "an array");
    for (std::size_t i = 0; i < v->size(); ++i)
      if (!isIndex((*v)[i])) return bad(item(p + "." + key, i), (*v)[i], what);
    return true;
  }

  bool node(const json& o, const std::string& p) {
    return index(o, p, "mesh", "a mesh index") && indexList(o, p, "children", "a node index") &&
           numbers(o, p, "matrix", 16) && numbers(o, p, "translation", 3) && numbers(o, p, "rotation", 4) &&
           numbers(o, p, "scale", 3);
  }

  bool mesh(const json& o, const std::string& p) {
    const json* prims = member(o, "primitives");
    if (!prims) return missing(p, "primitives");
    if (!prims->is_array()) return bad(p + ".primitives", *prims, "an array");
    for (std::size_t i = 0; i < prims->size(); ++i) {
      const json& prim = (*prims)[i];
      const std::string pp = item(p + ".primitives", i);
      if (!prim.is_object()) return bad(pp, prim, "an object");
      const json* attributes = member(prim, "attributes");
      if (!attributes) return missing(pp, "attributes");
      if (!attributes->is_object()) return bad(pp + ".attributes", *attributes, "an object");
      for (auto it = attributes->begin(); it != attributes->end(); ++it)
        if (!isIndex(it.value())) return bad(pp + ".attributes." + it.key(), it.value(), "an accessor index");
      if (!index(prim, pp, "indices", "an accessor index")) return false;
      const json* mode = member(prim, "mode");
      if (mode && !(isIndex(*mode) && mode->get<std::uint64_t>() <= 6))
        return bad(pp + ".mode", *mode, "a primitive mode (an integer 0..6)");
    }
    return true;
  }

  bool accessor(const json& o, const std::string& p) {
    if (!(index(o, p, "bufferView", "a buffer view index") && size(o, p, "byteOffset", "a byte offset") &&
          boolean(o, p, "normalized") && size(o, p, "componentType", "a component type") &&
          size(o, p, "count", "a count") && string(o, p, "type")))
      return false;
    const json* sparse = member(o, "sparse");
    if (!sparse) return true;
    const std::string sp = p + ".sparse";
    if (!sparse->is_object()) return bad(sp, *sparse, "an object");
    if (!index(*sparse, sp, "count", "a count")) return false;
    for (const char* part : {"indices", "values"}) {
      const json* v = member(*sparse, part);
      if (!v) continue;  // tinygltf refuses a sparse accessor without them
      const std::string vp = sp + "." + part;
      if (!v->is_object()) return bad(vp, *v, "an object");
      if (!index(*v, vp, "bufferView", "a buffer view index") || !index(*v, vp, "byteOffset", "a byte offset"))
        return false;
      if (std::string(part) == "indices" && !index(*v, vp, "componentType", "a component type")) return false;
    }
    return true;
  }

  const json& doc_;
  std::string error_;
};

class Appearance {
 public:
  Appearance(const json& doc, tinygltf::Model& model, std::vector<std::string>& warnings)
      : doc_(doc), model_(model), warnings_(warnings) {}

  void run() {
    primitiveMaterials();
    textureSources();
    materials();
  }

 private:
  void say(const std::string& text) {
    if (warnings_.size() < kMaxWarnings) warnings_.push_back(text);
  }
  void warn(const std::string& path, const json& v, const std::string& what, const std::string& consequence) {
    say(path + ": " + show(v) + " is not " + what + "; " + consequence);
  }
  // The JSON array `name` when tinygltf kept one entry per element (so index i is the model's i).
  const json* list(const char* name, std::size_t modelSize) {
    const json* l = member(doc_, name);
    return l && l->is_array() && l->size() == modelSize ? l : nullptr;
  }
  // " (the file has 3 textures)" for an index that is an integer but out of range.
  static std::string range(const json& v, std::size_t n, const char* noun) {
    return isIndex(v) ? " (the file has " + count(n, noun) + ")" : "";
  }

  void primitiveMaterials() {
    const json* meshes = list("meshes", model_.meshes.size());
    if (!meshes) return;
    for (std::size_t m = 0; m < meshes->size(); ++m) {
      const json* prims = member((*meshes)[m], "primitives");
      auto& modelPrims = model_.meshes[m].primitives;
      if (!prims || !prims->is_array() || prims->size() != modelPrims.size()) continue;
      for (std::size_t p = 0; p < prims->size(); ++p) {
        const json* mat = member((*prims)[p], "material");
        if (!mat || (isIndex(*mat) && mat->get<std::size_t>() < model_.materials.size())) continue;
        warn(item(item("meshes", m) + ".primitives", p) + ".material", *mat,
             "a material index" + range(*mat, model_.materials.size(), "material"), "the default material is used");
        modelPrims[p].material = -1;
      }
    }
  }

  void textureSources() {
    const json* textures = list("textures", model_.textures.size());
    if (!textures) return;
    for (std::size_t t = 0; t < textures->size(); ++t) {
      const json* source = member((*textures)[t], "source");
      if (!source || (isIndex(*source) && source->get<std::size_t>() < model_.images.size())) continue;
      warn(item("textures", t) + ".source", *source, "an image index" + range(*source, model_.images.size(), "image"),
           "the texture is ignored");
      model_.textures[t].source = -1;
    }
  }

  // A textureInfo object. `drawn`: the base colour texture, the one fdphong uses; the others are
  // checked so a broken file is named, but fdphong does not draw them. `extra` is "scale" or
  // "strength" (a number) or null. Sets index to -1 when the texture cannot be used.
  void textureInfo(const json& t, const std::string& p, bool drawn, const char* extra, int& index, int& texCoord) {
    const std::string ignored = drawn ? "the texture is ignored" : "ignored (fdphong does not draw this texture)";
    index = -1;
    texCoord = 0;
    if (!t.is_object()) return warn(p, t, "an object", ignored);
    if (const json* e = extra ? member(t, extra) : nullptr; e && !e->is_number())
      warn(p + "." + extra, *e, "a number", "ignored");
    const json* i = member(t, "index");
    if (!i) return say(p + ": has no index; " + ignored);
    if (!isIndex(*i) || i->get<std::size_t>() >= model_.textures.size())
      return warn(p + ".index", *i, "a texture index" + range(*i, model_.textures.size(), "texture"), ignored);
    if (const json* c = member(t, "texCoord")) {
      if (!isIndex(*c)) return warn(p + ".texCoord", *c, "a texture coordinate set (a non-negative integer)", ignored);
      texCoord = c->get<int>();
    }
    index = i->get<int>();
  }

  // metallicFactor, roughnessFactor, baseColorFactor[k]: numbers in 0..1 (`out` holds the
  // default, 0 or 1, on entry).
  void factor(const json& v, const std::string& p, double& out) {
    if (!v.is_number())
      return warn(p, v, "a number", std::string("the default ") + (out == 0 ? "0" : "1") + " is used");
    double x = v.get<double>();
    if (x < 0 || x > 1) say(p + ": " + show(v) + " is outside 0..1; clamped to " + (x < 0 ? "0" : "1"));
    out = x;
  }

  // pbrMetallicRoughness, read again from the JSON: tinygltf skips everything after a
  // baseColorFactor of the wrong length, and drops wrongly typed values without a word.
  void pbr(const json& o, const std::string& p, tinygltf::PbrMetallicRoughness& out) {
    if (const json* f = member(o, "baseColorFactor")) {
      bool ok = f->is_array() && f->size() == 4;
      for (std::size_t k = 0; ok && k < 4; ++k) ok = (*f)[k].is_number();
      if (!ok) {
        warn(p + ".baseColorFactor", *f, "an array of 4 numbers", "the default [1,1,1,1] is used");
      } else {
        for (std::size_t k = 0; k < 4; ++k) {
          double x = (*f)[k].get<double>();
          if (k < 3) factor((*f)[k], item(p + ".baseColorFactor", k), x);  // alpha: not used
          out.baseColorFactor[k] = x;
        }
      }
    }
    if (const json* v = member(o, "metallicFactor")) factor(*v, p + ".metallicFactor", out.metallicFactor);
    if (const json* v = member(o, "roughnessFactor")) factor(*v, p + ".roughnessFactor", out.roughnessFactor);
    if (const json* t = member(o, "baseColorTexture"))
      textureInfo(*t, p + ".baseColorTexture", true, nullptr, out.baseColorTexture.index,
                  out.baseColorTexture.texCoord);
    int unusedIndex = -1, unusedSet = 0;
    if (const json* t = member(o, "metallicRoughnessTexture"))
      textureInfo(*t, p + ".metallicRoughnessTexture", false, nullptr, unusedIndex, unusedSet);
  }

  void materials() {
    const json* entries = list("materials", model_.materials.size());
    if (!entries) return;
    for (std::size_t i = 0; i < entries->size(); ++i) {
      const json& m = (*entries)[i];
      const std::string p = item("materials", i);
      tinygltf::Material& out = model_.materials[i];
      tinygltf::PbrMetallicRoughness used;  // the glTF defaults
      if (const json* o = member(m, "pbrMetallicRoughness")) {
        if (o->is_object())
          pbr(*o, p + ".pbrMetallicRoughness", used);
        else
          warn(p + ".pbrMetallicRoughness", *o, "an object",
               "the glTF defaults are used (base colour 1, metallic 1, roughness 1, no texture)");
      }
      out.pbrMetallicRoughness.baseColorFactor = used.baseColorFactor;
      out.pbrMetallicRoughness.metallicFactor = used.metallicFactor;
      out.pbrMetallicRoughness.roughnessFactor = used.roughnessFactor;
      out.pbrMetallicRoughness.baseColorTexture.index = used.baseColorTexture.index;
      out.pbrMetallicRoughness.baseColorTexture.texCoord = used.baseColorTexture.texCoord;
      out.doubleSided = false;
      if (const json* d = member(m, "doubleSided")) {
        if (d->is_boolean())
          out.doubleSided = d->get<bool>();
        else
          warn(p + ".doubleSided", *d, "a boolean", "false (one-sided) is used");
      }
      int unusedIndex = -1, unusedSet = 0;
      static const std::pair<const char*, const char*> others[] = {
          {"normalTexture", "scale"}, {"occlusionTexture", "strength"}, {"emissiveTexture", nullptr}};
      for (const auto& [key, extra] : others)
        if (const json* t = member(m, key)) textureInfo(*t, p + "." + key, false, extra, unusedIndex, unusedSet);
    }
  }

  const json& doc_;
  tinygltf::Model& model_;
  std::vector<std::string>& warnings_;
};

}  // namespace

std::string checkGeometryFields(const nlohmann::json& doc) { return Geometry(doc).run(); }

void checkAppearanceFields(const nlohmann::json& doc, tinygltf::Model& model, std::vector<std::string>& warnings) {
  Appearance(doc, model, warnings).run();
}

}  // namespace fdphong::io::detail
