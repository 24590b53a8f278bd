// Recursive (Fig. 1) and forward-difference (§II) subdivision.
#include <fdphong/reference/subdivision.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace ref = fdphong::reference;

namespace {

std::array<ref::SubdivisionVertex, 3> sampleTriangle(int attributes) {
  std::array<ref::SubdivisionVertex, 3> t{};
  const double eye[3][3] = {{-1, -1, -5}, {1.5, -0.7, -5.5}, {0.2, 1.3, -4.5}};
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t c = 0; c < 3; ++c) {
      t[k].eye[c] = eye[k][c];
      t[k].normal[c] = 0.1 * double(k + c);
      t[k].screen[c] = 10.0 * eye[k][c] + 3.0 * double(c);
    }
    t[k].hasScreen = true;
    t[k].attributeCount = attributes;
    for (int a = 0; a < attributes; ++a) t[k].attributes[std::size_t(a)] = double(a) + 0.25 * double(k * k);
  }
  return t;
}

/// A scheme's run over sampleTriangle(attributes), with what it counted.
struct Counted {
  ref::OperationCounters counters;
  ref::SubdivisionResult result;
};
template <class Scheme>
Counted countedRun(const Scheme& scheme, int attributes) {
  const auto t = sampleTriangle(attributes);
  Counted out;
  out.result = scheme.run(t[0], t[1], t[2], &out.counters);
  return out;
}

/// The triangles of a result as sorted lattice triples (orientation-independent).
std::set<std::vector<int>> triangleSet(const ref::SubdivisionResult& r) {
  std::set<std::vector<int>> set;
  for (const auto& t : r.triangles) {
    std::vector<int> key;
    for (int index : t) {
      key.push_back(r.vertices[std::size_t(index)].lattice.i * 1000 + r.vertices[std::size_t(index)].lattice.j);
    }
    std::sort(key.begin(), key.end());
    set.insert(key);
  }
  return set;
}

}  // namespace

TEST(RecursiveSubdivision, TraceFollowsFigure1) {
  const auto t = sampleTriangle(0);
  std::vector<std::string> trace;
  ref::RecursiveSubdivision(4).run(t[0], t[1], t[2], nullptr, &trace);
  ASSERT_GE(trace.size(), 13u);
  EXPECT_EQ(trace[0], "Push vertices 1, 2, 3 (3 write)");
  EXPECT_EQ(trace[1], "Pop vertices 1, 2, 3 (3 read)");
  EXPECT_EQ(trace[2], "Gen vertices 4, 5, 6");
  // Fig. 1's four children, pushed in reverse so that the stack pops (1, 4, 5) first.
  EXPECT_EQ(trace[3], "Push vertices 5, 6, 3 (3 write)");
  EXPECT_EQ(trace[4], "Push vertices 4, 6, 5 (3 write)");
  EXPECT_EQ(trace[5], "Push vertices 4, 2, 6 (3 write)");
  EXPECT_EQ(trace[6], "Push vertices 1, 4, 5 (3 write)");
  EXPECT_EQ(trace[7], "Pop vertices 1, 4, 5 (3 read)");
  EXPECT_EQ(trace[8], "Gen vertices 7, 8, 9");  // Fig. 1 lists them as 7, 9, 8: m01=7, m02=8, m12=9
  EXPECT_EQ(trace[9], "Output triangle 1, 7, 8");
  EXPECT_EQ(trace[10], "Output triangle 7, 4, 9");
  EXPECT_EQ(trace[11], "Output triangle 7, 9, 8");
  EXPECT_EQ(trace[12], "Output triangle 8, 9, 5");
}

TEST(RecursiveSubdivision, StackTrafficAtLevel4Is30) {
  const auto [c, r] = countedRun(ref::RecursiveSubdivision(4), 5);
  EXPECT_EQ(c.stackPushes, 5u);
  EXPECT_EQ(c.stackPops, 5u);
  EXPECT_EQ(c.memoryWrites, 15u);
  EXPECT_EQ(c.memoryReads, 15u);
  EXPECT_EQ(c.memoryAccesses(), 30u);
  EXPECT_EQ(c.maxStackDepth, 4u);
  EXPECT_EQ(c.verticesGenerated, 15u);  // 3 + 4*3 midpoints, shared ones twice
  EXPECT_EQ(r.triangles.size(), 16u);
  EXPECT_EQ(r.vertices.size(), 15u);  // distinct lattice points
}

