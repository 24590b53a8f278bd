// Adversarial geometry: slivers, tiny and huge coordinates, the near plane, degenerate and
// duplicated data, bad normals, extreme shininess, lights inside the mesh. In every mode: no NaN
// or Inf in any pixel (test build: non-finite colours come out magenta), no GL error (KHR_debug),
// and no crack pixels (background inside the level-1 coverage, eroded by one pixel).
#include "drawing.hpp"
#include "gl_fixture.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <cmath>
#include <random>

namespace fdphong::testing {
namespace {

constexpr int kSize = 160;

struct Case {
  std::string name;
  MeshData mesh;
  Camera camera;
  std::vector<Light> lights = testLights(2);
  Material material;
  Mat4 model;
  bool closed = true;  // crack check applies
};

Case make(std::string name, MeshData mesh, Camera camera) {
  Case c;
  c.name = std::move(name);
  c.mesh = std::move(mesh);
  c.camera = camera;
  return c;
}

Camera looking(Vec3 eye, Vec3 at, float zNear = 0.05f, float zFar = 100.0f) {
  Camera c;
  c.view = lookAt(eye, at, {0, 1, 0});
  c.projection = perspective(0.8f, 1.0f, zNear, zFar);
  c.viewportWidth = c.viewportHeight = kSize;
  return c;
}

MeshData sliverDisc() {
  // A disc fanned from its centre; some rim gaps are 1e-5 radians: slivers of aspect 1e5.
  MeshData m;
  m.positions.push_back({0, 0, 0});
  std::vector<float> angles;
  for (int i = 0; i < 24; ++i) {
    float a = float(i) / 24.0f * 6.2831853f;
    angles.push_back(a);
    if (i % 3 == 0) angles.push_back(a + 1e-5f);
  }
  for (float a : angles) m.positions.push_back({std::cos(a), std::sin(a), 0});
  for (std::size_t i = 0; i < angles.size(); ++i)
    m.indices.insert(m.indices.end(), {0u, std::uint32_t(1 + i), std::uint32_t(1 + (i + 1) % angles.size())});
  m.normals.assign(m.positions.size(), {0, 0, 1});
  for (std::size_t i = 1; i < m.positions.size(); ++i)
    m.normals[i] = normalize(Vec3{m.positions[i].x * 0.3f, m.positions[i].y * 0.3f, 1});
  return m;
}

MeshData offset(MeshData m, Vec3 by) {
  for (auto& p : m.positions) p = p + by;
  return m;
}

MeshData unwelded(const MeshData& m) {
  MeshData out;
  for (std::uint32_t i : m.indices) {
    out.positions.push_back(m.positions[i]);
    out.normals.push_back(m.normals[i]);
    out.indices.push_back(std::uint32_t(out.positions.size() - 1));
  }
  return out;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  Camera standard = looking({1.2f, 1.0f, 2.6f}, {0, 0, 0});
  out.push_back(make("slivers", sliverDisc(), looking({0.3f, 0.2f, 2.5f}, {0, 0, 0})));
  {
    // Tiny triangles: a sphere of radius 1e-6 beside a unit one, and the camera 1e-5 from it.
    Case c = make("tiny", io::makeIcosphere(2, 1e-6f), looking({0, 0, 4e-6f}, {0, 0, 0}, 1e-7f, 1e-4f));
    c.lights = {Light{}};
    c.lights[0].position = {2e-6f, 3e-6f, 5e-6f};
    out.push_back(c);
  }
  for (float far : {1e5f, 1e6f, 1e7f}) {
    // Huge coordinates in the vertex data itself, the camera following.
    Vec3 at{far, -far * 0.5f, far * 0.25f};
    Case c = make("offset 1e" + std::to_string(int(std::log10(far) + 0.5f)), offset(io::makeIcosphere(2), at),
                  looking(at + Vec3{1.2f, 1.0f, 2.6f}, at));
    for (auto& l : c.lights) l.position = l.position + at;
    out.push_back(c);
  }
  {
    // A floor crossing the near plane and running behind the eye.
    Case c = make("near plane", io::makePlane(8, 40.0f), looking({0, 0.3f, 0}, {0, 0.1f, -3}, 0.1f, 100));
    c.closed = false;
    out.push_back(c);
  }
  {
    MeshData m = io::makeIcosphere(1);
    m.texCoords.clear();
    std::uint32_t n = std::uint32_t(m.positions.size());
    m.positions.push_back(m.positions[0]);  // zero-area: repeated and collinear corners
    m.normals.push_back(m.normals[0]);
    m.indices.insert(m.indices.end(), {0, n, 0, 1, 1, 1, 0, 1, n});
    m.positions.push_back((m.positions[0] + m.positions[1]) * 0.5f);
    m.normals.push_back({0, 0, 0});
    m.indices.insert(m.indices.end(), {0, 1, n + 1});
    out.push_back(make("zero area", m, standard));
  }
  out.push_back(make("duplicate vertices", unwelded(io::makeIcosphere(2)), standard));
  {
    MeshData m = io::makeUvSphere(12, 6);
    std::mt19937 rng(3);
    for (std::size_t i = 0; i < m.normals.size(); ++i)
      m.normals[i] =
          i % 7 == 0 ? Vec3{0, 0, 0} : m.normals[i] * std::uniform_real_distribution<float>(1e-3f, 1e3f)(rng);
    out.push_back(make("non-unit and zero normals", m, standard));
  }
  for (float s : {1.0f, 1024.0f}) {
    Case c = make("shininess " + std::to_string(int(s)), io::makeUvSphere(12, 6), standard);
    c.material.shininess = s;
    out.push_back(c);
  }
  {
    Case c = make("lights inside", io::makeTorus(16, 8), standard);
    c.lights = testLights(3);
    c.lights[0].position = {0, 0, 0};  // at the centre of the hole
    c.lights[1].position = c.mesh.positions[5];  // exactly on a vertex
    c.lights[2].position = {1.0f, 0, 0};  // inside the tube
    out.push_back(c);
  }
  return out;
}

const std::vector<NamedConfig> kModes = {{"phong", phongConfig()},
                                         {"gouraud", gouraudConfig()},
                                         {"subdiv 2", subdivisionConfig(2)},
                                         {"subdiv 7", subdivisionConfig(7)},
                                         {"subdiv 64", subdivisionConfig(64)},
                                         {"lattice 9", subdivisionConfig(9, TessellationPattern::Lattice)},
                                         {"adaptive", adaptiveConfig()},
                                         {"mixed", mixedConfig()},
                                         {"quadratic", quadraticConfig()}};

TEST(Adversarial, NoNanNoGlErrorNoCrack) {
  auto target = OffscreenTarget::create(context(), kSize, kSize);
  ASSERT_TRUE(target);
  int debugErrorsBefore = context().debugErrorCount();
  for (const Case& k : cases()) {
    auto mesh = Mesh::create(context(), k.mesh);
    ASSERT_TRUE(mesh) << k.name << ": " << mesh.error();
    auto render = [&](Config c) {
      SCOPED_TRACE(k.name);
      c.extraDefines = {"FDPHONG_MARK_NONFINITE"};
      return renderFrame(c, View{k.camera, k.lights, k.material}, *mesh, *target, {0, 0, 0}, k.model).image;
    };
    Image coverage = render(subdivisionConfig(1));
    EXPECT_GT(coveredPixels(coverage), 0) << k.name << ": the case must draw something";
    for (const NamedConfig& m : kModes) {
      Image image = render(m.config);
      EXPECT_EQ(countColour(image, 255, 0, 255), 0) << k.name << ", " << m.name << ": NaN or Inf pixels";
      if (k.closed && m.config.mode == ShadingMode::Subdivision) {
        long cracks = crackPixels(coverage, image);
        EXPECT_EQ(cracks, 0) << k.name << ", " << m.name;
        if (cracks) (void)writePng(outputDirectory() + "/adversarial-" + k.name + "-" + m.name + ".png", image);
      }
      EXPECT_EQ(context().drainErrors(), "") << k.name << ", " << m.name;
    }
  }
  EXPECT_EQ(context().debugErrorCount(), debugErrorsBefore) << "KHR_debug reported errors";
  EXPECT_TRUE(gl().logErrors.empty());
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
