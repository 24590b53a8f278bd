#include "drawing.hpp"

#include <functional>

namespace fdphong::testing {

namespace {

Config withMode(ShadingMode mode) {
  Config c;
  c.mode = mode;
  return c;
}

}  // namespace

Config phongConfig() { return withMode(ShadingMode::Phong); }

Config gouraudConfig() { return withMode(ShadingMode::Gouraud); }

Config mixedConfig() { return withMode(ShadingMode::Mixed); }

Config quadraticConfig() { return withMode(ShadingMode::Quadratic); }

Config subdivisionConfig(int level, TessellationPattern pattern) {
  Config c = withMode(ShadingMode::Subdivision);
  c.level = level;
  c.pattern = pattern;
  return c;
}

Config adaptiveConfig(float errorTarget) {
  Config c = subdivisionConfig(Config{}.level);
  c.adaptive = true;
  c.errorTarget = errorTarget;
  return c;
}

Config conventionalConfig(int level) {
  Config c = subdivisionConfig(level);
  c.conventional = true;
  return c;
}

void applyView(Renderer& renderer, const View& view) {
  renderer.setCamera(view.camera);
  Status lights = renderer.setLights(view.lights);
  EXPECT_TRUE(lights) << lights.error();
  Status material = renderer.setMaterial(view.material);
  EXPECT_TRUE(material) << material.error();
}

namespace {

Frame drawn(Renderer& renderer, OffscreenTarget& target, Vec3 background, const std::function<Status()>& draw) {
  Frame frame;
  target.clear(background, 0.0f);
  frame.status = draw();
  frame.image = target.read();
  if (frame.status) frame.stats = renderer.stats();
  return frame;
}

}  // namespace

Frame drawFrame(Renderer& renderer, const Mesh& mesh, OffscreenTarget& target, Vec3 background, const Mat4& model) {
  return drawn(renderer, target, background, [&] { return renderer.draw(mesh, model); });
}

Frame drawVertexArrayFrame(Renderer& renderer, std::uint32_t vertexArray, std::uint32_t indexCount, int indexSize,
                           OffscreenTarget& target, Vec3 background) {
  return drawn(renderer, target, background,
               [&] { return renderer.drawVertexArray(vertexArray, indexCount, indexSize); });
}

Frame renderFrame(const Config& config, const View& view, const Mesh& mesh, OffscreenTarget& target, Vec3 background,
                  const Mat4& model) {
  auto renderer = Renderer::create(context(), config);
  EXPECT_TRUE(renderer) << renderer.error();
  if (!renderer) return {Status(Error{renderer.error()}), Image(), Stats()};
  applyView(*renderer, view);
  Frame frame = drawFrame(*renderer, mesh, target, background, model);
  EXPECT_TRUE(frame.status) << frame.status.error();
  return frame;
}

Result<Mesh> builtinMesh(const std::string& name) {
  auto scene = io::builtinScene(name);
  if (!scene) return Error{scene.error()};
  return Mesh::create(context(), scene->objects[0].mesh);
}

Image checkerTexture(int width, int height, int square) {
  Image checker(width, height);
  for (int y = 0; y < checker.height; ++y)
    for (int x = 0; x < checker.width; ++x) {
      bool odd = ((x / square) + (y / square)) % 2 != 0;
      std::uint8_t* p = checker.at(x, y);
      p[0] = odd ? 230 : 40;
      p[1] = odd ? 120 : 140;
      p[2] = odd ? 30 : 210;
      p[3] = 255;
    }
  return checker;
}

long coveredPixels(const Image& image) {
  long n = 0;
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) n += image.pixels[i] != 0;
  return n;
}

bool sameImage(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}

bool PatchCounts::operator==(const PatchCounts& o) const {
  return patches == o.patches && culledBackFace == o.culledBackFace && culledFrustum == o.culledFrustum &&
         whole == o.whole && subdivided == o.subdivided && primitives == o.primitives;
}

PatchCounts patchCounts(const Stats& s) {
  return {s.patches,      s.patchesCulledBackFace, s.patchesCulledFrustum,
          s.patchesWhole, s.patchesSubdivided,     s.primitivesGenerated};
}

std::ostream& operator<<(std::ostream& out, const PatchCounts& c) {
  return out << "{patches " << c.patches << ", back " << c.culledBackFace << ", frustum " << c.culledFrustum
             << ", whole " << c.whole << ", subdivided " << c.subdivided << ", primitives " << c.primitives << "}";
}

void OffscreenTest::SetUp() {
  auto made = OffscreenTarget::create(context(), width_, height_);
  ASSERT_TRUE(made) << made.error();
  target = std::make_unique<OffscreenTarget>(std::move(made).value());
}

}  // namespace fdphong::testing
