// The cluster tier at upload (clusters.hpp): a mesh cut into meshoptimizer's meshlets, each with
// its bounding sphere, back-face cone, normal cones and longest edge, and the vertices that share a
// position and normal (twins). Per draw, clusters.cpp classifies them.
#include "shading/clusters.hpp"

#include "shading/cluster_math.hpp"
#include "shading/creases.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <optional>
#include <unordered_map>

namespace fdphong::shading {
namespace {

using namespace cluster_math;

// The normals a cluster's bounds must hold, in groups that are interpolated together: its
// triangles' three vertex normals, and for each crease of one of them the other side's normals at
// its ends (the crease takes that side's level too, creases.hpp).
struct NormalGroups {
  std::vector<D3> normals;
  std::vector<std::size_t> start;  // group g is normals[start[g] .. start[g + 1])
};

NormalGroups normalGroups(const MeshData& data, const std::uint32_t* triangles, std::size_t count,
                          const CreaseSplit* creases) {
  NormalGroups out;
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t* v = &triangles[t * 3];
    out.start.push_back(out.normals.size());
    for (int k = 0; k < 3; ++k) out.normals.push_back(d3(data.normals[v[k]]));
    if (!creases) continue;
    for (int k = 0; k < 3; ++k) {  // the edge opposite corner k, from a to b
      const std::uint32_t a = v[(k + 1) % 3], b = v[(k + 2) % 3];
      const CreaseEntry* atA = creaseToward(creases->entries[a], creases->key[b]);
      const CreaseEntry* atB = creaseToward(creases->entries[b], creases->key[a]);
      if (!atA || !atB || atA->kind != CreaseKind::Partner || atB->kind != CreaseKind::Partner) continue;
      out.start.push_back(out.normals.size());
      out.normals.push_back(d3(atA->partner));
      out.normals.push_back(d3(atB->partner));
    }
  }
  out.start.push_back(out.normals.size());
  return out;
}

// Where meshoptimizer's triangles are in the index buffer it was given: it keeps each triangle and
// its winding, not always its first corner. Each triangle is found once.
class CornerFinder {
 public:
  explicit CornerFinder(const std::vector<std::uint32_t>& indices) {
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
      byKey_[canonical(&indices[t])].push_back(std::uint32_t(t));
    indices_ = &indices;
  }
  // The positions in the index buffer of the corners holding v[0], v[1], v[2] in this order; false
  // where no such triangle is left.
  bool take(const std::uint32_t v[3], std::size_t corners[3]) {
    std::vector<std::uint32_t>& found = byKey_[canonical(v)];
    if (found.empty()) return false;
    const std::uint32_t t = found.back();
    found.pop_back();
    const std::uint32_t* c = &(*indices_)[t];
    const int r = c[0] == v[0] && c[1] == v[1] ? 0 : c[1] == v[0] && c[2] == v[1] ? 1 : 2;
    for (int k = 0; k < 3; ++k) corners[k] = t + std::size_t((r + k) % 3);
    return true;
  }

 private:
  static std::array<std::uint32_t, 3> canonical(const std::uint32_t* v) {
    const int r = v[1] < v[0] && v[1] <= v[2] ? 1 : v[2] < v[0] && v[2] < v[1] ? 2 : 0;
    return {v[r], v[(r + 1) % 3], v[(r + 2) % 3]};
  }
  struct Hash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& k) const { return hashWords(k.data(), k.size()); }
  };
  std::unordered_map<std::array<std::uint32_t, 3>, std::vector<std::uint32_t>, Hash> byKey_;
  const std::vector<std::uint32_t>* indices_ = nullptr;
};

