// The same small closed mesh far from the origin (1e6 units, as georeferenced and CAD data are)
// must render as it does at the origin, in every mode, and every mode must cover the same pixels:
//   - placed by the host's model matrix, seen by a camera beside it (the view and the model carry
//     the large translations; fdphong composes them in double so they cancel before rounding);
//   - loaded from an OBJ whose coordinates are 1e6 (the loader parses in double and re-centres the
//     object, the offset moving into its transform).
// Coverage IoU against the render at the origin >= 0.98, and 0 crack pixels against per-pixel
// Phong's coverage (the same clip-position expression in every mode).
#include "drawing.hpp"
#include "gl_fixture.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <cstdio>
#include <string>

namespace fdphong::testing {
namespace {

constexpr int kSize = 160;
const Vec3d kFar{1.0e6 + 0.3, -0.5e6 + 0.7, 0.25e6 + 0.1};
const Vec3d kEyeOffset{1.2, 1.0, 2.6};

double coverageIoU(const Image& a, const Image& b) {
  long both = 0, either = 0;
  for (std::size_t i = 3; i < a.pixels.size() && i < b.pixels.size(); i += 4) {
    bool x = a.pixels[i] != 0, y = b.pixels[i] != 0;
    both += x && y;
    either += x || y;
  }
  return either ? double(both) / double(either) : 0.0;
}

std::vector<NamedConfig> everyMode() {
  Config singleSpace = subdivisionConfig(4);
  singleSpace.dualSpace = false;
  Config mixedPerTriangle = mixedConfig();
  mixedPerTriangle.clusters = false;
  return {{"phong", phongConfig()},
          {"gouraud", gouraudConfig()},
          {"subdiv 1", subdivisionConfig(1)},
          {"subdiv 4", subdivisionConfig(4)},
          {"subdiv 16", subdivisionConfig(16)},
          {"lattice 6", subdivisionConfig(6, TessellationPattern::Lattice)},
          {"adaptive", adaptiveConfig()},
          {"conventional 4", conventionalConfig(4)},
          {"single space 4", singleSpace},
          {"mixed", mixedConfig()},
          {"mixed per triangle", mixedPerTriangle},
          {"quadratic", quadraticConfig()}};
}

// Camera looking at `at` from at + kEyeOffset, composed in double.
Camera cameraAt(Vec3d at) {
  Camera c;
  c.view = lookAt(Vec3d{at.x + kEyeOffset.x, at.y + kEyeOffset.y, at.z + kEyeOffset.z}, at, {0, 1, 0});
  c.projection = perspective(0.8f, 1.0f, 0.05f, 100.0f);
  c.viewportWidth = c.viewportHeight = kSize;
  return c;
}

std::vector<Light> lightsAt(Vec3d at) {
  std::vector<Light> lights = testLights(2);
  for (auto& l : lights)
    l.position = Vec3{float(at.x + l.position.x), float(at.y + l.position.y), float(at.z + l.position.z)};
  return lights;
}

class FarFromOrigin : public OffscreenTest {
 protected:
  FarFromOrigin() : OffscreenTest(kSize, kSize) {}
  Image draw(const Mesh& mesh, const Config& c, const Camera& camera, const std::vector<Light>& lights,
             const Mat4& model) {
    return renderFrame(c, View{camera, lights, Material{}}, mesh, *target, {0, 0, 0}, model).image;
  }
  // Renders the mesh at the origin and far away in every mode; checks IoU and cracks vs Phong.
  // Every mode covers Phong's pixels: no background inside Phong's coverage (eroded by 1).
  void everyModeCoversPhong(const std::string& what, const Mesh& mesh, const Camera& camera,
                            const std::vector<Light>& lights, const Mat4& model) {
    Image phong;
    for (const NamedConfig& m : everyMode()) {
      Image image = draw(mesh, m.config, camera, lights, model);
      if (m.config.mode == ShadingMode::Phong) phong = image;
      long cracks = crackPixels(phong, image);
      EXPECT_EQ(cracks, 0) << what << ", " << m.name << ": background inside Phong's coverage";
      if (cracks) (void)writePng(outputDirectory() + "/far-" + what + "-" + m.name + ".png", image);
    }
  }
  void compare(const std::string& what, const Mesh& nearMesh, const Mat4& nearModel, const Mesh& farMesh,
               const Mat4& farModel) {
    Camera nearCamera = cameraAt({0, 0, 0}), farCamera = cameraAt(kFar);
    std::vector<Light> nearLights = lightsAt({0, 0, 0}), farLights = lightsAt(kFar);
    Image nearPhong, farPhong;
    for (const NamedConfig& m : everyMode()) {
      Image nearImage = draw(nearMesh, m.config, nearCamera, nearLights, nearModel);
      Image farImage = draw(farMesh, m.config, farCamera, farLights, farModel);
      if (m.config.mode == ShadingMode::Phong) {
        nearPhong = nearImage;
        farPhong = farImage;
      }
      double iou = coverageIoU(nearImage, farImage);
      std::printf("%s, %s: coverage IoU %.4f\n", what.c_str(), m.name.c_str(), iou);
      EXPECT_GE(iou, 0.98) << what << ", " << m.name;
      // Every mode covers Phong's pixels: no background inside Phong's coverage (eroded by 1).
      EXPECT_EQ(crackPixels(nearPhong, nearImage), 0) << what << ", " << m.name << " at the origin";
      EXPECT_EQ(crackPixels(farPhong, farImage), 0) << what << ", " << m.name << " far from the origin";
      if (iou < 0.98) (void)writePng(outputDirectory() + "/far-" + what + "-" + m.name + ".png", farImage);
    }
    EXPECT_EQ(context().drainErrors(), "");
  }
};

TEST_F(FarFromOrigin, PlacedByTheModelMatrix) {
  auto mesh = Mesh::create(context(), io::makeIcosphere(2));
  ASSERT_TRUE(mesh);
  compare("model matrix", *mesh, Mat4::identity(), *mesh, translation(kFar));
}

TEST_F(FarFromOrigin, LoadedFromAnObjWithLargeCoordinates) {
  MeshData sphere = io::makeIcosphere(2);
  auto objText = [&](Vec3d offset) {
    std::string text = "# icosphere\n";
    char line[160];
    for (Vec3 p : sphere.positions) {
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", offset.x + double(p.x), offset.y + double(p.y),
                    offset.z + double(p.z));
      text += line;
    }
    for (Vec3 n : sphere.normals) {
      std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", double(n.x), double(n.y), double(n.z));
      text += line;
    }
    for (std::size_t i = 0; i + 2 < sphere.indices.size(); i += 3) {
      std::uint32_t a = sphere.indices[i] + 1, b = sphere.indices[i + 1] + 1, c = sphere.indices[i + 2] + 1;
      std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", a, a, b, b, c, c);
      text += line;
    }
    return text;
  };
  std::string nearText = objText({0, 0, 0}), farText = objText(kFar);
  auto nearScene = io::loadObjFromMemory(nearText.data(), nearText.size(), "near.obj");
  auto farScene = io::loadObjFromMemory(farText.data(), farText.size(), "far.obj");
  ASSERT_TRUE(nearScene) << nearScene.error();
  ASSERT_TRUE(farScene) << farScene.error();
  ASSERT_EQ(nearScene->objects.size(), 1u);
  ASSERT_EQ(farScene->objects.size(), 1u);
  auto nearMesh = Mesh::create(context(), nearScene->objects[0].mesh);
  auto farMesh = Mesh::create(context(), farScene->objects[0].mesh);
  ASSERT_TRUE(nearMesh);
  ASSERT_TRUE(farMesh);
  compare("obj", *nearMesh, nearScene->objects[0].transform, *farMesh, farScene->objects[0].transform);
}

// The vertex data itself at 1e6 (float positions, 1/16 unit apart there): the shape is the data's,
// no IoU can be asked of it, but every mode must still cover exactly Phong's pixels, since the
// camera's and the data's translations now meet in the shader (model-view then projection).
TEST_F(FarFromOrigin, VertexDataFarAwayEveryModeAgrees) {
  MeshData sphere = io::makeIcosphere(2);
  for (Vec3& p : sphere.positions) p = Vec3{float(kFar.x + p.x), float(kFar.y + p.y), float(kFar.z + p.z)};
  auto mesh = Mesh::create(context(), sphere);
  ASSERT_TRUE(mesh);
  everyModeCoversPhong("vertex data", *mesh, cameraAt(kFar), lightsAt(kFar), Mat4::identity());
  // A host whose view matrix is float and whose model carries the offset: the same agreement.
  auto nearMesh = Mesh::create(context(), io::makeIcosphere(2));
  ASSERT_TRUE(nearMesh);
  Camera camera = cameraAt(kFar);
  for (double& v : camera.view.m) v = double(float(v));  // as a float-only host would hand it over
  everyModeCoversPhong("float view", *nearMesh, camera, lightsAt(kFar), translation(kFar));
  EXPECT_EQ(context().drainErrors(), "");
}

// Phong and Gouraud draw the same base triangles through the same clip-position expression, so
// they cover exactly the same pixels, bit for bit: near the origin and far from it (placed by the
// model matrix, and as vertex data at 1e6). A different expression (the model-view-projection
// multiplied first, as a textbook vertex shader does) moves vertices by rounding and flips pixel
// centres along the edges; a dense mesh at 512x512 has enough of them to show it.
TEST_F(FarFromOrigin, PhongAndGouraudCoverExactlyTheSamePixels) {
  constexpr int kLarge = 512;
  auto big = OffscreenTarget::create(context(), kLarge, kLarge);
  ASSERT_TRUE(big);
  MeshData sphere = io::makeIcosphere(5);
  auto nearMesh = Mesh::create(context(), sphere);
  for (Vec3& p : sphere.positions) p = Vec3{float(kFar.x + p.x), float(kFar.y + p.y), float(kFar.z + p.z)};
  auto farData = Mesh::create(context(), sphere);
  ASSERT_TRUE(nearMesh);
  ASSERT_TRUE(farData);
  struct Case {
    const char* what;
    const Mesh& mesh;
    Vec3d at;
    Mat4 model;
  };
  const Case cases[] = {{"at the origin", *nearMesh, {0, 0, 0}, Mat4::identity()},
                        {"placed far away", *nearMesh, kFar, translation(kFar)},
                        {"vertex data far away", *farData, kFar, Mat4::identity()}};
  for (const Case& c : cases) {
    Camera camera = cameraAt(c.at);
    camera.viewportWidth = camera.viewportHeight = kLarge;
    const View view{camera, lightsAt(c.at), Material{}};
    const Image phong = renderFrame(phongConfig(), view, c.mesh, *big, {0, 0, 0}, c.model).image;
    const Image gouraud = renderFrame(gouraudConfig(), view, c.mesh, *big, {0, 0, 0}, c.model).image;
    const ImageComparison e = compareImages(phong, gouraud);
    EXPECT_GT(e.coveredPixels, 50000) << c.what;
    EXPECT_EQ(e.coverageDifferences, 0) << c.what << ": pixels covered by one mode only";
  }
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
