#include "obj_centres.hpp"

#include <algorithm>
#include <cfloat>
#include <map>
#include <numeric>

namespace fdphong::io::detail {
namespace {

struct Sets {
  std::vector<std::size_t> parent;
  explicit Sets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

}  // namespace

std::vector<std::array<float, 3>> sharedCentres(const std::vector<double>& positions,
                                                const std::vector<std::vector<std::uint32_t>>& shapeVertices) {
  const std::size_t shapes = shapeVertices.size(), count = positions.size() / 3;
  // Shapes join when they use one position index or two indices of equal value.
  Sets sets(shapes);
  std::vector<std::size_t> firstShape(count, shapes);
  std::map<std::array<double, 3>, std::size_t> byValue;
  for (std::size_t s = 0; s < shapes; ++s)
    for (std::uint32_t v : shapeVertices[s]) {
      if (v >= count) continue;
      if (firstShape[v] == shapes) {
        firstShape[v] = s;
        const std::array<double, 3> p = {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]};
        auto [at, inserted] = byValue.emplace(p, s);
        if (!inserted) sets.join(s, at->second);
      } else {
        sets.join(s, firstShape[v]);
      }
    }
  std::vector<std::array<double, 3>> lo(shapes, {DBL_MAX, DBL_MAX, DBL_MAX}),
      hi(shapes, {-DBL_MAX, -DBL_MAX, -DBL_MAX});
  for (std::size_t s = 0; s < shapes; ++s) {
    const std::size_t root = sets.find(s);
    for (std::uint32_t v : shapeVertices[s])
      for (std::size_t a = 0; v < count && a < 3; ++a) {
        lo[root][a] = std::min(lo[root][a], positions[3 * std::size_t(v) + a]);
        hi[root][a] = std::max(hi[root][a], positions[3 * std::size_t(v) + a]);
      }
  }
  std::vector<std::array<float, 3>> centres(shapes, {0, 0, 0});
  for (std::size_t s = 0; s < shapes; ++s) {
    const std::size_t root = sets.find(s);
    if (lo[root][0] > hi[root][0]) continue;
    for (int a = 0; a < 3; ++a) centres[s][a] = float(0.5 * lo[root][a] + 0.5 * hi[root][a]);  // no overflow
  }
  return centres;
}

}  // namespace fdphong::io::detail
