// Builtin scenes and the mesh generators behind them: deterministic, licence-clean, no files.
#include <fdphong/io.hpp>

#include <cmath>
#include <map>
#include <utility>

namespace fdphong::io {
namespace {

constexpr float kPi = 3.14159265358979f;

SceneObject object(std::string name, MeshData mesh, Vec3 diffuse, float shininess, Mat4 transform = Mat4::identity()) {
  SceneObject o;
  o.name = std::move(name);
  o.mesh = std::move(mesh);
  o.material.diffuse = diffuse;
  o.material.ambient = diffuse * 0.08f;
  o.material.specular = {0.9f, 0.9f, 0.9f};
  o.material.shininess = shininess;
  o.transform = transform;
  return o;
}

Scene single(SceneObject o) {
  Scene s;
  s.objects.push_back(std::move(o));
  s.computeBounds();
  return s;
}

}  // namespace

MeshData makeUvSphere(int segments, int rings, float radius) {
  MeshData m;
  segments = std::max(segments, 3);
  rings = std::max(rings, 2);
  for (int r = 0; r <= rings; ++r) {
    float v = float(r) / float(rings);
    float theta = v * kPi;
    for (int s = 0; s <= segments; ++s) {
      float u = float(s) / float(segments);
      // The seam column repeats column 0 bit for bit, and the poles are one exact point, so the
      // unwelded seam and pole vertices are watertight.
      float phi = float(s % segments) / float(segments) * 2.0f * kPi;
      float ring = (r == 0 || r == rings) ? 0.0f : std::sin(theta);
      float y = r == 0 ? 1.0f : r == rings ? -1.0f : std::cos(theta);
      Vec3 n{ring * std::cos(phi) + 0.0f, y, -ring * std::sin(phi) + 0.0f};
      m.positions.push_back(n * radius);
      m.normals.push_back(n);
      m.texCoords.push_back({u, v});
    }
  }
  auto at = [&](int r, int s) { return std::uint32_t(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      // counter-clockwise seen from outside
      if (r > 0) m.indices.insert(m.indices.end(), {at(r, s), at(r + 1, s), at(r, s + 1)});
      if (r + 1 < rings) m.indices.insert(m.indices.end(), {at(r, s + 1), at(r + 1, s), at(r + 1, s + 1)});
    }
  return m;
}

MeshData makeIcosphere(int subdivisions, float radius) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<Vec3> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::uint32_t> f = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                                  4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                                  6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (auto& v : p) v = normalize(v);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      p.push_back(normalize((p[a] + p[b]) * 0.5f));
      std::uint32_t index = std::uint32_t(p.size() - 1);
      mid.emplace(key, index);
      return index;
    };
    std::vector<std::uint32_t> next;
    for (std::size_t i = 0; i < f.size(); i += 3) {
      std::uint32_t a = f[i], b = f[i + 1], c = f[i + 2];
      std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    f = std::move(next);
  }
  MeshData m;
  for (auto& v : p) {
    m.positions.push_back(v * radius);
    m.normals.push_back(v);
    m.texCoords.push_back(
        {0.5f + std::atan2(v.z, v.x) / (2 * kPi), std::acos(std::max(-1.0f, std::min(1.0f, v.y))) / kPi});
  }
  m.indices = std::move(f);
  return m;
}

