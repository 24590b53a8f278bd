// Closed meshes nobody tuned fdphong for (the corpus's jittered blobs, builtin:blob:SEED), with
// every default on (H-test, culling, clipping, the cluster tier, 8 lights), against per-pixel
// Phong: at every uniform level 1..64 and at adaptive targets 0.5..4, no pixel inside Phong's
// coverage shows the background (crackPixels: a hole, not a silhouette), and the pixels that moved
// with a silhouette (ImageComparison::silhouetteFlips: generated vertices lie on a base edge only
// up to rounding, and the rasteriser snaps them to its own grid) stay a handful per frame.
//
// The "interior pixel at L63-64" once reported on blob:2 at 384x384 is a silhouette flip (its
// neighbours are background in Phong's image too): counted here as a flip, not as a crack. With
// naive forward differences (recovery off) this sweep finds crack pixels (seen: L41 and L59 at
// 192x192).
#include "drawing.hpp"
#include "gl_fixture.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/io.hpp>
#include <fdphong/metrics.hpp>

namespace fdphong::testing {
namespace {

struct Sweep {
  int seed, size, firstLevel;
};

// Silhouette pixels of an image: covered, with a background 4-neighbour.
long silhouettePixels(const Image& image) {
  long count = 0;
  auto covered = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < image.width && y < image.height && image.at(x, y)[3] != 0;
  };
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      count += covered(x, y) && (!covered(x - 1, y) || !covered(x + 1, y) || !covered(x, y - 1) || !covered(x, y + 1));
  return count;
}

TEST(ClosedBlobs, NoCrackAtAnyLevelAndFewSilhouetteFlips) {
  // Three seeds at 192x192 at every level; two at 384x384 (the size the flip was seen at) from 48.
  const Sweep sweeps[] = {{1, 192, 1}, {2, 192, 1}, {3, 192, 1}, {2, 384, 48}, {4, 384, 48}};
  long frames = 0, flips = 0, worstFlips = 0;
  double worstShare = 0;
  for (const Sweep& s : sweeps) {
    const std::string name = "blob:" + std::to_string(s.seed);
    SCOPED_TRACE(name + " at " + std::to_string(s.size));
    auto mesh = builtinMesh(name);
    ASSERT_TRUE(mesh) << mesh.error();
    auto target = OffscreenTarget::create(context(), s.size, s.size);
    ASSERT_TRUE(target);
    View view{orbitCamera(30, 20, 3.2f, s.size, s.size), testLights(8), Material{}};
    view.material.shininess = 64;
    const Frame phong = renderFrame(phongConfig(), view, *mesh, *target, {0, 0, 0});
    const long silhouette = silhouettePixels(phong.image);
    ASSERT_GT(silhouette, s.size);  // the blob fills a good part of the view
    std::vector<std::pair<std::string, Config>> configs;
    for (int level = s.firstLevel; level <= 64; ++level)
      configs.push_back({"L" + std::to_string(level), subdivisionConfig(level)});
    for (float errorTarget : {0.5f, 1.0f, 2.0f, 4.0f})
      configs.push_back({"adaptive " + std::to_string(errorTarget), adaptiveConfig(errorTarget)});
    for (const auto& [what, config] : configs) {
      const Frame frame = renderFrame(config, view, *mesh, *target, {0, 0, 0});
      const ImageComparison c = compareImages(phong.image, frame.image);
      ++frames;
      flips += c.silhouetteFlips;
      worstFlips = std::max(worstFlips, c.silhouetteFlips);
      worstShare = std::max(worstShare, double(c.silhouetteFlips) / double(silhouette));
      if (c.crackPixels != 0) {
        (void)writePng(outputDirectory() + "/crack-" + name + "-" + std::to_string(s.size) + "-" + what + ".png",
                       frame.image);
        ADD_FAILURE() << what << ": " << c.crackPixels << " crack pixels (picture in " << outputDirectory() << ")";
      }
      // A flip needs a pixel centre within rounding (~1/256 pixel) of a silhouette edge: of the
      // order of one silhouette pixel in a hundred even if every edge were off by a whole step.
      EXPECT_LE(c.silhouetteFlips, std::max(4L, silhouette / 100))
          << what << ": " << c.silhouetteFlips << " flips on " << silhouette << " silhouette pixels";
    }
  }
  std::printf(
      "closed blobs: %ld frames, %ld silhouette flips in all, at most %ld in a frame (%.2f%% of its silhouette)\n",
      frames, flips, worstFlips, 100.0 * worstShare);
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
