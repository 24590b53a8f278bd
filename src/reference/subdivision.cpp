// Recursive (Fig. 1) and forward-difference (§II) subdivision. See fdphong/reference/subdivision.hpp.
#include <fdphong/reference/subdivision.hpp>

#include <algorithm>
#include <cassert>
#include <map>
#include <utility>

namespace fdphong::reference {

int latticeIndex(LatticeCoord coord) { return coord.i * (coord.i + 1) / 2 + coord.j; }

int latticeVertexCount(int level) { return (level + 1) * (level + 2) / 2; }

std::vector<std::array<LatticeCoord, 3>> latticeTriangles(int level) {
  std::vector<std::array<LatticeCoord, 3>> triangles;
  triangles.reserve(std::size_t(level) * std::size_t(level));
  for (int i = 0; i < level; ++i) {
    for (int j = 0; j <= i; ++j) {
      triangles.push_back({LatticeCoord{i, j}, LatticeCoord{i + 1, j}, LatticeCoord{i + 1, j + 1}});
      if (j < i) triangles.push_back({LatticeCoord{i, j}, LatticeCoord{i + 1, j + 1}, LatticeCoord{i, j + 1}});
    }
  }
  return triangles;
}

namespace {

/// w0*a + w1*b + w2*c on every linear field; the lattice coordinate is passed in (exact ints).
SubdivisionVertex blend(const SubdivisionVertex& a, const SubdivisionVertex& b, const SubdivisionVertex& c, double w0,
                        double w1, double w2, LatticeCoord lattice) {
  SubdivisionVertex v;
  for (int k = 0; k < 3; ++k) {
    v.eye[k] = w0 * a.eye[k] + w1 * b.eye[k] + w2 * c.eye[k];
    v.normal[k] = w0 * a.normal[k] + w1 * b.normal[k] + w2 * c.normal[k];
    v.screen[k] = w0 * a.screen[k] + w1 * b.screen[k] + w2 * c.screen[k];
  }
  v.hasScreen = a.hasScreen && b.hasScreen && c.hasScreen;
  v.attributeCount = a.attributeCount;
  for (int k = 0; k < v.attributeCount; ++k) {
    v.attributes[std::size_t(k)] =
        w0 * a.attributes[std::size_t(k)] + w1 * b.attributes[std::size_t(k)] + w2 * c.attributes[std::size_t(k)];
  }
  v.lattice = lattice;
  return v;
}

/// a + d on every linear field (one forward-difference accumulation step).
SubdivisionVertex accumulate(const SubdivisionVertex& a, const SubdivisionVertex& d, LatticeCoord lattice) {
  SubdivisionVertex v = a;
  for (int k = 0; k < 3; ++k) {
    v.eye[k] += d.eye[k];
    v.normal[k] += d.normal[k];
    v.screen[k] += d.screen[k];
  }
  for (int k = 0; k < v.attributeCount; ++k) v.attributes[std::size_t(k)] += d.attributes[std::size_t(k)];
  v.lattice = lattice;
  return v;
}

/// (to - from) / level on every linear field (a difference vector).
SubdivisionVertex differenceVector(const SubdivisionVertex& from, const SubdivisionVertex& to, int level) {
  SubdivisionVertex d = from;
  const double inverse = 1.0 / double(level);
  for (int k = 0; k < 3; ++k) {
    d.eye[k] = (to.eye[k] - from.eye[k]) * inverse;
    d.normal[k] = (to.normal[k] - from.normal[k]) * inverse;
    d.screen[k] = (to.screen[k] - from.screen[k]) * inverse;
  }
  for (int k = 0; k < d.attributeCount; ++k) {
    d.attributes[std::size_t(k)] = (to.attributes[std::size_t(k)] - from.attributes[std::size_t(k)]) * inverse;
  }
  return d;
}

std::vector<int> primeFactorsAscending(int value) {
  std::vector<int> factors;
  for (int p = 2; p * p <= value; ++p) {
    while (value % p == 0) {
      factors.push_back(p);
      value /= p;
    }
  }
  if (value > 1) factors.push_back(value);
  return factors;
}

/// A triangle on the recursion stack: three vertices, their Fig. 1 numbers, its depth.
struct StackTriangle {
  std::array<SubdivisionVertex, 3> v;
  std::array<int, 3> number;
  std::size_t depth;
};

std::string joinNumbers(const std::array<int, 3>& n) {
  return std::to_string(n[0]) + ", " + std::to_string(n[1]) + ", " + std::to_string(n[2]);
}

/// Collects output triangles into a SubdivisionResult, de-duplicating vertices by lattice point.
class ResultBuilder {
 public:
  explicit ResultBuilder(int level) { result_.level = level; }
  void addTriangle(const std::array<SubdivisionVertex, 3>& v) {
    std::array<int, 3> indices{};
    for (std::size_t k = 0; k < 3; ++k) {
      auto key = std::make_pair(v[k].lattice.i, v[k].lattice.j);
      auto found = index_.find(key);
      if (found == index_.end()) {
        found = index_.emplace(key, int(result_.vertices.size())).first;
        result_.vertices.push_back(v[k]);
      }
      indices[k] = found->second;
    }
    result_.triangles.push_back(indices);
  }
  SubdivisionResult take() { return std::move(result_); }