// The cone of `normals` (zero normals light nothing: left out); the angle stays as it was (no
// useful bound) where they cancel out.
void coneOf(const std::vector<D3>& normals, Vec3& axisOut, float& angleOut) {
  D3 sum;
  for (const D3& n : normals)
    if (len(n) > 0) sum = sum + unit(n);
  if (!(len(sum) > 1e-6)) return;
  D3 axis = unit(sum);
  double spread = 0;
  for (const D3& n : normals)
    if (len(n) > 0) spread = std::max(spread, angle(axis, n));
  axisOut = {float(axis.x), float(axis.y), float(axis.z)};
  angleOut = float(spread + 1e-4);  // + rounding of the float axis
}

// The cones of the groups by the axis they face (NormalBounds::facingAxis).
void facingCones(const NormalGroups& groups, NormalBounds& c) {
  const std::size_t count = groups.start.size() - 1;
  D3 sum[6];
  std::vector<int> facing(count, -1);
  bool any[6] = {};
  for (std::size_t g = 0; g < count; ++g) {
    D3 mean;
    bool usable = true;
    for (std::size_t i = groups.start[g]; i < groups.start[g + 1]; ++i) {
      const D3& n = groups.normals[i];
      if (!(len(n) > 0))
        usable = false;
      else
        mean = mean + unit(n);
    }
    if (!usable || !(len(mean) > 1e-6)) return;  // no cone bounds it: the cluster keeps its one cone
    const double ax = std::abs(mean.x), ay = std::abs(mean.y), az = std::abs(mean.z);
    const int axis = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
    const double v = axis == 0 ? mean.x : axis == 1 ? mean.y : mean.z;
    facing[g] = axis * 2 + (v < 0 ? 1 : 0);
    sum[facing[g]] = sum[facing[g]] + unit(mean);
    any[facing[g]] = true;
  }
  double spread[6] = {};
  for (std::size_t g = 0; g < count; ++g)
    for (std::size_t i = groups.start[g]; i < groups.start[g + 1]; ++i)
      spread[facing[g]] = std::max(spread[facing[g]], angle(sum[facing[g]], groups.normals[i]));
  c.facingCones = 0;
  for (int f = 0; f < 6; ++f) {
    if (!any[f]) continue;
    const D3 axis = unit(sum[f]);
    c.facingAxis[c.facingCones] = {float(axis.x), float(axis.y), float(axis.z)};
    c.facingAngle[c.facingCones] = float(spread[f] + 1e-4);  // + rounding of the float axis
    ++c.facingCones;
  }
}

// The largest angle between the two normals of an edge of any group (a zero normal: no bound).
double edgeNormalAngle(const NormalGroups& groups) {
  double largest = 0;
  for (std::size_t g = 0; g + 1 < groups.start.size(); ++g) {
    const std::size_t first = groups.start[g], count = groups.start[g + 1] - first;
    for (std::size_t i = 0; i < count; ++i) {
      const D3 &na = groups.normals[first + i], &nb = groups.normals[first + (i + 1) % count];
      largest = std::max(largest, len(na) > 0 && len(nb) > 0 ? angle(na, nb) : kNoBound);
    }
  }
  return largest;
}

