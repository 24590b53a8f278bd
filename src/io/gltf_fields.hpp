// src/io/gltf_fields.hpp: the glTF loader's own check of the JSON fields fdphong reads (private to
// src/io).
//
// tinygltf drops an optional field whose JSON type is wrong (a string where a number belongs, a
// number where an array belongs) and keeps the default instead, without a message fdphong sees;
// a wrong baseColorFactor even makes it skip the rest of pbrMetallicRoughness, and a primitive
// whose attributes are not integers is dropped, shifting the indices after it. So fdphong reads
// the raw JSON itself, with JSON paths in every message:
// - fields that decide the geometry (scene, scenes, nodes, meshes and primitives, accessors, buffer
//   views, buffers) refuse the file: drawing something else than the file describes is not an
//   option;
// - fields that decide how an object looks (materials, textures) give a warning, and the model is
//   set to what fdphong then uses (the glTF default, a clamped value, or no texture).
#pragma once

#include "tinygltf_config.hpp"

#include <fdphong/scene_types.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace fdphong::io::detail {

/// Before tinygltf parses: returns "<json path>: <problem>" for the first geometry field of the
/// wrong type or value, or an empty string.
std::string checkGeometryFields(const nlohmann::json& doc);

/// After tinygltf parsed `doc` into `model`: checks every material, texture and primitive material
/// field fdphong reads, appends one warning per bad field and makes `model` hold what is used.
void checkAppearanceFields(const nlohmann::json& doc, tinygltf::Model& model, std::vector<std::string>& warnings);

/// The documented metallic-roughness -> Phong mapping (docs/loaders.md, "Materials"); gltf_material.cpp.
Material phongFromPbr(const tinygltf::Material& m);

}  // namespace fdphong::io::detail
