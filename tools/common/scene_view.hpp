// What fdphong-render, fdphong-bench and fdphong-viewer share: a scene uploaded to the GPU, the
// default camera and lights, and one frame drawn with its statistics summed over objects.
#pragma once

#include <fdphong/fdphong.hpp>
#include <fdphong/io.hpp>

#include <memory>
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

/// Draws every object; statistics summed over the objects' draws.
Status drawScene(Renderer& renderer, const GpuScene& scene, Stats& total, float shininessOverride = 0);

/// Median of `frames` timed frames (after `warmup` untimed ones), each clear + drawScene + finish, in ms.
struct FrameTiming {
  double medianMs = 0;
  double gpuMs = -1;   ///< median GL_TIME_ELAPSED summed over the frame's draws, -1 if unmeasured
  Stats stats;         ///< of the last frame
  /// Programs built during the warm-up frames and during the timed ones (0 once every variant
  /// the scene needs is cached), and the build time of all of them.
  std::uint64_t programsBuiltWarmup = 0, programsBuiltTimed = 0;
  double programBuildMs = 0;
};
Result<FrameTiming> timeFrames(const Context& context, Renderer& renderer, const GpuScene& scene,
                               OffscreenTarget& target, Vec3 background, int warmup, int frames,
                               float shininessOverride = 0);

}  // namespace fdphong::tools
