// fdphong-assetgen [OUTPUT_DIR]: writes the project's own small test models (default: assets/).
// Everything is computed here from fdphong::io's generators; nothing is copied from elsewhere.
#include <fdphong/io.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace fdphong;
using namespace fdphong::io;

namespace {

bool write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "fdphong-assetgen: cannot write %s\n", path.string().c_str());
    return false;
  }
  std::printf("wrote %s (%zu bytes)\n", path.string().c_str(), bytes.size());
  return true;
}

bool write(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
  return write(path, std::string(bytes.begin(), bytes.end()));
}

// A "bumpy" sphere: an icosphere whose radius ripples, so Phong highlights
// move across curved, non-uniform geometry (a good case for comparing shading modes).
MeshData bumpySphere() {
  MeshData m = makeIcosphere(2);
  for (auto& p : m.positions) {
    float r = 1.0f + 0.08f * std::sin(5.0f * p.x) * std::sin(5.0f * p.y) * std::sin(5.0f * p.z);
    p = p * r;
  }
  computeNormals(m);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && std::string(argv[1]).rfind("-", 0) == 0)) {
    std::fprintf(stderr, "usage: fdphong-assetgen [OUTPUT_DIR]   (default: assets)\n");
    return 2;
  }
  std::filesystem::path dir = argc == 2 ? argv[1] : "assets";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  bool ok = true;

  // OBJ + MTL: a coarse torus with a shiny red material (texture coordinates and normals).
  MeshData torus = makeTorus(24, 12);
  Material red;
  red.ambient = {0.05f, 0.01f, 0.01f};
  red.diffuse = {0.7f, 0.1f, 0.08f};
  red.specular = {0.9f, 0.9f, 0.9f};
  red.shininess = 96.0f;
  ok &= write(dir / "torus.obj", encodeObj(torus, "torus.mtl", "red"));
  ok &= write(dir / "torus.mtl", encodeMtl("red", red));

  // .gltf with an embedded (data URI) buffer: a coarse UV sphere, smooth dielectric.
  GltfWriteOptions sphere;
  sphere.name = "sphere";
  sphere.baseColour = {0.2f, 0.35f, 0.8f};
  sphere.roughness = 0.3f;
  ok &= write(dir / "sphere.gltf", encodeGltf(makeUvSphere(12, 6), sphere));

  // .glb: the rippled icosphere, gold-like metal.
  GltfWriteOptions bumpy;
  bumpy.binary = true;
  bumpy.name = "bumpy";
  bumpy.baseColour = {1.0f, 0.78f, 0.34f};
  bumpy.metallic = 1.0f;
  bumpy.roughness = 0.35f;
  ok &= write(dir / "bumpy.glb", encodeGltf(bumpySphere(), bumpy));

  // Check what was written loads back.
  for (const char* name : {"torus.obj", "sphere.gltf", "bumpy.glb"}) {
    auto scene = loadScene((dir / name).string());
    if (!scene) {
      std::fprintf(stderr, "fdphong-assetgen: %s\n", scene.error().c_str());
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
