#include "scene_on_gpu.hpp"

#include "gl_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace fdphong::testing {

io::Scene singleObjectScene(const std::string& name, MeshData mesh) {
  io::Scene scene;
  io::SceneObject o;
  o.name = name;
  o.mesh = std::move(mesh);
  scene.objects.push_back(o);
  scene.computeBounds();
  return scene;
}

std::unique_ptr<SceneOnGpu> uploadScene(io::Scene scene, int width, int height) {
  auto s = std::make_unique<SceneOnGpu>();
  s->scene = std::move(scene);
  for (auto& image : s->scene.textures) {
    auto t = Texture::create(context(), image);
    EXPECT_TRUE(t) << t.error();
    if (!t) return nullptr;
    s->textures.push_back(std::move(t).value());
  }
  for (auto& o : s->scene.objects) {
    auto m = Mesh::create(context(), o.mesh);
    EXPECT_TRUE(m) << m.error();
    if (!m) return nullptr;
    s->meshes.push_back(std::move(m).value());
  }
  // Frame the bounds: look at the centre from azimuth 30, elevation 25.
  Vec3 lo = s->scene.boundsMin, hi = s->scene.boundsMax;
  Vec3 centre = (lo + hi) * 0.5f;
  float radius = std::max(length(hi - lo) * 0.5f, 1e-3f);
  float distance = radius / std::sin(0.5f * 40.0f * 3.14159265f / 180.0f) * 0.85f;
  const float az = 30 * 3.14159265f / 180, el = 25 * 3.14159265f / 180;
  Vec3 eye = centre + Vec3{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)} * distance;
  s->camera.view = lookAt(eye, centre, {0, 1, 0});
  s->camera.projection =
      perspective(40.0f * 3.14159265f / 180.0f, float(width) / float(height), distance * 0.05f, distance * 3);
  s->camera.viewportWidth = width;
  s->camera.viewportHeight = height;
  return s;
}

std::unique_ptr<SceneOnGpu> loadSceneOnGpu(const std::string& source, int width, int height) {
  auto scene = io::loadScene(source);
  EXPECT_TRUE(scene) << source << ": " << scene.error();
  if (!scene) return nullptr;
  return uploadScene(std::move(scene).value(), width, height);
}

std::vector<Light> lightsFor(const SceneOnGpu& s, int count) {
  std::vector<Light> lights = testLights(count);
  Vec3 centre = (s.scene.boundsMin + s.scene.boundsMax) * 0.5f;
  float radius = std::max(length(s.scene.boundsMax - s.scene.boundsMin) * 0.5f, 1e-3f);
  for (auto& l : lights) l.position = centre + l.position * radius;
  return lights;
}

Frame renderScene(SceneOnGpu& s, const Config& config, OffscreenTarget& target, const std::vector<Light>& lights) {
  auto r = Renderer::create(context(), config);
  EXPECT_TRUE(r) << r.error();
  if (!r) return {Status(Error{r.error()}), Image(), Stats()};
  r->setCamera(s.camera);
  EXPECT_TRUE(r->setLights(lights));
  target.clear({0.1f, 0.1f, 0.12f});
  Frame frame;
  for (std::size_t i = 0; i < s.meshes.size(); ++i) {
    Material m = s.scene.objects[i].material;
    int t = s.scene.objects[i].textureIndex;
    if (t >= 0) m.baseColourTexture = s.textures[std::size_t(t)].id();
    EXPECT_TRUE(r->setMaterial(m));
    Status drawn = r->draw(s.meshes[i], s.scene.objects[i].transform);
    EXPECT_TRUE(drawn) << drawn.error();
    if (!drawn) frame.status = drawn;
    frame.stats += r->stats();
  }
  frame.image = target.read();
  return frame;
}

}  // namespace fdphong::testing
