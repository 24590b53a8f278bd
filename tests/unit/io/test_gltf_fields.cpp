// glTF fields of the wrong type or value are never ignored without a word: fields that change how
// an object looks (materials, textures) load with a warning naming the JSON path; fields that
// change the geometry (nodes, meshes, accessors, buffer views, scenes) refuse the file, naming it.
#include "io_test_util.hpp"

#include <fdphong/image_io.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

using namespace fdphong;
using namespace fdphong::io;
using iotest::allWarnings;
using iotest::loadJson;
using iotest::mentions;

namespace {

// The box with a 2x2 PNG base-colour texture on material 0.
nlohmann::json texturedBox() {
  auto doc = iotest::boxJson();
  Image image(2, 2);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = std::uint8_t(60 * i);
  // One file per test: ctest runs this binary's tests in parallel, and a test reading the PNG while
  // another rewrote it got a truncated image ("Failed to decode 'uri' for image[0]").
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string png = iotest::tempPath("fields-texture-" + test + ".png");
  EXPECT_TRUE(writePng(png, image));
  std::ifstream in(png, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  doc["images"] = {{{"uri", fdphong::io::dataUri(bytes, "image/png")}}};
  doc["textures"] = {{{"source", 0}}};
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  return doc;
}

// Loads `doc`, expects success and a warning containing `text`; returns the scene.
Scene loadsWithWarning(const nlohmann::json& doc, const std::string& name, const std::string& text) {
  auto scene = loadJson(doc, name);
  EXPECT_TRUE(scene.ok()) << name << ": " << (scene.ok() ? "" : scene.error());
  if (!scene.ok()) return Scene{};
  EXPECT_TRUE(mentions(allWarnings(*scene), text)) << name << ": no warning \"" << text << "\" in:\n"
                                                   << allWarnings(*scene);
  iotest::expectUsable(*scene);
  return std::move(scene).value();
}

// Loads `doc`, expects an error starting with the file and containing `text`.
void refused(const nlohmann::json& doc, const std::string& name, const std::string& text) {
  auto scene = loadJson(doc, name);
  ASSERT_FALSE(scene.ok()) << name << " loaded but should not; warnings:\n" << allWarnings(*scene);
  EXPECT_EQ(scene.error().rfind(iotest::tempPath(name) + ": ", 0), 0u) << scene.error();
  EXPECT_TRUE(mentions(scene.error(), text)) << name << ": " << scene.error();
}

// One field of the box set to `value` (at a JSON pointer), and what the refusal must say.
struct BadField {
  const char* pointer;
  nlohmann::json value;
  const char* file;
  std::string text;
};

// Each field alone, in a fresh box: the file is refused, naming it.
void refusedEach(const std::vector<BadField>& fields) {
  for (const BadField& field : fields) {
    auto doc = iotest::boxJson();
    doc[nlohmann::json::json_pointer(field.pointer)] = field.value;
    refused(doc, field.file, field.text);
  }
}

const std::string kPbr = "materials[0].pbrMetallicRoughness";

}  // namespace

TEST(GltfFields, TheTexturedBoxIsClean) {
  auto scene = loadJson(texturedBox(), "fields-clean.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error();
  EXPECT_TRUE(scene->warnings.empty()) << allWarnings(*scene);
  EXPECT_EQ(scene->objects[0].textureIndex, 0);
}

// --- appearance: warnings naming the field ---

TEST(GltfFields, TextureIndexMinusOne) {
  auto doc = texturedBox();
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = -1;
  Scene s = loadsWithWarning(doc, "tex-1.gltf",
                             kPbr + ".baseColorTexture.index: -1 is not a texture index; the texture is ignored");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].textureIndex, -1);
}

TEST(GltfFields, TextureIndexOutOfRange) {
  auto doc = texturedBox();
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 7;
  Scene s = loadsWithWarning(doc, "tex7.gltf", kPbr + ".baseColorTexture.index: 7 is not a texture index");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].textureIndex, -1);
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = "0";
  loadsWithWarning(doc, "texstr.gltf", kPbr + ".baseColorTexture.index: \"0\" is not a texture index");
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] =
      std::uint64_t(4294967296);  // tinygltf reads int(...) = 0
  loadsWithWarning(doc, "texbig.gltf", kPbr + ".baseColorTexture.index: ");
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = nlohmann::json::object();
  loadsWithWarning(doc, "texnoindex.gltf", kPbr + ".baseColorTexture: has no index");
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = 0;
  loadsWithWarning(doc, "texnotobject.gltf", kPbr + ".baseColorTexture: 0 is not an object");
}

