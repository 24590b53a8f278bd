// The cluster tier at upload (clusters.hpp): a mesh cut into meshoptimizer's meshlets, each with
// its bounding sphere, back-face cone, normal cones and longest edge, and the vertices that share a
// position and normal (twins). Per draw, clusters.cpp classifies them.
#include "shading/clusters.hpp"

#include "shading/cluster_math.hpp"

#include <meshoptimizer.h>

#include <cstring>
#include <unordered_map>

namespace fdphong::shading {
namespace {

using namespace cluster_math;

// The cone of the shading normals of a cluster's vertices (zero normals light nothing: left out).
void normalCone(const MeshData& data, const std::uint32_t* vertices, std::size_t count, Cluster& c) {
  D3 sum;
  for (std::size_t i = 0; i < count; ++i) {
    D3 n = d3(data.normals[vertices[i]]);
    if (len(n) > 0) sum = sum + unit(n);
  }
  if (!(len(sum) > 1e-6)) return;  // no useful cone (normalAngle stays kNoBound)
  D3 axis = unit(sum);
  double spread = 0;
  for (std::size_t i = 0; i < count; ++i) {
    D3 n = d3(data.normals[vertices[i]]);
    if (len(n) > 0) spread = std::max(spread, angle(axis, n));
  }
  c.normalAxis = {float(axis.x), float(axis.y), float(axis.z)};
  c.normalAngle = float(spread + 1e-4);  // + rounding of the float axis
}

// The cones of the cluster's triangles grouped by the axis they face (Cluster::facingAxis).
void facingCones(const MeshData& data, const std::uint32_t* local, const unsigned char* triangles, std::size_t count,
                 Cluster& c) {
  static_assert(kClusterTriangles <= 256, "a cluster's triangles are indexed by a byte (meshoptimizer)");
  D3 sum[6];
  int group[kClusterTriangles];
  bool any[6] = {};
  for (std::size_t t = 0; t < count; ++t) {
    D3 mean;
    bool usable = true;
    for (int k = 0; k < 3; ++k) {
      D3 n = d3(data.normals[local[triangles[t * 3 + std::size_t(k)]]]);
      if (!(len(n) > 0))
        usable = false;
      else
        mean = mean + unit(n);
    }
    group[t] = -1;
    if (!usable || !(len(mean) > 1e-6)) continue;  // no cone bounds it: the cluster keeps its one cone
    const double ax = std::abs(mean.x), ay = std::abs(mean.y), az = std::abs(mean.z);
    const int axis = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
    const double v = axis == 0 ? mean.x : axis == 1 ? mean.y : mean.z;
    group[t] = axis * 2 + (v < 0 ? 1 : 0);
    sum[group[t]] = sum[group[t]] + unit(mean);
    any[group[t]] = true;
  }
  for (std::size_t t = 0; t < count; ++t)
    if (group[t] < 0) return;  // a triangle no group holds: only the one cone is conservative
  double spread[6] = {};
  for (std::size_t t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k)
      spread[group[t]] =
          std::max(spread[group[t]], angle(sum[group[t]], d3(data.normals[local[triangles[t * 3 + std::size_t(k)]]])));
  c.facingCones = 0;
  for (int g = 0; g < 6; ++g) {
    if (!any[g]) continue;
    const D3 axis = unit(sum[g]);
    c.facingAxis[c.facingCones] = {float(axis.x), float(axis.y), float(axis.z)};
    c.facingAngle[c.facingCones] = float(spread[g] + 1e-4);  // + rounding of the float axis
    ++c.facingCones;
  }
}
// ClusterSet::twins: vertices grouped by the bits of their position and normal.
void findTwins(const MeshData& data, ClusterSet& set) {
  struct Key {
    std::uint32_t bits[6];
    bool operator==(const Key& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = 1469598103934665603ull;
      for (std::uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
      return h;
    }
  };
  const std::size_t n = data.positions.size();
  std::unordered_map<Key, std::vector<std::uint32_t>, Hash> groups;
  std::vector<const std::vector<std::uint32_t>*> groupOf(n);
  for (std::size_t v = 0; v < n; ++v) {
    Key k;
    const float values[6] = {data.positions[v].x, data.positions[v].y, data.positions[v].z,
                             data.normals[v].x,   data.normals[v].y,   data.normals[v].z};
    std::memcpy(k.bits, values, sizeof k.bits);
    groups[k].push_back(std::uint32_t(v));
  }
  for (auto& [key, members] : groups)
    for (std::uint32_t v : members) groupOf[v] = &members;
  set.twinStart.assign(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) {
    set.twinStart[v] = std::uint32_t(set.twins.size());
    for (std::uint32_t t : *groupOf[v])
      if (t != v) set.twins.push_back(t);
  }
  set.twinStart[n] = std::uint32_t(set.twins.size());
}

}  // namespace

ClusterSet buildClusters(const MeshData& data, std::vector<std::uint32_t>& indices) {
  static_assert(sizeof(Vec3) == 3 * sizeof(float), "meshoptimizer reads positions as packed float triples");
  ClusterSet set;
  set.vertexCount = std::uint32_t(data.positions.size());
  indices.clear();
  if (data.indices.empty()) return set;
  const std::size_t bound = meshopt_buildMeshletsBound(data.indices.size(), kClusterVertices, kClusterTriangles);
  std::vector<meshopt_Meshlet> meshlets(bound);
  std::vector<unsigned int> meshletVertices(bound * kClusterVertices);
  std::vector<unsigned char> meshletTriangles(bound * kClusterTriangles * 3);
  const float* positions = &data.positions[0].x;
  const std::size_t count = meshopt_buildMeshlets(
      meshlets.data(), meshletVertices.data(), meshletTriangles.data(), data.indices.data(), data.indices.size(),
      positions, data.positions.size(), sizeof(Vec3), kClusterVertices, kClusterTriangles, 0.25f);
  indices.reserve(data.indices.size());
  for (std::size_t i = 0; i < count; ++i) {
    const meshopt_Meshlet& m = meshlets[i];
    const unsigned int* local = &meshletVertices[m.vertex_offset];
    const unsigned char* triangles = &meshletTriangles[m.triangle_offset];
    Cluster c;
    c.firstIndex = std::uint32_t(indices.size());
    c.indexCount = m.triangle_count * 3;
    double longest = 0, edgeNormals = 0;
    for (std::size_t t = 0; t < m.triangle_count; ++t) {
      std::uint32_t v[3];
      for (int k = 0; k < 3; ++k) indices.push_back(v[k] = local[triangles[t * 3 + std::size_t(k)]]);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = v[k], b = v[(k + 1) % 3];
        longest = std::max(longest, len(d3(data.positions[a]) - d3(data.positions[b])));
        D3 na = d3(data.normals[a]), nb = d3(data.normals[b]);
        edgeNormals = std::max(edgeNormals, len(na) > 0 && len(nb) > 0 ? angle(na, nb) : kNoBound);
      }
    }
    c.longestEdge = float(longest * (1 + 1e-6));
    c.edgeNormalAngle = float(edgeNormals + 1e-4);
    meshopt_Bounds b = meshopt_computeMeshletBounds(local, triangles, m.triangle_count, positions,
                                                    data.positions.size(), sizeof(Vec3));
    c.centre = {b.center[0], b.center[1], b.center[2]};
    c.radius = b.radius * (1 + 1e-6f);
    c.coneApex = {b.cone_apex[0], b.cone_apex[1], b.cone_apex[2]};
    c.coneAxis = {b.cone_axis[0], b.cone_axis[1], b.cone_axis[2]};
    c.coneCutoff = b.cone_cutoff;
    c.firstVertex = std::uint32_t(set.vertices.size());
    c.vertexCount = m.vertex_count;
    set.vertices.insert(set.vertices.end(), local, local + m.vertex_count);
    normalCone(data, local, m.vertex_count, c);
    facingCones(data, local, triangles, m.triangle_count, c);
    set.clusters.push_back(c);
  }
  findTwins(data, set);
  return set;
}

}  // namespace fdphong::shading