TEST(RecursiveSubdivision, PowerOfTwoTrafficFormula) {
  for (int d = 1; d <= 6; ++d) {
    const int level = 1 << d;
    const ref::OperationCounters c = countedRun(ref::RecursiveSubdivision(level), 0).counters;
    const std::uint64_t pushes = ((std::uint64_t(1) << (2 * d)) - 1) / 3;  // 1 + 4 + ... + 4^(d-1)
    EXPECT_EQ(c.stackPushes, pushes) << level;
    EXPECT_EQ(c.memoryAccesses(), 6 * pushes) << level;
  }
}

TEST(ForwardDifferenceSubdivision, OneAccessPerVertex) {
  const auto [c, r] = countedRun(ref::ForwardDifferenceSubdivision(4), 5);
  EXPECT_EQ(c.memoryWrites, 15u);
  EXPECT_EQ(c.memoryReads, 1u);
  EXPECT_EQ(c.memoryAccesses(), 16u);
  EXPECT_EQ(c.vectorAdditions, 2u + 14u);  // two difference vectors, then one step per vertex after Va
  EXPECT_EQ(r.vertices.size(), 15u);
  EXPECT_EQ(r.triangles.size(), 16u);
}

TEST(ForwardDifferenceSubdivision, CountsForEveryLevel) {
  for (int level = 1; level <= 64; ++level) {
    const auto [c, r] = countedRun(ref::ForwardDifferenceSubdivision(level), 2);
    const std::size_t vertices = std::size_t((level + 1) * (level + 2) / 2);
    EXPECT_EQ(r.vertices.size(), vertices);
    EXPECT_EQ(r.triangles.size(), std::size_t(level * level));
    EXPECT_EQ(c.memoryAccesses(), vertices + 1);
    for (std::size_t v = 0; v < r.vertices.size(); ++v) {
      EXPECT_EQ(ref::latticeIndex(r.vertices[v].lattice), int(v));
    }
  }
}

TEST(ForwardDifferenceSubdivision, AccumulatedVerticesMatchTheLattice) {
  const auto t = sampleTriangle(3);
  const int level = 16;
  const auto r = ref::ForwardDifferenceSubdivision(level).run(t[0], t[1], t[2]);
  for (const auto& v : r.vertices) {
    const double i = v.lattice.i, j = v.lattice.j;
    for (std::size_t c = 0; c < 3; ++c) {
      const double exact =
          t[0].eye[c] + i * (t[1].eye[c] - t[0].eye[c]) / level + j * (t[2].eye[c] - t[1].eye[c]) / level;
      EXPECT_NEAR(v.eye[c], exact, 1e-12);
    }
    const double exactAttribute = t[0].attributes[2] + i * (t[1].attributes[2] - t[0].attributes[2]) / level +
                                  j * (t[2].attributes[2] - t[1].attributes[2]) / level;
    EXPECT_NEAR(v.attributes[2], exactAttribute, 1e-12);
  }
  // The last vertex accumulated is Vc.
  EXPECT_NEAR(r.vertices.back().eye[0], t[2].eye[0], 1e-12);
}

TEST(Subdivision, BothSchemesProduceTheSameMesh) {
  const auto t = sampleTriangle(2);
  for (int level : {1, 2, 4, 6, 8, 12, 16, 30}) {
    const auto recursive = ref::RecursiveSubdivision(level).run(t[0], t[1], t[2]);
    const auto forward = ref::ForwardDifferenceSubdivision(level).run(t[0], t[1], t[2]);
    EXPECT_EQ(triangleSet(recursive), triangleSet(forward)) << level;
    ASSERT_EQ(recursive.vertices.size(), forward.vertices.size()) << level;
    for (const auto& v : recursive.vertices) {
      const auto& w = forward.vertices[std::size_t(ref::latticeIndex(v.lattice))];
      for (std::size_t c = 0; c < 3; ++c) {
        EXPECT_NEAR(v.eye[c], w.eye[c], 1e-12);
        EXPECT_NEAR(v.screen[c], w.screen[c], 1e-11);
      }
    }
  }
}

TEST(RecursiveSubdivision, NonPowerOfTwoSplitsByPrimeFactors) {
  EXPECT_EQ(ref::RecursiveSubdivision(12).splitFactors(), (std::vector<int>{2, 2, 3}));
  EXPECT_EQ(ref::RecursiveSubdivision(7).splitFactors(), (std::vector<int>{7}));
  EXPECT_TRUE(ref::RecursiveSubdivision(1).splitFactors().empty());
  EXPECT_EQ(countedRun(ref::RecursiveSubdivision(12), 0).counters.stackPushes, 1u + 4u + 16u);
}
