#include <fdphong/io.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdphong::io {

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (auto& o : objects) n += o.mesh.triangleCount();
  return n;
}

void Scene::computeBounds() {
  const float inf = std::numeric_limits<float>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (auto& o : objects)
    for (auto& p : o.mesh.positions) {
      Vec4 w = o.transform * Vec4{p.x, p.y, p.z, 1};
      lo = {std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z)};
      hi = {std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z)};
    }
  if (lo.x > hi.x) lo = hi = Vec3{0, 0, 0};
  boundsMin = lo;
  boundsMax = hi;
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
