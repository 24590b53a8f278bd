// Bad glTF input: every case is an Error naming the file and the problem, never a crash.
#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <limits>

using namespace fdphong;
using namespace fdphong::io;
using iotest::mentions;

namespace {

std::string loadError(const nlohmann::json& doc, const std::string& name) {
  std::string path = iotest::tempPath(name);
  iotest::writeFile(path, doc.dump());
  auto scene = loadGltf(path);
  EXPECT_FALSE(scene.ok()) << name << " loaded but should not";
  if (scene.ok()) return {};
  EXPECT_EQ(scene.error().rfind(path + ": ", 0), 0u) << "error does not start with the file: " << scene.error();
  return scene.error();
}

std::string assimpError(const std::string& relative) {
  std::string path = iotest::assimpModel(relative);
  auto scene = loadGltf(path);
  EXPECT_FALSE(scene.ok()) << relative << " loaded but should not";
  if (scene.ok()) return {};
  EXPECT_EQ(scene.error().rfind(path + ": ", 0), 0u) << scene.error();
  return scene.error();
}

std::vector<unsigned char> glbBox() {
  GltfWriteOptions o;
  o.binary = true;
  return encodeGltf(makeIcosphere(1), o);
}

}  // namespace

// --- assimp-testmodels' broken files ---

TEST(GltfBad, IndexOutOfRange) {
  EXPECT_TRUE(mentions(assimpError("glTF2/IndexOutOfRange/IndexOutOfRange.gltf"), "out of range"));
  EXPECT_TRUE(mentions(assimpError("glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf"), "out of range"));
}

TEST(GltfBad, MissingBin) {
  std::string e = assimpError("glTF2/MissingBin/BoxTextured.gltf");
  EXPECT_TRUE(mentions(e, "BoxTextured0.bin")) << e;
}

TEST(GltfBad, Infinities) {
  std::string e = assimpError("glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb");
  EXPECT_TRUE(mentions(e, "not finite")) << e;
}

TEST(GltfBad, WrongTypes) {
  // assimp's wrongTypes files: a field fdphong reads, of the wrong type, is a warning (material)
  // or an error (geometry) naming its JSON path; the others (a scene's name, a texture transform
  // fdphong does not support) stay silent. Every field case is in test_gltf_fields.cpp.
  const std::pair<const char*, const char*> named[] = {
      {"badNumber", "materials[0].normalTexture.scale: \"not a number\" is not a number"},
      {"badObject", "materials[0].pbrMetallicRoughness: [\"not an object\"] is not an object"},
      {"badUint", "materials[0].pbrMetallicRoughness.baseColorTexture.index: -1 is not a texture index"},
      {"badString", nullptr},
      {"badExtension", nullptr}};
  for (auto [f, warning] : named) {
    std::string path = iotest::assimpModel(std::string("glTF2/wrongTypes/") + f + ".gltf");
    auto scene = loadGltf(path);
    ASSERT_TRUE(scene.ok()) << scene.error();
    std::string all;
    for (auto& w : scene->warnings) all += w + "\n";
    if (warning) {
      EXPECT_TRUE(mentions(all, warning)) << f << ":\n" << all;
    } else {
      EXPECT_TRUE(scene->warnings.empty()) << f << ":\n" << all;
    }
  }
  std::string e = assimpError("glTF2/wrongTypes/badArray.gltf");
  EXPECT_TRUE(mentions(e, "meshes[0].primitives: {")) << e;
  EXPECT_TRUE(mentions(e, "is not an array")) << e;
  e = assimpError("glTF2/SchemaFailures/sceneWrongType.gltf");
  EXPECT_TRUE(mentions(e, "scene: \"hello\" is not a scene index")) << e;
}

TEST(GltfBad, DracoIsAClearError) {
  std::string e = assimpError("glTF2/draco/2CylinderEngine.gltf");
  EXPECT_TRUE(mentions(e, "KHR_draco_mesh_compression")) << e;
  EXPECT_TRUE(mentions(e, "not support")) << e;
}

TEST(GltfBad, RecursiveNodes) {
  std::string e = assimpError("glTF2/RecursiveNodes/RecursiveNodes.gltf");
  EXPECT_TRUE(mentions(e, "cycle")) << e;
}

