#include "orbit.hpp"

#include <algorithm>
#include <cmath>

namespace fdphong::viewer {
namespace {
constexpr float kDegrees = 3.14159265358979f / 180.0f;
constexpr float kFovY = 40.0f;  // as tools::orbitCamera

Vec3 direction(float azimuth, float elevation) {
  return {std::cos(elevation * kDegrees) * std::sin(azimuth * kDegrees), std::sin(elevation * kDegrees),
          std::cos(elevation * kDegrees) * std::cos(azimuth * kDegrees)};
}
}  // namespace

Vec3 sceneCentre(const io::Scene& s) { return (s.boundsMin + s.boundsMax) * 0.5f; }
float sceneRadius(const io::Scene& s) { return std::max(1e-6f, length(s.boundsMax - s.boundsMin) * 0.5f); }

float Orbit::frameDistance(const io::Scene& scene, int width, int height) {
  float aspect = float(std::max(width, 1)) / float(std::max(height, 1));
  float halfFov = 0.5f * kFovY * kDegrees;
  float fit = std::min(std::sin(halfFov), std::sin(std::atan(std::tan(halfFov) * aspect)));
  return 0.8f * sceneRadius(scene) / fit;
}

Vec3 Orbit::eye(const io::Scene& scene, int width, int height) const {
  float d = distance > 0 ? distance : frameDistance(scene, width, height);
  return sceneCentre(scene) + pan + direction(azimuth, elevation) * d;
}

Camera Orbit::camera(const io::Scene& scene, int width, int height) const {
  // The eye relative to the scene's centre in float (small), the centre itself in double, so a
  // scene far from the origin is framed as exactly as one at the origin.
  float frame = distance > 0 ? distance : frameDistance(scene, width, height);
  Vec3 relative = pan + direction(azimuth, elevation) * frame;
  Vec3d at = scene.boundsCentre;
  float radius = sceneRadius(scene);
  float d = length(relative);
  float own = length(relative - pan);
  Camera c;
  c.view = lookAt(Vec3d{at.x + relative.x, at.y + relative.y, at.z + relative.z},
                  Vec3d{at.x + pan.x, at.y + pan.y, at.z + pan.z}, {0, 1, 0});
  float zNear = std::max(d - radius * 1.5f, own * 0.01f);
  float zFar = d + radius * 1.5f;
  c.projection = perspective(kFovY * kDegrees, float(std::max(width, 1)) / float(std::max(height, 1)), zNear, zFar);
  c.viewportWidth = width;
  c.viewportHeight = height;
  return c;
}

void Orbit::rotate(float dx, float dy) {
  azimuth = std::fmod(azimuth - dx * 0.4f, 360.0f);
  elevation = std::clamp(elevation + dy * 0.4f, -89.0f, 89.0f);
}

void Orbit::movePan(const io::Scene& scene, float dx, float dy, int width, int height) {
  float d = distance > 0 ? distance : frameDistance(scene, width, height);
  float perPixel = 2.0f * d * std::tan(0.5f * kFovY * kDegrees) / float(std::max(height, 1));
  Vec3 forward = direction(azimuth, elevation) * -1.0f;  // from the eye towards the centre
  Vec3 right = normalize(cross(forward, {0, 1, 0}));
  Vec3 up = cross(right, forward);
  pan = pan - right * (dx * perPixel) + up * (dy * perPixel);
}

void Orbit::zoom(const io::Scene& scene, float steps, int width, int height) {
  float d = distance > 0 ? distance : frameDistance(scene, width, height);
  float r = sceneRadius(scene);
  distance = std::clamp(d * std::pow(0.9f, steps), r * 0.05f, r * 50.0f);
}

}  // namespace fdphong::viewer
