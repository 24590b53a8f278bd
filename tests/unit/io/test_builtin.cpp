// Builtin scenes and the project's own assets load and validate.
#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <filesystem>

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