TEST(GltfFields, TexCoordNotAnInteger) {
  auto doc = texturedBox();
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 0.5;
  Scene s =
      loadsWithWarning(doc, "texcoord.gltf", kPbr + ".baseColorTexture.texCoord: 0.5 is not a texture coordinate set");
  EXPECT_EQ(s.objects[0].textureIndex, -1);
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = "0";
  s = loadsWithWarning(doc, "texcoordstr.gltf",
                       kPbr + ".baseColorTexture.texCoord: \"0\" is not a texture coordinate set");
  EXPECT_EQ(s.objects[0].textureIndex, -1);
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = -2;
  loadsWithWarning(doc, "texcoordneg.gltf", kPbr + ".baseColorTexture.texCoord: -2 is not a texture coordinate set");
}

TEST(GltfFields, PbrNotAnObject) {
  auto doc = iotest::boxJson();
  doc["materials"][0]["pbrMetallicRoughness"] = 5;
  Scene s = loadsWithWarning(doc, "pbr.gltf", kPbr + ": 5 is not an object");
  // The glTF defaults: white, fully metallic, fully rough.
  EXPECT_FLOAT_EQ(s.objects[0].material.diffuse.x, 0.0f);
  EXPECT_FLOAT_EQ(s.objects[0].material.specular.x, 1.0f);
  doc["materials"][0]["pbrMetallicRoughness"] = {1, 2};
  loadsWithWarning(doc, "pbrarray.gltf", kPbr + ": [1,2] is not an object");
}

TEST(GltfFields, NormalTextureScaleNotANumber) {
  auto doc = texturedBox();
  doc["materials"][0]["normalTexture"] = {{"index", 0}, {"scale", "big"}};
  loadsWithWarning(doc, "normalscale.gltf", "materials[0].normalTexture.scale: \"big\" is not a number");
  doc["materials"][0]["normalTexture"] = {{"index", -1}};
  loadsWithWarning(doc, "normalindex.gltf", "materials[0].normalTexture.index: -1 is not a texture index");
  doc["materials"][0].erase("normalTexture");
  doc["materials"][0]["occlusionTexture"] = {{"index", 0}, {"strength", {1}}};
  loadsWithWarning(doc, "occlusion.gltf", "materials[0].occlusionTexture.strength: [1] is not a number");
}

TEST(GltfFields, BaseColorFactorWrongTypeOrCount) {
  auto doc = iotest::boxJson();
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = "red";
  loadsWithWarning(doc, "bcf-string.gltf", kPbr + ".baseColorFactor: \"red\" is not an array of 4 numbers");
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1, "0", 0, 1};
  loadsWithWarning(doc, "bcf-mixed.gltf", kPbr + ".baseColorFactor: [1,\"0\",0,1] is not an array of 4 numbers");
  // Three numbers: tinygltf drops the whole pbrMetallicRoughness then; fdphong keeps the rest.
  doc["materials"][0]["pbrMetallicRoughness"] = {
      {"baseColorFactor", {1, 0, 0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.5}};
  Scene s = loadsWithWarning(doc, "bcf-three.gltf", kPbr + ".baseColorFactor: [1,0,0] is not an array of 4 numbers");
  const Material& m = s.objects[0].material;
  EXPECT_FLOAT_EQ(m.diffuse.x, 1.0f);  // default white base, but metallic 0 still read
  EXPECT_NEAR(m.specular.x, 0.04f + 0.46f * 0.5f, 1e-6f);
  EXPECT_NEAR(m.shininess, 30.0f, 1e-3f);
}

TEST(GltfFields, FactorsOutOfRangeOrNotNumbers) {
  auto doc = iotest::boxJson();
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {2, 0, -1, 1};
  Scene s = loadsWithWarning(doc, "bcf-range.gltf", kPbr + ".baseColorFactor[0]: 2 is outside 0..1");
  EXPECT_TRUE(mentions(allWarnings(s), kPbr + ".baseColorFactor[2]: -1 is outside 0..1")) << allWarnings(s);
  doc = iotest::boxJson();
  doc["materials"][0]["pbrMetallicRoughness"]["metallicFactor"] = "0";
  s = loadsWithWarning(doc, "metallic.gltf", kPbr + ".metallicFactor: \"0\" is not a number");
  EXPECT_FLOAT_EQ(s.objects[0].material.diffuse.x, 0.0f);  // the default 1 (metal) is what is used
  doc = iotest::boxJson();
  doc["materials"][0]["pbrMetallicRoughness"]["roughnessFactor"] = 7;
  loadsWithWarning(doc, "roughness.gltf", kPbr + ".roughnessFactor: 7 is outside 0..1");
}

TEST(GltfFields, DoubleSidedNotABoolean) {
  auto doc = iotest::boxJson();
  doc["materials"][0]["doubleSided"] = "true";
  Scene s = loadsWithWarning(doc, "doublesided.gltf", "materials[0].doubleSided: \"true\" is not a boolean");
  EXPECT_FALSE(s.objects[0].material.twoSided);
}

