// Orbit / pan / zoom camera around a scene, framed like fdphong-render's --camera (so a viewer
// screenshot at the default view matches a headless render of the same size).
#pragma once

#include <fdphong/io.hpp>
#include <fdphong/renderer.hpp>

namespace fdphong::viewer {

struct Orbit {
  float azimuth = 30, elevation = 20;  ///< degrees
  float distance = 0;  ///< world units; 0 = frame the scene (resolved on first use)
  Vec3 pan{0, 0, 0};  ///< offset of the orbit centre from the scene's centre

  /// Camera for a viewport of width x height pixels.
  Camera camera(const io::Scene& scene, int width, int height) const;
  /// Mouse drags, in window coordinates (height = window height in the same units).
  void rotate(float dx, float dy);
  void movePan(const io::Scene& scene, float dx, float dy, int width, int height);
  void zoom(const io::Scene& scene, float steps, int width, int height);
  /// The framing distance for this aspect.
  static float frameDistance(const io::Scene& scene, int width, int height);
  Vec3 eye(const io::Scene& scene, int width, int height) const;
};

Vec3 sceneCentre(const io::Scene& scene);
float sceneRadius(const io::Scene& scene);

}  // namespace fdphong::viewer
