#include "scene_view.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace fdphong::tools {
namespace {
constexpr float kDegrees = 3.14159265358979f / 180.0f;
constexpr float kFovY = 40.0f;

Vec3 centreOf(const io::Scene& s) { return (s.boundsMin + s.boundsMax) * 0.5f; }
float radiusOf(const io::Scene& s) { return std::max(1e-6f, length(s.boundsMax - s.boundsMin) * 0.5f); }
}  // namespace

Result<GpuScene> upload(const Context& context, const io::Scene& scene) {
  GpuScene g;
  for (const Image& image : scene.textures) {
    auto t = Texture::create(context, image);
    if (!t) return Error{t.error()};
    g.textures.push_back(std::move(t).value());
  }
  for (const io::SceneObject& o : scene.objects) {
    auto m = Mesh::create(context, o.mesh);
    if (!m) return Error{"object \"" + o.name + "\": " + m.error()};
    g.meshes.push_back(std::move(m).value());
    Material material = o.material;
    if (o.textureIndex >= 0 && std::size_t(o.textureIndex) < g.textures.size())
      material.baseColourTexture = g.textures[std::size_t(o.textureIndex)].id();
    g.materials.push_back(material);
    g.transforms.push_back(o.transform);
    g.triangles += o.mesh.triangleCount();
  }
  return g;
}

Camera orbitCamera(const io::Scene& scene, float azimuth, float elevation, float distance, int width, int height) {
  float radius = radiusOf(scene);
  float aspect = float(width) / float(height);
  float halfFov = 0.5f * kFovY * kDegrees;
  float fit = std::min(std::sin(halfFov), std::sin(std::atan(std::tan(halfFov) * aspect)));
  if (distance <= 0) distance = 0.8f * radius / fit;  // bounds are a loose sphere: 0.8 still fits the objects
  Vec3 offset = Vec3{std::cos(elevation * kDegrees) * std::sin(azimuth * kDegrees), std::sin(elevation * kDegrees),
                     std::cos(elevation * kDegrees) * std::cos(azimuth * kDegrees)} *
                distance;
  // Eye and centre in double: far from the origin a float eye would be off by up to 1/16 unit.
  Vec3d at = scene.boundsCentre;
  Camera c;
  c.view = lookAt(Vec3d{at.x + offset.x, at.y + offset.y, at.z + offset.z}, at, {0, 1, 0});
  float zNear = std::max(distance - radius * 1.5f, distance * 0.01f);
  float zFar = distance + radius * 1.5f;
  c.projection = perspective(kFovY * kDegrees, aspect, zNear, zFar);
  c.viewportWidth = width;
  c.viewportHeight = height;
  return c;
}

std::vector<Light> defaultLights(const io::Scene& scene, int count) {
  std::vector<Light> lights;
  Vec3 centre = centreOf(scene);
  float radius = radiusOf(scene);
  for (int i = 0; i < count; ++i) {
    Light l;
    float a = 0.6f + 2.39996f * float(i);  // golden angle: spread for any count
    float up = 1.2f + 0.6f * float(i % 3);
    l.position = centre + Vec3{std::sin(a) * 2.5f, up, std::cos(a) * 1.5f + 2.0f} * radius;
    float warm = float(i % 4) * 0.05f;
    l.colour = {1.0f, 0.97f - warm, 0.92f - 2 * warm};
    l.intensity = 1.1f / std::sqrt(float(std::max(count, 1)));
    lights.push_back(l);
  }
  return lights;
}

Status drawScene(const Context& context, Renderer& renderer, const GpuScene& scene, Stats* total,
                 float shininessOverride) {
  renderer.beginFrame();
  if (total) *total = Stats{};
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    Material m = scene.materials[i];
    if (shininessOverride > 0) m.shininess = shininessOverride;
    if (Status s = renderer.setMaterial(m); !s) return s;
    if (Status s = renderer.draw(scene.meshes[i], scene.transforms[i]); !s) return s;
  }
  if (!total) return Status::success();
  // The frame's statistics, read once after it finished (no wait per object).
  context.finish();
  renderer.beginFrame();
  const FrameStats& frame = renderer.frameStats();
  if (!frame.complete || frame.drawsUnmeasured > 0)
    return Error{"the frame's statistics are incomplete (" + std::to_string(frame.drawsUnmeasured) + " of " +
                 std::to_string(frame.draws) + " draws unmeasured)"};
  *total = frame.total;
  return Status::success();
}

Result<std::optional<Image>> litPerPixelFrame(const Context& context, Renderer& renderer, const GpuScene& scene,
                                              OffscreenTarget& target, Config config, Vec3 background,
                                              std::uint64_t primitives, float shininessOverride) {
  if (config.mode == ShadingMode::Phong) return std::optional<Image>();
  config.lightPerPixel = true;
  if (Status s = renderer.setConfig(config); !s) return Error{s.error()};
  target.clear(background, 0.0f);
  Stats drawn;
  if (Status s = drawScene(context, renderer, scene, &drawn, shininessOverride); !s) return Error{s.error()};
  if (drawn.primitivesGenerated != primitives) return std::optional<Image>();
  return std::optional<Image>(target.read());
}

Result<FrameTiming> timeFrames(const Context& context, Renderer& renderer, const GpuScene& scene,
                               OffscreenTarget& target, Vec3 background, int warmup, int frames,
                               float shininessOverride, FrameBudget* budget) {
  std::vector<double> wall;
  FrameTiming t;
  t.budgeted = budget != nullptr;
  std::size_t programsBefore = 0;
  for (int f = 0; f < warmup + frames + 1; ++f) {
    const bool timed = f >= warmup && f < warmup + frames;
    if (f == warmup) programsBefore = renderer.programCount();
    if (f == warmup + frames) t.programsBuiltTimed = renderer.programCount() - programsBefore;
    if (budget && renderer.config().errorTarget != budget->errorTarget()) {
      Config c = renderer.config();
      c.errorTarget = budget->errorTarget();
      if (Status s = renderer.setConfig(c); !s) return Error{s.error()};
    }
    context.finish();
    auto start = std::chrono::steady_clock::now();
    target.clear(background, 0.0f);
    if (Status s = drawScene(context, renderer, scene, timed ? nullptr : &t.stats, shininessOverride); !s)
      return Error{s.error()};
    context.finish();
    auto end = std::chrono::steady_clock::now();
    if (f < warmup) {
      t.programsBuiltWarmup += t.stats.programsBuilt;
      t.programBuildMs += t.stats.programBuildMilliseconds;
    }
    const double ms = std::chrono::duration<double, std::milli>(end - start).count();
    if (timed) wall.push_back(ms);
    if (budget && timed) budget->update(ms);  // not the warm-up: it compiles
  }
  if (budget) {
    t.errorTarget = renderer.config().errorTarget;
    t.framesToSettle = budget->framesToSettle();
    // The frames the budget is judged on: the last half, at most 10.
    const std::size_t last = std::min<std::size_t>(10, std::max<std::size_t>(1, wall.size() / 2));
    wall.erase(wall.begin(), wall.end() - std::ptrdiff_t(std::min(last, wall.size())));
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return -1.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  t.medianMs = median(wall);
  t.gpuMs = t.stats.gpuMilliseconds;
  return t;
}

}  // namespace fdphong::tools