TEST(GltfFields, PrimitiveMaterialAndTextureSource) {
  auto doc = iotest::boxJson();
  doc["meshes"][0]["primitives"][0]["material"] = "0";
  loadsWithWarning(doc, "primmat.gltf", "meshes[0].primitives[0].material: \"0\" is not a material index");
  doc["meshes"][0]["primitives"][0]["material"] = -1;
  loadsWithWarning(doc, "primmat-1.gltf", "meshes[0].primitives[0].material: -1 is not a material index");
  doc = texturedBox();
  doc["textures"][0]["source"] = -1;
  Scene s = loadsWithWarning(doc, "source.gltf", "textures[0].source: -1 is not an image index");
  EXPECT_EQ(s.objects[0].textureIndex, -1);
  doc["textures"][0]["source"] = "0";
  loadsWithWarning(doc, "sourcestr.gltf", "textures[0].source: \"0\" is not an image index");
}

// --- geometry: the file is refused, naming the field ---

TEST(GltfFields, NodeFieldsOfTheWrongType) {
  refusedEach({
      {"/nodes/0/translation",
       {1, "2", 3},
       "translation.gltf",
       "nodes[0].translation: [1,\"2\",3] is not an array of 3 numbers"},
      {"/nodes/0/matrix", "identity", "matrix.gltf", "nodes[0].matrix: \"identity\" is not an array of 16 numbers"},
      {"/nodes/0/rotation", {0, 0, 0}, "rotation.gltf", "nodes[0].rotation: [0,0,0] is not an array of 4 numbers"},
      {"/nodes/0/mesh", "0", "nodemesh.gltf", "nodes[0].mesh: \"0\" is not a mesh index"},
      {"/nodes/0/mesh", -3, "nodemesh-3.gltf", "nodes[0].mesh: -3 is not a mesh index"},
      {"/nodes/0/children", {"1"}, "children.gltf", "nodes[0].children[0]: \"1\" is not a node index"},
      {"/scene", "0", "scene.gltf", "scene: \"0\" is not a scene index"},
      {"/scenes/0/nodes", 0, "scenenodes.gltf", "scenes[0].nodes: 0 is not an array"},
  });
}

TEST(GltfFields, MeshAndAccessorFieldsOfTheWrongType) {
  const std::string primitive = "meshes[0].primitives[0]";
  refusedEach({
      {"/meshes/0/primitives/0/indices", "3", "indices.gltf", primitive + ".indices: \"3\" is not an accessor index"},
      {"/meshes/0/primitives/0/attributes/NORMAL", 1.5, "normal.gltf",
       primitive + ".attributes.NORMAL: 1.5 is not an accessor index"},
      {"/meshes/0/primitives/0/mode", "4", "mode.gltf", primitive + ".mode: \"4\" is not"},
      {"/meshes/0/primitives/0/attributes", {0}, "attributes.gltf", primitive + ".attributes: [0] is not an object"},
      {"/accessors/1/normalized", "yes", "normalized.gltf", "accessors[1].normalized: \"yes\" is not a boolean"},
      {"/accessors/0/byteOffset", -4, "byteoffset.gltf", "accessors[0].byteOffset: -4 is not a byte offset"},
      {"/accessors/0/bufferView", "0", "bufferview.gltf", "accessors[0].bufferView: \"0\" is not a buffer view index"},
      {"/bufferViews/0/byteStride", "12", "stride.gltf", "bufferViews[0].byteStride: \"12\" is not"},
      {"/meshes", {{"primitives", 1}}, "meshes.gltf", "meshes: "},
  });
}

// --- node transforms composed in double ---

TEST(GltfFields, NodeTransformsComposedInDouble) {
  // A georeferenced root (1e6 + 0.3) and a child moving back by 1e6: in double the child sits at
  // 0.3; a float anywhere on the way (float(1000000.3) = 1000000.3125) would put it at 0.3125.
  static_assert(std::is_same_v<std::remove_reference_t<decltype(Mat4{}.m[0])>, double>, "Mat4 composes in double");
  auto doc = iotest::boxJson();
  doc["nodes"] = {{{"children", {1}}, {"translation", {1000000.3, 0, 0}}},
                  {{"mesh", 0}, {"translation", {-1000000.0, 0, 0.1}}}};
  auto scene = loadJson(doc, "georeferenced.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error();
  const Mat4& t = scene->objects[0].transform;
  EXPECT_NEAR(double(t(0, 3)), 0.3, 1e-9);
  EXPECT_NEAR(double(t(2, 3)), 0.1, 1e-9);
  doc["nodes"][0].erase("translation");
  doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1000000.3, 0, 0, 1};
  scene = loadJson(doc, "georeferenced-matrix.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error();
  EXPECT_NEAR(double(scene->objects[0].transform(0, 3)), 0.3, 1e-9);
}
