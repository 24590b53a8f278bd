#include "drawing.hpp"

#include <array>
#include <cmath>

#include <functional>
#include <map>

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

// Every triangle with its own three vertices and its face normal: every edge a crease, whose two
// sides have the same positions and other normals (flat shading).
MeshData facetedMesh(const MeshData& smooth) {
  MeshData out;
  for (std::size_t t = 0; t + 2 < smooth.indices.size(); t += 3) {
    const Vec3 a = smooth.positions[smooth.indices[t]], b = smooth.positions[smooth.indices[t + 1]],
               c = smooth.positions[smooth.indices[t + 2]];
    const Vec3 u{b.x - a.x, b.y - a.y, b.z - a.z}, v{c.x - a.x, c.y - a.y, c.z - a.z};
    const Vec3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    for (const Vec3& p : {a, b, c}) {
      out.indices.push_back(std::uint32_t(out.positions.size()));
      out.positions.push_back(p);
      out.normals.push_back(n);
    }
  }
  return out;
}

// A cylinder with a smooth side and flat caps (hard edges): its rims are creases between welded
// side vertices and the caps' own, and the side's long edges run from rim to rim.
MeshData cappedCylinder(int segments) {
  MeshData m;
  const auto vertex = [&](float x, float y, float z, Vec3 n) {
    m.positions.push_back({x, y, z});
    m.normals.push_back(n);
    return std::uint32_t(m.positions.size() - 1);
  };
  std::vector<std::uint32_t> side, top, bottom;
  for (int i = 0; i < segments; ++i) {
    const float a = 6.2831853f * float(i) / float(segments), x = std::cos(a), z = std::sin(a);
    side.push_back(vertex(x, -0.8f, z, {x, 0, z}));
    side.push_back(vertex(x, 0.8f, z, {x, 0, z}));
    top.push_back(vertex(x, 0.8f, z, {0, 1, 0}));
    bottom.push_back(vertex(x, -0.8f, z, {0, -1, 0}));
  }
  const std::uint32_t topCentre = vertex(0, 0.8f, 0, {0, 1, 0}), bottomCentre = vertex(0, -0.8f, 0, {0, -1, 0});
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const std::uint32_t b0 = side[2 * i], t0 = side[2 * i + 1], b1 = side[2 * j], t1 = side[2 * j + 1];
    m.indices.insert(m.indices.end(), {b0, t0, t1, b0, t1, b1});  // counter-clockwise from outside
    m.indices.insert(m.indices.end(), {topCentre, top[j], top[i], bottomCentre, bottom[i], bottom[j]});
  }
  return m;
}

MeshData octantCreasedSphere(int segments, int rings) {
  MeshData m;
  std::map<std::array<int, 3>, std::uint32_t> made;  // (ring, segment, field) -> vertex
  const auto vertex = [&](int i, int j, int field) {
    j = (i == 0 || i == rings) ? 0 : j % segments;  // one position at each pole
    const auto [at, fresh] = made.emplace(std::array<int, 3>{i, j, field}, std::uint32_t(m.positions.size()));
    if (!fresh) return at->second;
    const float theta = 3.14159265f * float(i) / float(rings), phi = 6.2831853f * float(j) / float(segments);
    const Vec3 p{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
    Vec3 n = p;
    if (field == 1) {  // the second field: the position's normal tilted towards one direction
      n = {p.x + 0.3f, p.y + 0.2f, p.z + 0.25f};
      const float l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
      n = {n.x / l, n.y / l, n.z / l};
    }
    m.positions.push_back(p);
    m.normals.push_back(n);
    return at->second;
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      // The quad's field from its middle's octant (sign of x y z): the octants' borders run along
      // the grid (the equator, the meridians at multiples of 90 degrees).
      const float theta = 3.14159265f * (float(i) + 0.5f) / float(rings);
      const float phi = 6.2831853f * (float(j) + 0.5f) / float(segments);
      const float xyz = std::sin(theta) * std::cos(phi) * std::cos(theta) * std::sin(theta) * std::sin(phi);
      const int field = xyz > 0 ? 0 : 1;
      const std::uint32_t a = vertex(i, j, field), b = vertex(i + 1, j, field), c = vertex(i, j + 1, field),
                          d = vertex(i + 1, j + 1, field);
      if (i > 0) m.indices.insert(m.indices.end(), {a, c, b});  // counter-clockwise from outside
      if (i + 1 < rings) m.indices.insert(m.indices.end(), {c, d, b});
    }
  return m;
}

}  // namespace fdphong::testing
