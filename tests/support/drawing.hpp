// Drawing a scene in the GL tests: the configurations their mode tables are made of, what a
// renderer is given besides the mesh (a View), one frame drawn into an offscreen target (the image
// and the Stats), and the few image facts the tests assert on (coverage, equality).
#pragma once

#include "gl_fixture.hpp"

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace fdphong::testing {

/// A configuration with the name a test reports it by (and names its artefacts after).
struct NamedConfig {
  std::string name;
  Config config;
};

// The configurations the tests' tables are built from; every field not named is the default.
Config phongConfig();
Config gouraudConfig();
/// The paper's rivals: mixed shading (Phong where a highlight may be, else Gouraud) and quadratic
/// interpolation of six samples per triangle.
Config mixedConfig();
Config quadraticConfig();
/// Uniform subdivision at `level` (the default filters: H-test, culling, clipping).
Config subdivisionConfig(int level, TessellationPattern pattern = TessellationPattern::Native);
/// Subdivision with adaptive per-edge levels.
Config adaptiveConfig(float errorTarget = Config{}.errorTarget);
/// The in-GPU conventional baseline at `level`.
Config conventionalConfig(int level);

/// What a renderer is given besides the mesh.
struct View {
  Camera camera;
  std::vector<Light> lights = testLights(1);
  Material material;
};
/// setCamera, setLights and setMaterial; a refused light set or material fails the test.
void applyView(Renderer& renderer, const View& view);

/// One drawn frame: the draw's status, the target's image and (after a successful draw) its Stats.
struct Frame {
  Status status;
  Image image;
  Stats stats;
};
/// Clears `target` to `background` with alpha 0 (so coverage can be read back), draws `mesh` with
/// `model` and reads the image, then the Stats when the draw succeeded.
Frame drawFrame(Renderer& renderer, const Mesh& mesh, OffscreenTarget& target, Vec3 background,
                const Mat4& model = Mat4::identity());
/// drawFrame for a host's VAO: `indexCount` indices of `indexSize` bytes through drawVertexArray.
Frame drawVertexArrayFrame(Renderer& renderer, std::uint32_t vertexArray, std::uint32_t indexCount, int indexSize,
                           OffscreenTarget& target, Vec3 background);
/// drawFrame with a fresh renderer for `config`, given `view`. A refused config or a failed draw
/// fails the test (the status says why; the image is then empty or the cleared target).
Frame renderFrame(const Config& config, const View& view, const Mesh& mesh, OffscreenTarget& target, Vec3 background,
                  const Mat4& model = Mat4::identity());

/// Uploads the first object of builtin scene `name` (io::builtinScene).
Result<Mesh> builtinMesh(const std::string& name);

/// Every triangle of `smooth` with its own three vertices and its face normal: every edge a crease,
/// whose two sides have the same positions and other normals (flat shading).
MeshData facetedMesh(const MeshData& smooth);
/// A closed cylinder (radius 1, height 1.6) with a smooth side and flat caps: its rims are creases
/// between the side's welded vertices and the caps' own.
MeshData cappedCylinder(int segments);
/// A unit sphere (`segments` a multiple of 4, `rings` even) whose octants alternate between two
/// smooth normal fields, each welded within itself: every edge between octants is a crease, and
/// where four octants meet (the poles, the equator at 0, 90, 180 and 270 degrees) a vertex of each
/// field has four creases, more than one vertex carries (creases.hpp: its corners get copies).
MeshData octantCreasedSphere(int segments, int rings);

/// A two-colour checker (orange and blue squares of `square` texels), opaque: the tests' base-colour texture.
Image checkerTexture(int width, int height, int square);

/// Pixels with non-zero alpha: what a render covers (the background has alpha 0).
long coveredPixels(const Image& image);
/// The same size and the same bytes.
bool sameImage(const Image& a, const Image& b);

/// The counters of Stats that two draws of the same patches must agree on (no timings, no flags).
struct PatchCounts {
  std::uint64_t patches, culledBackFace, culledFrustum, whole, subdivided, primitives;
  bool operator==(const PatchCounts& o) const;
};
PatchCounts patchCounts(const Stats& stats);
std::ostream& operator<<(std::ostream& out, const PatchCounts& counts);

/// A test fixture with one offscreen target of a fixed size, made before each test.
class OffscreenTest : public ::testing::Test {
 protected:
  OffscreenTest(int width, int height) : width_(width), height_(height) {}
  void SetUp() override;
  std::unique_ptr<OffscreenTarget> target;

 private:
  int width_, height_;
};

}  // namespace fdphong::testing
