#include <fdphong/io.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_map>

namespace fdphong::io {

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (auto& o : objects) n += o.mesh.triangleCount();
  return n;
}

void Scene::computeBounds() {
  const double inf = std::numeric_limits<double>::infinity();
  double lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
  for (auto& o : objects)
    for (auto& p : o.mesh.positions) {
      const Mat4& t = o.transform;
      for (int r = 0; r < 3; ++r) {
        double w = t(r, 0) * p.x + t(r, 1) * p.y + t(r, 2) * p.z + t(r, 3);
        lo[r] = std::min(lo[r], w);
        hi[r] = std::max(hi[r], w);
      }
    }
  if (lo[0] > hi[0])
    for (int r = 0; r < 3; ++r) lo[r] = hi[r] = 0;
  boundsMin = Vec3{float(lo[0]), float(lo[1]), float(lo[2])};
  boundsMax = Vec3{float(hi[0]), float(hi[1]), float(hi[2])};
  boundsCentre = Vec3d{(lo[0] + hi[0]) * 0.5, (lo[1] + hi[1]) * 0.5, (lo[2] + hi[2]) * 0.5};
}

void computeNormals(MeshData& mesh) {
  mesh.normals.assign(mesh.positions.size(), Vec3{0, 0, 0});
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    std::uint32_t idx[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    if (idx[0] >= mesh.positions.size() || idx[1] >= mesh.positions.size() || idx[2] >= mesh.positions.size()) continue;
    Vec3 face = cross(mesh.positions[idx[1]] - mesh.positions[idx[0]], mesh.positions[idx[2]] - mesh.positions[idx[0]]);
    float area2 = length(face);
    if (!(area2 > 0) || !std::isfinite(area2)) continue;  // zero-area triangles contribute nothing
    face = face * (1.0f / area2);
    for (int c = 0; c < 3; ++c) {
      Vec3 e1 = normalize(mesh.positions[idx[(c + 1) % 3]] - mesh.positions[idx[c]]);
      Vec3 e2 = normalize(mesh.positions[idx[(c + 2) % 3]] - mesh.positions[idx[c]]);
      float angle = std::acos(std::max(-1.0f, std::min(1.0f, dot(e1, e2))));
      mesh.normals[idx[c]] = mesh.normals[idx[c]] + face * angle;
    }
  }
  for (auto& n : mesh.normals) {
    float l = length(n);
    n = l > 0 && std::isfinite(l) ? n * (1.0f / l) : Vec3{0, 0, 1};
  }
}

namespace {
// An edge as its two endpoints' bits (the lesser first) and its objects' transform.
struct EdgeKey {
  std::array<std::uint32_t, 6> bits;
  std::size_t transform;
  bool operator==(const EdgeKey& o) const { return bits == o.bits && transform == o.transform; }
};
struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::uint64_t h = 1469598103934665603ull ^ k.transform;
    for (std::uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return std::size_t(h);
  }
};

EdgeKey edgeKey(const Vec3& a, const Vec3& b, std::size_t transform) {
  std::array<std::uint32_t, 3> x, y;
  std::memcpy(x.data(), &a, sizeof x);
  std::memcpy(y.data(), &b, sizeof y);
  if (y < x) std::swap(x, y);
  return {{x[0], x[1], x[2], y[0], y[1], y[2]}, transform};
}
}  // namespace

void markSharedEdges(Scene& scene) {
  // Objects with the same transform, bit for bit, share a group: only their positions are
  // compared (under different transforms equal positions land apart anyway).
  std::vector<std::size_t> group(scene.objects.size());
  std::map<std::array<std::uint64_t, 16>, std::size_t> groups;  // by the transform's bits
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    std::array<std::uint64_t, 16> bits;
    std::memcpy(bits.data(), scene.objects[i].transform.m, sizeof bits);
    group[i] = groups.emplace(bits, groups.size()).first->second;
  }
  constexpr std::size_t kShared = std::numeric_limits<std::size_t>::max();
  std::unordered_map<EdgeKey, std::size_t, EdgeKeyHash> owner;  // the first object, or kShared
  const auto forEachEdge = [&](std::size_t object, auto&& f) {
    const MeshData& m = scene.objects[object].mesh;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = m.indices[t + e], b = m.indices[t + (e + 1) % 3];
        if (a < m.positions.size() && b < m.positions.size())
          f(a, b, edgeKey(m.positions[a], m.positions[b], group[object]));
      }
  };
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    forEachEdge(i, [&](std::uint32_t, std::uint32_t, const EdgeKey& k) {
      auto [at, inserted] = owner.emplace(k, i);
      if (!inserted && at->second != i) at->second = kShared;
    });
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    MeshData& m = scene.objects[i].mesh;
    m.seams.clear();
    forEachEdge(i, [&](std::uint32_t a, std::uint32_t b, const EdgeKey& k) {
      if (owner.find(k)->second != kShared) return;
      if (m.seams.empty()) m.seams.assign(m.positions.size(), 0);
      m.seams[a] = m.seams[b] = 1;
    });
  }
}

Result<Scene> loadScene(const std::string& source) {
  if (source.rfind("builtin:", 0) == 0) return builtinScene(source.substr(8));
  auto endsWith = [&](const char* suffix) {
    std::string s = source, x = suffix;
    if (s.size() < x.size()) return false;
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s.compare(s.size() - x.size(), x.size(), x) == 0;
  };
  if (endsWith(".gltf") || endsWith(".glb")) return loadGltf(source);
  if (endsWith(".obj")) return loadObj(source);
  return Error{source + ": unknown model format (expected .gltf, .glb, .obj or builtin:NAME)"};
}

}  // namespace fdphong::io