MeshData makeTorus(int majorSegments, int minorSegments, float majorRadius, float minorRadius) {
  MeshData m;
  majorSegments = std::max(majorSegments, 3);
  minorSegments = std::max(minorSegments, 3);
  for (int i = 0; i <= majorSegments; ++i) {
    float u = float(i) / float(majorSegments);
    float a = float(i % majorSegments) / float(majorSegments) * 2 * kPi;  // seam repeats column 0 exactly
    Vec3 centre{majorRadius * std::cos(a), 0, -majorRadius * std::sin(a)};
    for (int j = 0; j <= minorSegments; ++j) {
      float v = float(j) / float(minorSegments);
      float b = float(j % minorSegments) / float(minorSegments) * 2 * kPi;
      Vec3 n{std::cos(b) * std::cos(a), std::sin(b), -std::cos(b) * std::sin(a)};
      m.positions.push_back(centre + n * minorRadius);
      m.normals.push_back(n);
      m.texCoords.push_back({u, v});
    }
  }
  auto at = [&](int i, int j) { return std::uint32_t(i * (minorSegments + 1) + j); };
  for (int i = 0; i < majorSegments; ++i)
    for (int j = 0; j < minorSegments; ++j)
      m.indices.insert(m.indices.end(),
                       {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  return m;
}

MeshData makePlane(int cells, float size) {
  MeshData m;
  cells = std::max(cells, 1);
  for (int z = 0; z <= cells; ++z)
    for (int x = 0; x <= cells; ++x) {
      float u = float(x) / float(cells), v = float(z) / float(cells);
      m.positions.push_back({(u - 0.5f) * size, 0, (v - 0.5f) * size});
      m.normals.push_back({0, 1, 0});
      m.texCoords.push_back({u, v});
    }
  auto at = [&](int x, int z) { return std::uint32_t(z * (cells + 1) + x); };
  for (int z = 0; z < cells; ++z)
    for (int x = 0; x < cells; ++x)
      m.indices.insert(m.indices.end(),
                       {at(x, z), at(x, z + 1), at(x + 1, z + 1), at(x, z), at(x + 1, z + 1), at(x + 1, z)});
  return m;
}

std::vector<std::string> builtinSceneNames() { return {"sphere", "icosphere", "torus", "plane", "spheres", "dense"}; }

std::string defaultSceneName() { return "builtin:spheres"; }

Result<Scene> builtinScene(const std::string& name) {
  if (name == "sphere")  // coarse UV sphere: 16 x 8, the classic case where Gouraud misses highlights
    return single(object("sphere", makeUvSphere(16, 8), {0.7f, 0.2f, 0.15f}, 128));
  if (name == "icosphere") return single(object("icosphere", makeIcosphere(1), {0.2f, 0.5f, 0.8f}, 96));
  if (name == "torus") return single(object("torus", makeTorus(24, 12), {0.8f, 0.6f, 0.2f}, 64));
  if (name == "plane") {
    // A coarse floor lit close up: a point light's highlight falls inside big triangles.
    return single(object("plane", makePlane(4, 4.0f), {0.5f, 0.5f, 0.55f}, 256));
  }
  if (name == "spheres") {
    // Several objects with sharp highlights on coarse meshes: Gouraud visibly fails here.
    Scene s;
    s.objects.push_back(object("floor", makePlane(4, 5.0f), {0.3f, 0.3f, 0.34f}, 200, translation({0, -1.0f, 0})));
    s.objects.push_back(
        object("red sphere", makeUvSphere(12, 6), {0.75f, 0.15f, 0.1f}, 256, translation({-1.4f, 0, 0})));
    s.objects.push_back(
        object("blue icosphere", makeIcosphere(1), {0.15f, 0.35f, 0.8f}, 128, translation({1.4f, 0, 0})));
    s.objects.push_back(object("gold torus", makeTorus(16, 8), {0.8f, 0.6f, 0.15f}, 96,
                               translation({0, 0.1f, -1.6f}) * scaling({0.8f, 0.8f, 0.8f})));
    s.computeBounds();
    return s;
  }
  if (name == "dense")  // about 70k triangles, for the benchmark
    return single(object("dense sphere", makeUvSphere(264, 134), {0.6f, 0.6f, 0.65f}, 64));
  // The corpus generators: NAME or NAME:SEED.
  const std::size_t colon = name.find(':');
  const std::string generator = name.substr(0, colon);
  for (const std::string& g : corpusGeneratorNames()) {
    if (g != generator) continue;
    std::uint32_t seed = 1;
    if (colon != std::string::npos) {
      const std::string digits = name.substr(colon + 1);
      if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
        return Error{"builtin:" + name + ": the seed after ':' must be a number below 10^9"};
      seed = std::uint32_t(std::stoul(digits));
    }
    Result<MeshData> mesh = corpusMesh(generator, seed);
    if (!mesh) return Error{"builtin:" + name + ": " + mesh.error()};
    // Coarse closed shapes get sharp highlights (where Gouraud fails most), the others broad ones.
    const bool sharp = generator == "blob" || generator == "jittered-torus";
    const float hue = float(seed % 7) / 7.0f;
    const Vec3 colour{0.35f + 0.4f * hue, 0.3f + 0.3f * (1 - hue), 0.25f + 0.2f * float(seed % 3) / 2.0f};
    return single(object(generator, std::move(mesh).value(), colour, sharp ? 128.0f : 64.0f));
  }
  std::string known;
  for (auto& n : builtinSceneNames()) known += (known.empty() ? "" : ", ") + n;
  for (auto& n : corpusGeneratorNames()) known += ", " + n + "[:SEED]";
  return Error{"builtin:" + name + ": no such builtin scene (known: " + known + ")"};
}

}  // namespace fdphong::io