TEST(GltfBad, NoRootNodeFilesDoNotCrash) {
  for (const char* f : {"glTF2/TestNoRootNode/SceneWithoutNodes.gltf", "glTF2/TestNoRootNode/NoScene.gltf",
                        "glTF2/IncorrectVertexArrays/Cube.gltf", "glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb"}) {
    std::string path = iotest::assimpModel(f);
    auto scene = loadGltf(path);
    if (!scene.ok()) {
      EXPECT_EQ(scene.error().rfind(path + ": ", 0), 0u) << scene.error();
    } else {
      for (auto& o : scene->objects) EXPECT_TRUE(o.mesh.validate().ok()) << f;
    }
  }
}

// --- generated bad files ---

TEST(GltfBad, TruncatedGlb) {
  auto glb = glbBox();
  for (std::size_t keep : {std::size_t(0), std::size_t(3), std::size_t(11), std::size_t(19), std::size_t(40),
                           glb.size() / 2, glb.size() - 1}) {
    std::vector<unsigned char> cut(glb.begin(), glb.begin() + std::ptrdiff_t(keep));
    std::string path = iotest::tempPath("truncated" + std::to_string(keep) + ".glb");
    iotest::writeFile(path, cut);
    auto scene = loadGltf(path);
    ASSERT_FALSE(scene.ok()) << keep;
    EXPECT_EQ(scene.error().rfind(path + ": ", 0), 0u) << scene.error();
    if (keep >= 12) {
      EXPECT_TRUE(mentions(scene.error(), "truncated")) << scene.error();
    }
    if (keep == 0) {
      EXPECT_TRUE(mentions(scene.error(), "empty")) << scene.error();
    }
  }
}

TEST(GltfBad, GlbBadVersionAndChunk) {
  auto glb = glbBox();
  auto v1 = glb;
  v1[4] = 1;
  auto s = loadGltfFromMemory(v1.data(), v1.size(), "v1.glb");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(mentions(s.error(), "v1.glb: GLB version 1")) << s.error();
  auto chunk = glb;
  chunk[16] = 'X';
  s = loadGltfFromMemory(chunk.data(), chunk.size(), "chunk.glb");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(mentions(s.error(), "chunk.glb: GLB: the first chunk is not JSON")) << s.error();
}

TEST(GltfBad, NotJson) {
  std::string path = iotest::tempPath("garbage.gltf");
  iotest::writeFile(path, std::string("{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [ 1, 2"));
  auto scene = loadGltf(path);
  ASSERT_FALSE(scene.ok());
  EXPECT_TRUE(mentions(scene.error(), path + ": not valid JSON")) << scene.error();
}

TEST(GltfBad, DeepJsonRefused) {
  std::string text =
      "{\"asset\":{\"version\":\"2.0\"},\"extras\":" + std::string(10000, '[') + std::string(10000, ']') + "}";
  auto scene = loadGltfFromMemory(text.data(), text.size(), "deep.gltf");
  ASSERT_FALSE(scene.ok());
  EXPECT_TRUE(mentions(scene.error(), "deep.gltf: JSON nested deeper")) << scene.error();
}

TEST(GltfBad, MissingFile) {
  auto scene = loadGltf(iotest::tempPath("does-not-exist.gltf"));
  ASSERT_FALSE(scene.ok());
  EXPECT_TRUE(mentions(scene.error(), "does-not-exist.gltf: file not found")) << scene.error();
}

TEST(GltfBad, MissingExternalBuffer) {
  auto doc = iotest::boxJson();
  doc["buffers"][0]["uri"] = "nowhere.bin";
  std::string e = loadError(doc, "missingbuffer.gltf");
  EXPECT_TRUE(mentions(e, "nowhere.bin")) << e;
}

TEST(GltfBad, WrongAccessorTypes) {
  auto doc = iotest::boxJson();
  doc["accessors"][0]["type"] = "VEC2";
  EXPECT_TRUE(mentions(loadError(doc, "postype.gltf"), "POSITION accessor 0: expected type VEC3"));
  doc = iotest::boxJson();
  doc["accessors"][0]["componentType"] = 5125;  // UNSIGNED_INT positions
  EXPECT_TRUE(mentions(loadError(doc, "poscomp.gltf"), "component type UNSIGNED_INT is not allowed"));
  doc = iotest::boxJson();
  doc["accessors"][3]["componentType"] = 5126;  // float indices
  EXPECT_TRUE(mentions(loadError(doc, "idxcomp.gltf"), "FLOAT is not an index type"));
  doc = iotest::boxJson();
  doc["accessors"][0]["type"] = "MAT4";
  EXPECT_TRUE(mentions(loadError(doc, "mat4.gltf"), "expected type VEC3"));
}

