// Closed meshes of long thin triangles (a few rings, many segments: CAD cylinders, lathe objects)
// at every level 1..64 and adaptive, with the default batching and with one draw asked for: no
// crack pixel (background inside the level-1 coverage). A regression test for wedges of such
// meshes that vanished at high levels: Mesa's draw module keeps one run of the evaluation stage in
// 16-bit indices, so a draw whose subdivided patches generated more than 65536 vertices misdrew
// (ContextInfo::maxTessellatedVerticesPerRun; the renderer now sizes its draws under it). The
// negative control draws with that limit switched off and must see the holes, so the detector
// and the scene are shown able to catch the defect.
#include "drawing.hpp"
#include "gl_fixture.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <climits>
#include <cmath>

namespace fdphong::testing {
namespace {

constexpr int kSize = 128;

// A closed, welded lathe around the y axis: two pole vertices and `rings - 1` circles of
// `segments` vertices (the seam is welded too). Every band is `segments` slivers of aspect about
// (pi / rings) / (2 pi / segments * sin(theta)); normals are the sphere's. Triangles are emitted
// band by band, so the slivers that hold a highlight are neighbours in the index buffer too.
MeshData lathe(int rings, int segments) {
  MeshData m;
  const float pi = 3.14159265358979f;
  m.positions.push_back({0, 1, 0});
  for (int r = 1; r < rings; ++r) {
    float theta = pi * float(r) / float(rings);
    for (int s = 0; s < segments; ++s) {
      float phi = 2 * pi * float(s) / float(segments);
      m.positions.push_back({std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)});
    }
  }
  m.positions.push_back({0, -1, 0});
  m.normals = m.positions;
  auto ring = [&](int r, int s) { return std::uint32_t(1 + (r - 1) * segments + (s % segments)); };
  const std::uint32_t south = std::uint32_t(m.positions.size() - 1);
  for (int s = 0; s < segments; ++s) m.indices.insert(m.indices.end(), {0u, ring(1, s + 1), ring(1, s)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      std::uint32_t a = ring(r, s), b = ring(r, s + 1), c = ring(r + 1, s), d = ring(r + 1, s + 1);
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  for (int s = 0; s < segments; ++s)
    m.indices.insert(m.indices.end(), {south, ring(rings - 1, s), ring(rings - 1, s + 1)});
  return m;
}

struct Sliver {
  int rings, segments;
};

class Slivers : public OffscreenTest {
 protected:
  Slivers() : OffscreenTest(kSize, kSize) {}
  Image draw(const Context& ctx, const Mesh& mesh, Config c, int frames = 2) {
    auto r = Renderer::create(ctx, c);
    EXPECT_TRUE(r) << r.error();
    if (!r) return {};
    // A close look at the equator (fovy 4 degrees): a few dozen slivers of each band in view, the
    // rest of the mesh culled in the control stage, so every level up to 64 stays affordable.
    View view{orbitCamera(20, 10, 2.8f, kSize, kSize, 4.0f), testLights(2), Material{}};
    view.material.shininess = 64;
    applyView(*r, view);
    // Default batching: two frames, as a host draws them; the second sizes its patch draws from
    // the first one's measured triangles per patch, read with the first frame's Stats (the path on
    // which the holes were first seen).
    Frame frame;
    for (int i = 0; i < frames; ++i) {
      frame = drawFrame(*r, mesh, *target, {0, 0, 0});
      EXPECT_TRUE(frame.status) << frame.status.error();
    }
    return frame.image;
  }
  static Config subdivision(int level, bool oneDraw) {
    Config c = subdivisionConfig(level);
    if (oneDraw) c.batchTriangleBudget = INT_MAX;  // as if the host asked for a single draw
    return c;
  }
};

TEST_F(Slivers, ClosedLathesStayClosedAtEveryLevel) {
  for (Sliver s : {Sliver{4, 256}, Sliver{3, 512}, Sliver{2, 1024}}) {
    const std::string name = "lathe " + std::to_string(s.rings) + "x" + std::to_string(s.segments);
    auto mesh = Mesh::create(context(), lathe(s.rings, s.segments));
    ASSERT_TRUE(mesh) << name;
    Image coverage = draw(context(), *mesh, subdivision(1, false));
    for (bool oneDraw : {false, true}) {
      const char* batching = oneDraw ? "one draw" : "default batching";
      long total = 0;
      std::string failures;
      for (int level = 1; level <= 64; ++level) {
        Image image = draw(context(), *mesh, subdivision(level, oneDraw), oneDraw ? 1 : 2);
        long cracks = crackPixels(coverage, image);
        total += cracks;
        if (cracks) {
          failures += " L" + std::to_string(level) + ":" + std::to_string(cracks);
          (void)writePng(outputDirectory() + "/sliver-" + std::to_string(s.rings) + "x" + std::to_string(s.segments) +
                             "-" + std::to_string(level) + (oneDraw ? "-one" : "") + ".png",
                         image);
        }
      }
      Config adaptive = subdivision(1, oneDraw);
      adaptive.adaptive = true;
      for (float errorTarget : {0.5f, 2.0f}) {
        adaptive.errorTarget = errorTarget;
        long cracks = crackPixels(coverage, draw(context(), *mesh, adaptive));
        total += cracks;
        if (cracks) failures += " adaptive(" + std::to_string(errorTarget) + "):" + std::to_string(cracks);
      }
      EXPECT_EQ(total, 0) << name << ", " << batching << ": crack pixels at" << failures;
    }
  }
  EXPECT_EQ(context().drainErrors(), "");
  EXPECT_TRUE(gl().logErrors.empty());
}

// Negative control: with the driver limit switched off (a context that assumes no limit) the same
// scene at level 64 in one draw must show the holes, where the limited context shows none. On a
// renderer without the limit (a hardware driver) there is nothing to show: the test says so.
TEST_F(Slivers, WithoutTheRunLimitTheDriverDropsTriangles) {
  if (context().info().maxTessellatedVerticesPerRun == 0) {
    std::printf("NOTE: %s has no known tessellated-vertex limit per run; the negative control does not apply\n",
                context().info().renderer.c_str());
    return;
  }
  ContextOptions unlimited;
  unlimited.tessellatedVerticesPerRun = 0;
  auto raw = Context::create(gl().headless->getProcAddress(), unlimited);
  ASSERT_TRUE(raw) << raw.error();
  ASSERT_EQ(raw->info().maxTessellatedVerticesPerRun, 0u);
  auto mesh = Mesh::create(context(), lathe(3, 512));
  ASSERT_TRUE(mesh);
  Image coverage = draw(context(), *mesh, subdivision(1, false));
  long limited = crackPixels(coverage, draw(context(), *mesh, subdivision(64, true), 1));
  Image broken = draw(*raw, *mesh, subdivision(64, true), 1);
  long withoutLimit = crackPixels(coverage, broken);
  (void)writePng(outputDirectory() + "/sliver-without-run-limit.png", broken);
  std::printf("lathe 3x512 at level 64, one draw: %ld crack pixels with the run limit, %ld without\n", limited,
              withoutLimit);
  EXPECT_EQ(limited, 0);
  EXPECT_GT(withoutLimit, 100) << "the driver defect the run limit avoids is no longer seen: re-measure it";
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
