// Frame-level statistics (Renderer::beginFrame, frameStats): a frame of many objects is read once,
// from what the GPU has finished, and never waits for a draw in flight. The waits are counted, not
// timed: the renderer gets its GL entry points through a loader that wraps glGetQueryObjectui64v.
// A call that asks for GL_QUERY_RESULT blocks until the query's draw is done, unless the query was
// found available before: those that were not are the waits.
#include "gl_fixture.hpp"

#include <cstring>
#include <set>

namespace fdphong::testing {
namespace {

using GetQueryObjectui64v = void (*)(unsigned, unsigned, std::uint64_t*);
GetQueryObjectui64v realGetQueryObjectui64v = nullptr;
std::uint64_t resultReads = 0;  // GL_QUERY_RESULT of a query not known to be available: a wait
std::uint64_t availablePolls = 0;  // GL_QUERY_RESULT_AVAILABLE: never waits
std::set<unsigned> knownAvailable;  // queries a poll found available, until their result is read

constexpr unsigned kQueryResult = 0x8866, kQueryResultAvailable = 0x8867;

void countingGetQueryObjectui64v(unsigned id, unsigned pname, std::uint64_t* value) {
  if (pname == kQueryResult && knownAvailable.erase(id) == 0) ++resultReads;
  realGetQueryObjectui64v(id, pname, value);
  if (pname != kQueryResultAvailable) return;
  ++availablePolls;
  if (*value) knownAvailable.insert(id);
}

GetProcAddress countingLoader(GetProcAddress real) {
  return [real](const char* name) -> ProcAddress {
    ProcAddress p = real(name);
    if (std::strcmp(name, "glGetQueryObjectui64v") != 0 || !p) return p;
    realGetQueryObjectui64v = reinterpret_cast<GetQueryObjectui64v>(p);
    return reinterpret_cast<ProcAddress>(&countingGetQueryObjectui64v);
  };
}

constexpr int kObjects = 24;
constexpr int kSize = 160;

class FrameStatistics : public ::testing::Test {
 protected:
  void SetUp() override {
    ContextOptions options;
    auto c = Context::create(countingLoader(gl().headless->getProcAddress()), options);
    ASSERT_TRUE(c) << c.error();
    counted = std::make_unique<Context>(std::move(c).value());
    // Alternating shapes, so the draws differ (a sum of equal parts would hide a dropped one).
    for (int i = 0; i < kObjects; ++i) {
      auto m = Mesh::create(*counted, i % 2 ? io::makeIcosphere(2) : io::makeTorus(24, 12));
      ASSERT_TRUE(m) << m.error();
      meshes.push_back(std::move(m).value());
    }
    auto t = OffscreenTarget::create(*counted, kSize, kSize);
    ASSERT_TRUE(t) << t.error();
    target = std::make_unique<OffscreenTarget>(std::move(t).value());
  }
  Renderer makeRenderer(bool collectStats = true, ShadingMode mode = ShadingMode::Subdivision) {
    Config config;
    config.collectStats = collectStats;
    config.mode = mode;
    config.adaptive = mode == ShadingMode::Subdivision;
    config.errorTarget = 1.0f;  // patches of several levels, and patch counters
    auto r = Renderer::create(*counted, config);
    EXPECT_TRUE(r) << r.error();
    r->setCamera(orbitCamera(20, 25, 9, kSize, kSize));
    EXPECT_TRUE(r->setLights(testLights(3)));
    return std::move(r).value();
  }
  Mat4 placement(int i) const {
    return translation({double(i % 6) * 1.1 - 2.75, double(i / 6) * 1.1 - 1.65, 0.0}) * scaling({0.45f, 0.45f, 0.45f});
  }
  // One frame: every object drawn; with `each`, stats() after each one, summed.
  Stats drawFrame(Renderer& r, bool each) {
    Stats sum;
    sum.gpuMilliseconds = 0;
    target->clear({0, 0, 0}, 0.0f);
    for (int i = 0; i < kObjects; ++i) {
      Status s = r.draw(meshes[std::size_t(i)], placement(i));
      EXPECT_TRUE(s) << s.error();
      if (each) sum += r.stats();
    }
    return sum;
  }
  std::unique_ptr<Context> counted;
  std::vector<Mesh> meshes;
  std::unique_ptr<OffscreenTarget> target;
};

TEST_F(FrameStatistics, AFrameIsReadOnceWithoutWaitingForAnyDraw) {
  // What each draw did, read the old way: stats() after each object waits for it.
  Renderer reference = makeRenderer();
  drawFrame(reference, true);  // builds the programs
  resultReads = 0;
  const Stats expected = drawFrame(reference, true);
  EXPECT_GE(resultReads, std::uint64_t(kObjects)) << "stats() after a draw waits for it (the counter works)";
  ASSERT_GT(expected.primitivesGenerated, 0u);
  ASSERT_TRUE(expected.patchCountsMeasured) << "the patch counters are part of what a frame adds up";
  counted->finish();

  Renderer r = makeRenderer();
  r.beginFrame();
  drawFrame(r, false);  // frame 1 builds the programs
  counted->finish();
  resultReads = availablePolls = 0;
  for (int frame = 2; frame <= 4; ++frame) {
    r.beginFrame();
    drawFrame(r, false);
    counted->finish();  // as a host's swap would flush it
  }
  const std::uint64_t asked = availablePolls;
  r.beginFrame();  // frame 5: frame 4's results are all in after the finish
  EXPECT_EQ(availablePolls, asked) << "beginFrame asks the GPU nothing (a question flushes llvmpipe's scene)";
  const FrameStats& f = r.frameStats();  // asks, never waiting
  EXPECT_EQ(resultReads, 0u) << "frame statistics waited for a draw";
  EXPECT_GT(availablePolls, 0u);
  // Frames 1-4 read, each draw's queries (primitives, time, and evaluation invocations where the
  // context has them) asked once: after the finish every one is in at the first asking.
  const std::uint64_t queriesPerDraw = expected.invocationsMeasured ? 3 : 2;
  EXPECT_EQ(availablePolls, 4 * kObjects * queriesPerDraw) << "each draw is asked about once";

  ASSERT_TRUE(f.complete);
  EXPECT_EQ(f.frame, 4u);
  EXPECT_EQ(f.draws, std::uint64_t(kObjects));
  EXPECT_EQ(f.drawsUnmeasured, 0u);
  EXPECT_EQ(f.total.primitivesGenerated, expected.primitivesGenerated);
  EXPECT_EQ(f.total.patches, expected.patches);
  EXPECT_EQ(f.total.drawCalls, expected.drawCalls);
  EXPECT_EQ(f.total.patchesSubdivided, expected.patchesSubdivided);
  EXPECT_EQ(f.total.patchesWhole, expected.patchesWhole);
  EXPECT_EQ(f.total.patchesCulledBackFace, expected.patchesCulledBackFace);
  EXPECT_EQ(f.total.evaluationInvocations, expected.evaluationInvocations);
  EXPECT_EQ(f.total.clustersPlain, expected.clustersPlain);
  EXPECT_EQ(f.total.clustersPatch, expected.clustersPatch);
  EXPECT_GE(f.total.gpuMilliseconds, 0.0) << "GPU times add while every draw measured one";
}

TEST_F(FrameStatistics, WithoutAFlushTheLastCompleteFrameStaysAndNothingWaits) {
  Renderer r = makeRenderer();
  EXPECT_FALSE(r.frameStats().complete) << "no frame has ended yet";
  r.beginFrame();
  drawFrame(r, false);
  counted->finish();
  r.beginFrame();
  const FrameStats first = r.frameStats();
  ASSERT_TRUE(first.complete);
  ASSERT_EQ(first.frame, 1u);
  resultReads = 0;
  // Frames drawn back to back, never flushed by the host: whatever frameStats() says, it is a
  // whole frame, and reading it waited for nothing.
  for (int frame = 0; frame < 3; ++frame) {
    drawFrame(r, false);
    r.beginFrame();
    const FrameStats& f = r.frameStats();
    EXPECT_TRUE(f.complete);
    EXPECT_GE(f.frame, first.frame);
    EXPECT_EQ(f.draws, std::uint64_t(kObjects));
    EXPECT_EQ(f.total.primitivesGenerated, first.total.primitivesGenerated) << "the same frame, all of it";
  }
  EXPECT_EQ(resultReads, 0u);
}

TEST_F(FrameStatistics, StatsAfterADrawCountsInItsFrame) {
  Renderer r = makeRenderer();
  r.beginFrame();
  const Stats each = drawFrame(r, true);  // the host still reads some draws itself
  r.beginFrame();
  const FrameStats& f = r.frameStats();
  ASSERT_TRUE(f.complete) << "every draw of the frame was read by stats()";
  EXPECT_EQ(f.draws, std::uint64_t(kObjects));
  EXPECT_EQ(f.total.primitivesGenerated, each.primitivesGenerated);
  EXPECT_EQ(f.total.drawCalls, each.drawCalls);
}

// Draws that measure nothing still count in their frame (their CPU counts), and take no slot for
// long: more of them than the renderer keeps slots for, frame after frame.
TEST_F(FrameStatistics, UnmeasuredDrawsCountAndHoldNoSlot) {
  Renderer r = makeRenderer(false);
  for (int frame = 0; frame < 4; ++frame) {
    r.beginFrame();
    for (int repeat = 0; repeat < 4; ++repeat) drawFrame(r, false);  // 96 draws a frame
  }
  r.beginFrame();
  const FrameStats& f = r.frameStats();
  ASSERT_TRUE(f.complete);
  EXPECT_EQ(f.frame, 4u);
  EXPECT_EQ(f.draws, std::uint64_t(4 * kObjects));
  EXPECT_GT(f.total.patches, 0u);
  EXPECT_EQ(f.total.primitivesGenerated, 0u) << "nothing measured";
}

// A host's first frame of more measured draws than the pool keeps without frames (kSlots, 64): the
// frame is complete, every draw measured. (fdphong-render failed on 2CylinderEngine's 115 objects:
// "51 of 115 draws unmeasured", the pool having grown only once the frame statistics were polled.)
// Gouraud too: its draws never poll for the batch sizer, which adaptive subdivision's do.
TEST_F(FrameStatistics, AFirstFrameOfManyDrawsIsMeasuredWhole) {
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Subdivision}) {
    SCOPED_TRACE(mode == ShadingMode::Gouraud ? "Gouraud" : "adaptive subdivision");
    Renderer r = makeRenderer(true, mode);
    r.beginFrame();
    for (int repeat = 0; repeat < 5; ++repeat) drawFrame(r, false);  // 120 draws
    counted->finish();
    r.beginFrame();
    const FrameStats& f = r.frameStats();
    ASSERT_TRUE(f.complete);
    EXPECT_EQ(f.frame, 1u);
    EXPECT_EQ(f.draws, std::uint64_t(5 * kObjects));
    EXPECT_EQ(f.drawsUnmeasured, 0u);
    EXPECT_GT(f.total.primitivesGenerated, 0u);
  }
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
