// Builtin scenes and the project's own assets load and validate.
#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <cstring>
#include <map>

using namespace fdphong;
using namespace fdphong::io;

TEST(Builtin, EverySceneLoadsAndValidates) {
  auto names = builtinSceneNames();
  ASSERT_FALSE(names.empty());
  for (auto& name : names) {
    std::string source = name.rfind("builtin:", 0) == 0 ? name : "builtin:" + name;
    auto scene = loadScene(source);
    ASSERT_TRUE(scene.ok()) << source << ": " << scene.error();
    ASSERT_FALSE(scene->objects.empty()) << source;
    for (auto& o : scene->objects) {
      EXPECT_TRUE(o.mesh.validate().ok()) << source << " " << o.name << ": " << o.mesh.validate().error();
      EXPECT_EQ(o.mesh.normals.size(), o.mesh.positions.size()) << source;
    }
  }
  auto def = loadScene(defaultSceneName());
  EXPECT_TRUE(def.ok()) << def.error();
}

// The corpus generators: valid, welded, the triangle counts their docs give, closed where they say
// so (every edge in exactly two triangles, in opposite directions: consistently wound), and the
// same mesh for the same seed only.
TEST(Builtin, CorpusGeneratorsAreValidClosedAndSeeded) {
  const std::map<std::string, std::pair<std::size_t, bool>> expected = {{"blob", {224, true}},
                                                                        {"dense-blob", {36096, true}},
                                                                        {"jittered-torus", {400, true}},
                                                                        {"slivers", {2304, true}},
                                                                        {"terrain", {1152, false}}};
  ASSERT_EQ(corpusGeneratorNames().size(), expected.size());
  for (const std::string& name : corpusGeneratorNames()) {
    SCOPED_TRACE(name);
    auto scene = loadScene("builtin:" + name + ":7");
    ASSERT_TRUE(scene.ok()) << scene.error();
    ASSERT_EQ(scene->objects.size(), 1u);
    const MeshData& m = scene->objects[0].mesh;
    EXPECT_TRUE(m.validate().ok()) << m.validate().error();
    EXPECT_EQ(m.triangleCount(), expected.at(name).first);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
      for (int k = 0; k < 3; ++k) ++directed[{m.indices[t + std::size_t(k)], m.indices[t + std::size_t((k + 1) % 3)]}];
    std::size_t open = 0;
    for (const auto& [edge, count] : directed) {
      EXPECT_EQ(count, 1) << "an edge twice in one direction: inconsistent winding";
      if (!directed.count({edge.second, edge.first})) ++open;
    }
    if (expected.at(name).second)
      EXPECT_EQ(open, 0u) << "a closed mesh with a border";
    else
      EXPECT_GT(open, 0u);
    auto again = loadScene("builtin:" + name + ":7");
    auto other = loadScene("builtin:" + name + ":8");
    ASSERT_TRUE(again.ok() && other.ok());
    const auto same = [](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
      return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
    };
    EXPECT_TRUE(same(again->objects[0].mesh.positions, m.positions)) << "the same seed must give the same mesh";
    EXPECT_FALSE(same(other->objects[0].mesh.positions, m.positions)) << "another seed must give another mesh";
  }
  EXPECT_FALSE(loadScene("builtin:blob:seven").ok());
  EXPECT_FALSE(loadScene("builtin:blob:").ok());
}

TEST(Assets, ProjectAssetsLoad) {
  std::string dir = FDPHONG_ASSETS_DIR;
  int count = 0;
  for (auto& entry : std::filesystem::directory_iterator(dir)) {
    auto ext = entry.path().extension().string();
    if (ext != ".obj" && ext != ".gltf" && ext != ".glb") continue;
    auto scene = loadScene(entry.path().string());
    ASSERT_TRUE(scene.ok()) << scene.error();
    EXPECT_TRUE(scene->warnings.empty()) << entry.path() << ": " << scene->warnings.front();
    for (auto& o : scene->objects) EXPECT_TRUE(o.mesh.validate().ok()) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 3) << "assets/ should hold the generated .obj, .gltf and .glb (run fdphong-assetgen)";
}