// ClusterSet::twins: vertices grouped by the bits of their position and normal, or of their
// position alone in a mesh with creases (a side drawn whole flags the other side's vertices too).
void findTwins(const MeshData& data, bool creased, ClusterSet& set) {
  struct Key {
    std::uint32_t bits[6];
    bool operator==(const Key& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const { return hashWords(k.bits, 6); }
  };
  const std::size_t n = data.positions.size();
  std::unordered_map<Key, std::vector<std::uint32_t>, Hash> groups;
  std::vector<const std::vector<std::uint32_t>*> groupOf(n);
  for (std::size_t v = 0; v < n; ++v) {
    Key k;
    const Vec3 normal = creased ? Vec3{} : data.normals[v];
    const float values[6] = {data.positions[v].x, data.positions[v].y, data.positions[v].z,
                             normal.x,            normal.y,            normal.z};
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

ClusterSet buildClusters(const MeshData& data, std::vector<std::uint32_t>& indices, const CreaseSplit* creases) {
  static_assert(sizeof(Vec3) == 3 * sizeof(float), "meshoptimizer reads positions as packed float triples");
  // With creases the clusters are cut from the mesh as it came (the creases' own vertices would
  // fill meshlets' vertex tables and cut them into many small clusters), and hold the triangles of
  // the mesh as uploaded: the same triangles, in the same order, with the creases' vertices.
  const MeshData& uploaded = creases ? creases->mesh : data;
  ClusterSet set;
  set.vertexCount = std::uint32_t(uploaded.positions.size());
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
  std::optional<CornerFinder> corners;
  if (creases) corners.emplace(data.indices);
  indices.reserve(data.indices.size());
  std::vector<std::uint32_t> vertices;
  for (std::size_t i = 0; i < count; ++i) {
    const meshopt_Meshlet& m = meshlets[i];
    const unsigned int* local = &meshletVertices[m.vertex_offset];
    const unsigned char* triangles = &meshletTriangles[m.triangle_offset];
    Cluster c;
    c.firstIndex = std::uint32_t(indices.size());
    c.indexCount = m.triangle_count * 3;
    double longest = 0;
    for (std::size_t t = 0; t < m.triangle_count; ++t) {
      std::uint32_t v[3];
      for (int k = 0; k < 3; ++k) v[k] = local[triangles[t * 3 + std::size_t(k)]];
      if (corners) {
        std::size_t at[3];
        if (!corners->take(v, at)) {  // never seen: meshoptimizer keeps every triangle
          indices.clear();
          return ClusterSet{};
        }
        for (int k = 0; k < 3; ++k) v[k] = uploaded.indices[at[k]];
      }
      for (int k = 0; k < 3; ++k) indices.push_back(v[k]);
      for (int k = 0; k < 3; ++k)
        longest = std::max(longest, len(d3(uploaded.positions[v[k]]) - d3(uploaded.positions[v[(k + 1) % 3]])));
    }
    const std::uint32_t* own = &indices[c.firstIndex];
    c.longestEdge = float(longest * (1 + 1e-6));
    meshopt_Bounds b = meshopt_computeMeshletBounds(local, triangles, m.triangle_count, positions,
                                                    data.positions.size(), sizeof(Vec3));
    c.centre = {b.center[0], b.center[1], b.center[2]};
    c.radius = b.radius * (1 + 1e-6f);
    c.coneApex = {b.cone_apex[0], b.cone_apex[1], b.cone_apex[2]};
    c.coneAxis = {b.cone_axis[0], b.cone_axis[1], b.cone_axis[2]};
    c.coneCutoff = b.cone_cutoff;
    if (creases) {  // the meshlet's vertices, with the creases' own
      vertices.assign(own, own + c.indexCount);
      std::sort(vertices.begin(), vertices.end());
      vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    } else {
      vertices.assign(local, local + m.vertex_count);
    }
    c.firstVertex = std::uint32_t(set.vertices.size());
    c.vertexCount = std::uint32_t(vertices.size());
    set.vertices.insert(set.vertices.end(), vertices.begin(), vertices.end());
    // The normals' bounds with the crease partners (their triangles' normals and the partner pairs
    // of their creases), and without them where there are any.
    const auto bounds = [&](const CreaseSplit* partners, NormalBounds& out) {
      const NormalGroups groups = normalGroups(uploaded, own, m.triangle_count, partners);
      out.edgeNormalAngle = float(edgeNormalAngle(groups) + 1e-4);
      coneOf(groups.normals, out.axis, out.angle);
      facingCones(groups, out);
      return groups.normals.size();
    };
    c.partners = bounds(creases, c.normals) > 3 * std::size_t(m.triangle_count);
    c.own = c.normals;
    if (c.partners) bounds(nullptr, c.own);
    set.clusters.push_back(c);
  }
  findTwins(uploaded, creases != nullptr, set);
  return set;
}

}  // namespace fdphong::shading
