// glTF loading: real models from assimp-testmodels and files the test generates.
#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace fdphong;
using namespace fdphong::io;
using iotest::loadJson;
using iotest::mentions;

namespace {

// Replaces the box's index accessor data with `indices` of the given component type.
nlohmann::json withIndices(const std::vector<std::uint32_t>& indices, int componentType, int mode = 4) {
  auto doc = iotest::boxJson(true, false);
  std::vector<unsigned char> bytes;
  for (auto i : indices) {
    int size = componentType == 5121 ? 1 : componentType == 5123 ? 2 : 4;
    for (int b = 0; b < size; ++b) bytes.push_back(std::uint8_t(i >> (8 * b)));
  }
  doc["buffers"].push_back({{"byteLength", bytes.size()}, {"uri", fdphong::io::dataUri(bytes)}});
  doc["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", bytes.size()}});
  int view = int(doc["bufferViews"].size()) - 1;
  doc["accessors"].push_back(
      {{"bufferView", view}, {"componentType", componentType}, {"count", indices.size()}, {"type", "SCALAR"}});
  doc["meshes"][0]["primitives"][0]["indices"] = int(doc["accessors"].size()) - 1;
  doc["meshes"][0]["primitives"][0]["mode"] = mode;
  return doc;
}

}  // namespace