TEST(GltfBad, AccessorsPastTheirViewsAndBuffers) {
  auto doc = iotest::boxJson();
  doc["accessors"][0]["count"] = 25;  // one vertex more than the view holds
  EXPECT_TRUE(mentions(loadError(doc, "count.gltf"), "needs 300 bytes at offset 0 of buffer view 0, which has 288"));
  doc = iotest::boxJson();
  doc["accessors"][0]["byteOffset"] = 4;
  EXPECT_TRUE(mentions(loadError(doc, "offset.gltf"), "POSITION accessor 0"));
  doc = iotest::boxJson();
  doc["bufferViews"][0]["byteLength"] = 100000;
  std::string e = loadError(doc, "viewlength.gltf");
  EXPECT_TRUE(mentions(e, "buffer view") || mentions(e, "bufferView")) << e;
  doc = iotest::boxJson();
  doc["bufferViews"][0]["byteStride"] = 8;  // smaller than a VEC3 float
  EXPECT_TRUE(mentions(loadError(doc, "stride.gltf"), "byteStride 8, smaller than its 12-byte elements"));
  doc = iotest::boxJson();
  doc["accessors"][0]["bufferView"] = 42;
  e = loadError(doc, "viewindex.gltf");
  EXPECT_TRUE(mentions(e, "42")) << e;
  doc = iotest::boxJson();
  doc["accessors"][0]["count"] = 4000000000u;
  e = loadError(doc, "hugecount.gltf");
  EXPECT_FALSE(e.empty());
}

TEST(GltfBad, OutOfRangeIndices) {
  auto doc = iotest::boxJson();
  // Overwrite one index in the embedded buffer with 1000.
  auto bin = iotest::boxBuffer();
  std::uint32_t bad = 1000;
  std::size_t indexOffset = doc["bufferViews"][3]["byteOffset"].get<std::size_t>();
  std::memcpy(bin.data() + indexOffset + 4 * 7, &bad, 4);
  doc["buffers"][0]["uri"] = fdphong::io::dataUri(bin);
  std::string e = loadError(doc, "badindex.gltf");
  EXPECT_TRUE(mentions(e, "index 1000 at position 7 is out of range (the primitive has 24 vertices)")) << e;
}

TEST(GltfBad, NaNCoordinates) {
  auto doc = iotest::boxJson();
  auto bin = iotest::boxBuffer();
  float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bin.data() + 12 * 5 + 4, &nan, 4);  // vertex 5, y
  doc["buffers"][0]["uri"] = fdphong::io::dataUri(bin);
  std::string e = loadError(doc, "nan.gltf");
  EXPECT_TRUE(mentions(e, "POSITION accessor 0: element 5 is not finite")) << e;
  float inf = std::numeric_limits<float>::infinity();
  bin = iotest::boxBuffer();
  std::memcpy(bin.data() + 288 + 12 * 2, &inf, 4);  // normal 2, x
  doc["buffers"][0]["uri"] = fdphong::io::dataUri(bin);
  e = loadError(doc, "inf.gltf");
  EXPECT_TRUE(mentions(e, "NORMAL accessor 1: element 2 is not finite")) << e;
}

TEST(GltfBad, CyclesAndSharedNodes) {
  auto doc = iotest::boxJson();
  doc["nodes"] = {{{"children", {1}}}, {{"children", {0}}, {"mesh", 0}}};
  EXPECT_TRUE(mentions(loadError(doc, "cycle.gltf"), "cycle in the node hierarchy"));
  doc["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
  doc["scenes"][0]["nodes"] = {0, 1};
  EXPECT_TRUE(mentions(loadError(doc, "shared.gltf"), "more than one parent"));
  doc["nodes"] = {{{"children", {7}}}};
  doc["scenes"][0]["nodes"] = {0};
  EXPECT_FALSE(loadError(doc, "badchild.gltf").empty());
}

TEST(GltfBad, RequiredUnsupportedExtension) {
  auto doc = iotest::boxJson();
  doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  std::string e = loadError(doc, "draco.gltf");
  EXPECT_TRUE(mentions(e, "requires the extension KHR_draco_mesh_compression, which fdphong does not support")) << e;
}

TEST(GltfBad, NoTriangles) {
  auto doc = iotest::boxJson();
  doc["meshes"][0]["primitives"][0]["mode"] = 0;
  std::string e = loadError(doc, "points-only.gltf");
  EXPECT_TRUE(mentions(e, "no triangles")) << e;
}
