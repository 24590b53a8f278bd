// What fdphong-render, fdphong-bench and fdphong-viewer share: a scene uploaded to the GPU, the
// default camera and lights, and one frame drawn with its statistics summed over objects.
#pragma once

#include <fdphong/fdphong.hpp>
#include <fdphong/io.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fdphong::tools {

struct GpuScene {
  std::vector<Mesh> meshes;
  std::vector<Texture> textures;
  std::vector<Material> materials;  ///< per object, baseColourTexture resolved
  std::vector<Mat4> transforms;
  std::size_t triangles = 0;
};

/// Uploads every object and texture of `scene`.
Result<GpuScene> upload(const Context& context, const io::Scene& scene);

/// Azimuth/elevation in degrees around the scene's bounding-sphere centre. distance <= 0 frames
/// the bounds (the whole scene fits the vertical field of view with a margin).
Camera orbitCamera(const io::Scene& scene, float azimuthDegrees, float elevationDegrees, float distance, int width,
                   int height);

/// `count` deterministic point lights on a ring above and in front of the scene, scaled to it.
std::vector<Light> defaultLights(const io::Scene& scene, int count);

/// Draws every object as one frame. With `total`, the frame's statistics (Renderer::frameStats),
/// read once after the frame has finished (`context` waits for it once, not for each draw).
/// nullptr: nothing is read, nothing waits.
Status drawScene(const Context& context, Renderer& renderer, const GpuScene& scene, Stats* total,
                 float shininessOverride = 0);

/// The frame of `config` drawn again with Config::lightPerPixel (its own triangles lit per pixel,
/// the reference compareImages(reference, test, sameTriangles) tells flips by) into `target`,
/// cleared to `background`: its image if it generated `primitives` (the frame's own count), else
/// none, and none for Phong's own mode.
Result<std::optional<Image>> litPerPixelFrame(const Context& context, Renderer& renderer, const GpuScene& scene,
                                              OffscreenTarget& target, Config config, Vec3 background,
                                              std::uint64_t primitives, float shininessOverride = 0);

/// Median of `frames` timed frames (after `warmup` untimed ones), each clear + drawScene + finish,
/// in ms. The timed frames read no statistics (see drawScene); the warm-up frames and one untimed
/// frame after the timed ones do, for the counts and the GPU time.
struct FrameTiming {
  double medianMs = 0;
  double gpuMs = -1;  ///< GL_TIME_ELAPSED summed over the draws of the frame after timing, -1 if unmeasured
  Stats stats;  ///< of the frame after timing
  /// Programs built during the warm-up frames (and their build time), and the programs the
  /// renderer gained during the timed ones (0: nothing recompiles from frame to frame).
  std::uint64_t programsBuiltWarmup = 0, programsBuiltTimed = 0;
  double programBuildMs = 0;
  /// Under a FrameBudget: the error target it ended at and the frames it took to settle (0: it
  /// did not); medianMs is then the median of the last frames (the last half, at most 10).
  bool budgeted = false;
  float errorTarget = 0;
  std::size_t framesToSettle = 0;
};
Result<FrameTiming> timeFrames(const Context& context, Renderer& renderer, const GpuScene& scene,
                               OffscreenTarget& target, Vec3 background, int warmup, int frames,
                               float shininessOverride = 0, FrameBudget* budget = nullptr);

}  // namespace fdphong::tools