TEST(Gltf, TwoCylinderEngineGlb) {
  auto scene = loadGltf(iotest::assimpModel("glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));
  ASSERT_TRUE(iotest::loadedUsable(scene));
  EXPECT_GT(scene->objects.size(), 10u);  // many nodes and meshes, flattened
  EXPECT_GT(scene->triangleCount(), 10000u);
  // The node hierarchy moves objects: not every transform is the identity.
  bool moved = false;
  for (auto& o : scene->objects)
    for (int i = 0; i < 16; ++i) moved |= o.transform.m[i] != Mat4::identity().m[i];
  EXPECT_TRUE(moved);
  EXPECT_LT(scene->boundsMin.x, scene->boundsMax.x);
}

class BoxTextured : public ::testing::TestWithParam<const char*> {};

TEST_P(BoxTextured, LoadsWithTexture) {
  auto scene = loadGltf(iotest::assimpModel(GetParam()));
  ASSERT_TRUE(iotest::loadedUsable(scene));
  ASSERT_EQ(scene->objects.size(), 1u);
  EXPECT_EQ(scene->triangleCount(), 12u);
  ASSERT_EQ(scene->textures.size(), 1u);
  EXPECT_EQ(scene->objects[0].textureIndex, 0);
  EXPECT_EQ(scene->objects[0].mesh.texCoords.size(), scene->objects[0].mesh.positions.size());
  EXPECT_EQ(scene->textures[0].width, 211);  // CesiumLogoFlat.png
  EXPECT_EQ(scene->textures[0].height, 211);
  EXPECT_NEAR(scene->boundsMax.x - scene->boundsMin.x, 1.0f, 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(Forms, BoxTextured,
                         ::testing::Values("glTF2/BoxTextured-glTF/BoxTextured.gltf",
                                           "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
                                           "glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf"));

TEST(Gltf, ExternalBufferAndMemoryLoadRefusesIt) {
  std::string path = iotest::assimpModel("glTF2/BoxTextured-glTF/BoxTextured.gltf");
  std::vector<unsigned char> bytes;
  {
    FILE* f = std::fopen(path.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    int c;
    while ((c = std::fgetc(f)) != EOF) bytes.push_back(std::uint8_t(c));
    std::fclose(f);
  }
  auto scene = loadGltfFromMemory(bytes.data(), bytes.size(), "memory.gltf");
  ASSERT_FALSE(scene.ok());
  EXPECT_TRUE(mentions(scene.error(), "memory.gltf: ")) << scene.error();
  EXPECT_TRUE(mentions(scene.error(), "BoxTextured0.bin")) << scene.error();
}

TEST(Gltf, GeneratedJsonAndGlbRoundTrip) {
  MeshData sphere = makeUvSphere(16, 8);
  for (bool binary : {false, true}) {
    GltfWriteOptions o;
    o.binary = binary;
    o.metallic = 1.0f;
    o.roughness = 0.0f;
    o.baseColour = {1.0f, 0.5f, 0.25f};
    auto bytes = encodeGltf(sphere, o);
    auto scene = loadGltfFromMemory(bytes.data(), bytes.size(), binary ? "sphere.glb" : "sphere.gltf");
    ASSERT_TRUE(iotest::loadedUsable(scene));
    ASSERT_EQ(scene->objects.size(), 1u);
    EXPECT_EQ(scene->objects[0].mesh.indices, sphere.indices);
    // Documented mapping: metal -> no diffuse, specular = base colour, mirror-smooth -> 1024.
    const Material& m = scene->objects[0].material;
    EXPECT_FLOAT_EQ(m.diffuse.x, 0.0f);
    EXPECT_FLOAT_EQ(m.specular.x, 1.0f);
    EXPECT_FLOAT_EQ(m.specular.y, 0.5f);
    EXPECT_FLOAT_EQ(m.shininess, 1024.0f);
  }
}

// The tests embed their buffers with dataUri, so its encoding is checked against RFC 4648's own
// vectors (every padding case) and a byte of every bit pattern at the ends of the alphabet.
TEST(Gltf, DataUriIsRfc4648Base64) {
  auto uri = [](const std::string& text, const std::string& type = "text/plain") {
    return dataUri(std::vector<unsigned char>(text.begin(), text.end()), type);
  };
  EXPECT_EQ(uri(""), "data:text/plain;base64,");
  EXPECT_EQ(uri("f"), "data:text/plain;base64,Zg==");
  EXPECT_EQ(uri("fo"), "data:text/plain;base64,Zm8=");
  EXPECT_EQ(uri("foo"), "data:text/plain;base64,Zm9v");
  EXPECT_EQ(uri("foob"), "data:text/plain;base64,Zm9vYg==");
  EXPECT_EQ(uri("fooba"), "data:text/plain;base64,Zm9vYmE=");
  EXPECT_EQ(uri("foobar"), "data:text/plain;base64,Zm9vYmFy");
  EXPECT_EQ(dataUri({0x00, 0x00, 0x00, 0xff, 0xff, 0xff}), "data:application/octet-stream;base64,AAAA////");
  EXPECT_EQ(dataUri({0xfb, 0xef, 0xbe}, "image/png"), "data:image/png;base64,++++");
}

TEST(Gltf, MaterialMappingDielectric) {
  auto doc = iotest::boxJson();
  doc["materials"][0]["pbrMetallicRoughness"] = {
      {"baseColorFactor", {0.5, 0.5, 0.5, 1}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.5}};
  doc["materials"][0]["doubleSided"] = true;
  auto scene = loadJson(doc, "dielectric.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error();
  const Material& m = scene->objects[0].material;
  EXPECT_FLOAT_EQ(m.diffuse.x, 0.5f);
  EXPECT_NEAR(m.specular.x, 0.04f + 0.46f * 0.5f, 1e-6f);
  EXPECT_NEAR(m.shininess, 2.0f / (0.25f * 0.25f) - 2.0f, 1e-3f);  // roughness 0.5 -> alpha 0.25 -> 30
  EXPECT_TRUE(m.twoSided);
}

TEST(Gltf, AllIndexComponentTypes) {
  std::vector<std::uint32_t> idx;
  for (std::uint32_t f = 0; f < 6; ++f)
    idx.insert(idx.end(), {4 * f, 4 * f + 1, 4 * f + 2, 4 * f, 4 * f + 2, 4 * f + 3});
  for (int type : {5121, 5123, 5125}) {
    auto scene = loadJson(withIndices(idx, type), "indices" + std::to_string(type) + ".gltf");
    ASSERT_TRUE(scene.ok()) << type << ": " << scene.error();
    EXPECT_EQ(scene->objects[0].mesh.indices, idx) << type;
  }
}

TEST(Gltf, StripsAndFansBecomeLists) {
  auto strip = loadJson(withIndices({0, 1, 3, 2}, 5123, 5), "strip.gltf");
  ASSERT_TRUE(strip.ok()) << strip.error();
  EXPECT_EQ(strip->objects[0].mesh.indices, (std::vector<std::uint32_t>{0, 1, 3, 1, 2, 3}));
  auto fan = loadJson(withIndices({0, 1, 2, 3}, 5123, 6), "fan.gltf");
  ASSERT_TRUE(fan.ok()) << fan.error();
  EXPECT_EQ(fan->objects[0].mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(Gltf, PointsAndLinesSkippedWithWarning) {
  auto doc = iotest::boxJson();
  auto prim = doc["meshes"][0]["primitives"][0];
  prim["mode"] = 1;
  doc["meshes"][0]["primitives"].push_back(prim);
  prim["mode"] = 0;
  doc["meshes"][0]["primitives"].push_back(prim);
  auto scene = loadJson(doc, "lines.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error();
  EXPECT_EQ(scene->objects.size(), 1u);
  const std::string all = iotest::allWarnings(*scene);
  EXPECT_TRUE(mentions(all, "lines are skipped")) << all;
  EXPECT_TRUE(mentions(all, "points are skipped")) << all;
}

// A primitive without NORMAL is flat, as glTF 2.0 requires (3.7.2.1): each triangle its own corners
// with its face normal, also where the file shares one vertex between faces.
TEST(Gltf, MissingNormalsAreFlat) {
  auto doc = iotest::boxJson(false, false);
  std::vector<float> corners;
  for (int k = 0; k < 8; ++k) corners.insert(corners.end(), {float(k & 1), float((k >> 1) & 1), float((k >> 2) & 1)});
  const std::vector<std::uint16_t> idx = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                                          2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  std::vector<unsigned char> bytes(corners.size() * 4 + idx.size() * 2);
  std::memcpy(bytes.data(), corners.data(), corners.size() * 4);
  std::memcpy(bytes.data() + corners.size() * 4, idx.data(), idx.size() * 2);
  doc["buffers"] = {{{"byteLength", bytes.size()}, {"uri", fdphong::io::dataUri(bytes)}}};
  doc["bufferViews"] = {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 96}},
                        {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 72}}};
  doc["accessors"] = {{{"bufferView", 0}, {"componentType", 5126}, {"count", 8}, {"type", "VEC3"}},
                      {{"bufferView", 1}, {"componentType", 5123}, {"count", 36}, {"type", "SCALAR"}}};
  doc["meshes"][0]["primitives"][0] = {{"attributes", {{"POSITION", 0}}}, {"indices", 1}, {"mode", 4}};
  auto scene = loadJson(doc, "welded-nonormals.gltf");
  ASSERT_TRUE(iotest::loadedUsable(scene));
  const MeshData& m = scene->objects[0].mesh;
  ASSERT_EQ(m.triangleCount(), 12u);
  EXPECT_EQ(m.positions.size(), 36u);  // three corners a triangle
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const Vec3 face = normalize(cross(b - a, c - a));
    EXPECT_GT(dot(face, (a + b + c) * (1.0f / 3.0f) - Vec3{0.5f, 0.5f, 0.5f}), 0.0f) << t / 3;  // outward
    for (int k = 0; k < 3; ++k) EXPECT_GT(dot(m.normals[m.indices[t + std::size_t(k)]], face), 1.0f - 1e-6f) << t / 3;
  }
  // The file's own four vertices a face (no vertex shared between faces) come out the same way.
  auto separate = loadJson(iotest::boxJson(false, false), "nonormals.gltf");
  ASSERT_TRUE(iotest::loadedUsable(separate));
  const auto& s = separate->objects[0].mesh;
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    float dominant = std::max({std::fabs(s.normals[i].x), std::fabs(s.normals[i].y), std::fabs(s.normals[i].z)});
    EXPECT_NEAR(dominant, 1.0f, 1e-5f);
    EXPECT_GT(dot(s.normals[i], s.positions[i]), 0.0f);  // outward
  }
}

TEST(Gltf, NodeHierarchyIsFlattened) {
  auto doc = iotest::boxJson();
  doc["nodes"] = {{{"children", {1}}, {"translation", {10, 0, 0}}},
                  {{"mesh", 0}, {"scale", {2, 2, 2}}, {"rotation", {0, 0, 0.7071068, 0.7071068}}}};
  doc["meshes"][0]["primitives"].push_back(doc["meshes"][0]["primitives"][0]);  // two primitives
  auto scene = loadJson(doc, "hierarchy.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error();
  ASSERT_EQ(scene->objects.size(), 2u);
  const Mat4& t = scene->objects[0].transform;
  Vec4 x = t * Vec4{1, 0, 0, 1};  // rotated 90 degrees about z, scaled 2, moved by 10
  EXPECT_NEAR(x.x, 10.0f, 1e-4f);
  EXPECT_NEAR(x.y, 2.0f, 1e-4f);
  EXPECT_NEAR(scene->boundsMin.x, 8.0f, 1e-4f);
  EXPECT_NEAR(scene->boundsMax.x, 12.0f, 1e-4f);
}

TEST(Gltf, ZeroNormalsAndDegenerateTrianglesGiveNoNaN) {
  auto doc = iotest::boxJson(true, false);
  std::vector<float> data = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0,  // positions (degenerate + ok)
                             0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0};  // normals, mostly zero
  std::vector<unsigned char> bytes(data.size() * 4);
  std::memcpy(bytes.data(), data.data(), bytes.size());
  doc["buffers"] = {{{"byteLength", bytes.size()}, {"uri", fdphong::io::dataUri(bytes)}}};
  doc["bufferViews"] = {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 72}},
                        {{"buffer", 0}, {"byteOffset", 72}, {"byteLength", 72}}};
  doc["accessors"] = {{{"bufferView", 0}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}},
                      {{"bufferView", 1}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}}};
  doc["meshes"][0]["primitives"][0] = {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"mode", 4}};
  auto scene = loadJson(doc, "degenerate.gltf");
  ASSERT_TRUE(iotest::loadedUsable(scene));
}