 private:
  SubdivisionResult result_;
  std::map<std::pair<int, int>, int> index_;
};

}  // namespace

RecursiveSubdivision::RecursiveSubdivision(int level) : level_(level), factors_(primeFactorsAscending(level)) {
  assert(level >= 1);
}

SubdivisionResult RecursiveSubdivision::run(const SubdivisionVertex& a, const SubdivisionVertex& b,
                                            const SubdivisionVertex& c, OperationCounters* counters,
                                            std::vector<std::string>* trace) const {
  ResultBuilder builder(level_);
  SubdivisionVertex va = a, vb = b, vc = c;
  va.lattice = {0, 0};
  vb.lattice = {level_, 0};
  vc.lattice = {level_, level_};
  if (factors_.empty()) {  // level 1: nothing to subdivide
    builder.addTriangle({va, vb, vc});
    if (trace) trace->push_back("Output triangle 1, 2, 3");
    return builder.take();
  }

  std::vector<StackTriangle> stack;
  int nextNumber = 4;
  auto push = [&](StackTriangle t) {
    if (trace) trace->push_back("Push vertices " + joinNumbers(t.number) + " (3 write)");
    stack.push_back(std::move(t));
    if (counters) {
      counters->stackPushes += 1;
      counters->memoryWrites += 3;
      counters->maxStackDepth = std::max<std::uint64_t>(counters->maxStackDepth, stack.size());
    }
  };
  push(StackTriangle{{va, vb, vc}, {1, 2, 3}, 0});

  while (!stack.empty()) {
    StackTriangle t = std::move(stack.back());
    stack.pop_back();
    if (counters) {
      counters->stackPops += 1;
      counters->memoryReads += 3;
    }
    if (trace) trace->push_back("Pop vertices " + joinNumbers(t.number) + " (3 read)");

    // The p-section points Q(r, s) = v0 + (r/p)(v1 - v0) + (s/p)(v2 - v1), 0 <= s <= r <= p.
    const int p = factors_[t.depth];
    const LatticeCoord l0 = t.v[0].lattice, l1 = t.v[1].lattice, l2 = t.v[2].lattice;
    std::vector<SubdivisionVertex> q(std::size_t(latticeVertexCount(p)));
    std::vector<int> number(q.size(), 0);
    std::vector<int> generatedNumbers;
    // Number the generated points the way Fig. 1 does for p = 2: m01, m02, m12.
    std::vector<std::pair<int, int>> order;
    for (int r = 0; r <= p; ++r)
      for (int s = 0; s <= r; ++s) order.emplace_back(r, s);
    if (p == 2) order = {{0, 0}, {2, 0}, {2, 2}, {1, 0}, {1, 1}, {2, 1}};
    for (auto [r, s] : order) {
      const std::size_t index = std::size_t(latticeIndex({r, s}));
      const double w0 = double(p - r) / p, w1 = double(r - s) / p, w2 = double(s) / p;
      const bool corner = (r == 0) || (r == p && s == 0) || (r == p && s == p);
      if (corner) {
        const int k = r == 0 ? 0 : (s == 0 ? 1 : 2);
        q[index] = t.v[std::size_t(k)];
        number[index] = t.number[std::size_t(k)];
        continue;
      }
      // Lattice coordinates interpolate exactly: the sub-triangle's edges span multiples of p.
      LatticeCoord lattice{(l0.i * (p - r) + l1.i * (r - s) + l2.i * s) / p,
                           (l0.j * (p - r) + l1.j * (r - s) + l2.j * s) / p};
      q[index] = blend(t.v[0], t.v[1], t.v[2], w0, w1, w2, lattice);
      number[index] = nextNumber++;
      generatedNumbers.push_back(number[index]);
      if (counters) {
        counters->verticesGenerated += 1;
        counters->attributeInterpolations += std::uint64_t(q[index].attributeCount);
      }
    }
    if (trace) {
      std::string line = "Gen vertices ";
      for (std::size_t k = 0; k < generatedNumbers.size(); ++k) {
        line += (k ? ", " : "") + std::to_string(generatedNumbers[k]);
      }
      trace->push_back(line);
    }

    std::vector<std::array<LatticeCoord, 3>> children = latticeTriangles(p);
    const bool last = t.depth + 1 == factors_.size();
    if (last) {
      for (const auto& child : children) {
        std::array<SubdivisionVertex, 3> v{};
        std::array<int, 3> n{};
        for (std::size_t k = 0; k < 3; ++k) {
          v[k] = q[std::size_t(latticeIndex(child[k]))];
          n[k] = number[std::size_t(latticeIndex(child[k]))];
        }
        builder.addTriangle(v);
        if (trace) trace->push_back("Output triangle " + joinNumbers(n));
      }
    } else {
      for (auto child = children.rbegin(); child != children.rend(); ++child) {
        StackTriangle s;
        s.depth = t.depth + 1;
        for (std::size_t k = 0; k < 3; ++k) {
          s.v[k] = q[std::size_t(latticeIndex((*child)[k]))];
          s.number[k] = number[std::size_t(latticeIndex((*child)[k]))];
        }
        push(std::move(s));
      }
    }
  }
  return builder.take();
}

ForwardDifferenceSubdivision::ForwardDifferenceSubdivision(int level) : level_(level) { assert(level >= 1); }

SubdivisionResult ForwardDifferenceSubdivision::run(const SubdivisionVertex& a, const SubdivisionVertex& b,
                                                    const SubdivisionVertex& c, OperationCounters* counters) const {
  SubdivisionResult result;
  result.level = level_;
  result.vertices.reserve(std::size_t(latticeVertexCount(level_)));
  if (counters) {
    counters->memoryReads += 1;  // the parent triangle record
    counters->vectorAdditions += 2;  // the two difference vectors
  }
  const SubdivisionVertex dy = differenceVector(a, b, level_);
  const SubdivisionVertex dx = differenceVector(b, c, level_);

  auto emit = [&](const SubdivisionVertex& v) {
    result.vertices.push_back(v);
    if (counters) {
      counters->memoryWrites += 1;  // "generating one vertex only accesses memory once"
      counters->verticesGenerated += 1;
      counters->attributeInterpolations += std::uint64_t(v.attributeCount);
    }
  };

  SubdivisionVertex rowStart = a;  // accumulator 1: advanced by dy
  rowStart.lattice = {0, 0};
  for (int i = 0; i <= level_; ++i) {
    if (i > 0) {
      rowStart = accumulate(rowStart, dy, {i, 0});
      if (counters) counters->vectorAdditions += 1;
    }
    SubdivisionVertex walker = rowStart;  // accumulator 2: advanced by dx
    emit(walker);
    for (int j = 1; j <= i; ++j) {
      walker = accumulate(walker, dx, {i, j});
      if (counters) counters->vectorAdditions += 1;
      emit(walker);
    }
  }
  for (const auto& t : latticeTriangles(level_)) {
    result.triangles.push_back({latticeIndex(t[0]), latticeIndex(t[1]), latticeIndex(t[2])});
  }
  return result;
}

}  // namespace fdphong::reference
