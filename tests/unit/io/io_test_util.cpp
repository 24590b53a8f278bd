#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace iotest {

std::string assimpModel(const std::string& relative) {
  std::string path = std::string(FDPHONG_ASSIMP_MODELS) + "/" + relative;
  if (!std::filesystem::exists(path))
    ADD_FAILURE() << "missing test model " << path
                  << ": install Debian's assimp-testmodels package (apt-get install assimp-testmodels)";
  return path;
}

std::string tempPath(const std::string& name) {
  std::filesystem::create_directories(FDPHONG_IO_TEST_TMP);
  return std::string(FDPHONG_IO_TEST_TMP) + "/" + name;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

void writeFile(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

static fdphong::MeshData box(bool withNormals, bool withTexCoords) {
  // A cube from 24 vertices (flat normals) made from six planes of the generator.
  fdphong::MeshData m;
  const fdphong::Vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    fdphong::Vec3 a = n[f];
    fdphong::Vec3 u = std::abs(a.x) > 0 ? fdphong::Vec3{0, 1, 0} : fdphong::Vec3{1, 0, 0};
    fdphong::Vec3 v = fdphong::cross(a, u);
    auto base = std::uint32_t(m.positions.size());
    for (int k = 0; k < 4; ++k) {
      float su = (k == 1 || k == 2) ? 1.f : -1.f, sv = k >= 2 ? 1.f : -1.f;
      m.positions.push_back(a + u * su + v * sv);
      if (withNormals) m.normals.push_back(a);
      if (withTexCoords) m.texCoords.push_back({su * 0.5f + 0.5f, sv * 0.5f + 0.5f});
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return m;
}

nlohmann::json boxJson(bool withNormals, bool withTexCoords) {
  auto bytes = fdphong::io::encodeGltf(box(withNormals, withTexCoords));
  return nlohmann::json::parse(bytes.begin(), bytes.end());
}

std::vector<unsigned char> boxBuffer(bool withNormals, bool withTexCoords) {
  fdphong::io::GltfWriteOptions o;
  o.binary = true;
  auto glb = fdphong::io::encodeGltf(box(withNormals, withTexCoords), o);
  std::uint32_t jsonLength = std::uint32_t(glb[12]) | std::uint32_t(glb[13]) << 8 | std::uint32_t(glb[14]) << 16 |
                             std::uint32_t(glb[15]) << 24;
  return std::vector<unsigned char>(glb.begin() + 20 + jsonLength + 8, glb.end());
}

fdphong::Result<fdphong::io::Scene> loadJson(const nlohmann::json& doc, const std::string& name) {
  std::string path = tempPath(name);
  writeFile(path, doc.dump());
  return fdphong::io::loadGltf(path);
}

std::string allWarnings(const fdphong::io::Scene& scene) {
  std::string all;
  for (auto& w : scene.warnings) all += w + "\n";
  return all;
}

std::string loadFailure(const fdphong::Result<fdphong::io::Scene>& scene, const std::string& name) {
  if (!scene.ok()) return scene.error();
  ADD_FAILURE() << name << " loaded but should not; warnings:\n" << allWarnings(scene.value());
  return std::string();
}

::testing::AssertionResult loadedUsable(const fdphong::Result<fdphong::io::Scene>& scene) {
  if (!scene.ok()) return ::testing::AssertionFailure() << scene.error();
  const bool failedBefore = ::testing::Test::HasFailure();
  expectUsable(scene.value());
  if (!failedBefore && ::testing::Test::HasFailure()) return ::testing::AssertionFailure() << "the scene is not usable";
  return ::testing::AssertionSuccess();
}

bool mentions(const std::string& message, const std::string& text) { return message.find(text) != std::string::npos; }

void expectUsable(const fdphong::io::Scene& scene) {
  ASSERT_FALSE(scene.objects.empty());
  for (auto& o : scene.objects) {
    EXPECT_TRUE(o.mesh.validate().ok()) << o.name << ": " << o.mesh.validate().error();
    ASSERT_EQ(o.mesh.normals.size(), o.mesh.positions.size()) << o.name;
    for (auto& n : o.mesh.normals) {
      ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)) << o.name;
      ASSERT_NEAR(fdphong::length(n), 1.0f, 1e-3f) << o.name;
    }
    EXPECT_GT(o.mesh.triangleCount(), 0u);
    EXPECT_GE(o.material.shininess, 1.0f);
    EXPECT_LE(o.material.shininess, 1024.0f);
    if (o.textureIndex >= 0) {
      ASSERT_LT(std::size_t(o.textureIndex), scene.textures.size());
      EXPECT_FALSE(o.mesh.texCoords.empty());
    }
  }
  for (auto& t : scene.textures) EXPECT_EQ(t.pixels.size(), std::size_t(t.width) * std::size_t(t.height) * 4);
}

}  // namespace iotest
