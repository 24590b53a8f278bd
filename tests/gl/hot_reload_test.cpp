// Hot reload (issue 18, item 5): Renderer::reloadShaders with Config::shaderDirectory pointing at a
// copy of shaders/ that the test edits. What is asserted, step by step:
//   - the copy draws exactly what the embedded shaders draw;
//   - an edit on disk changes nothing until reloadShaders() (compiled programs are kept), and after
//     it the edit is what draws (a working edit: flat green), so a reload that ignored the directory
//     would fail here;
//   - a broken stage (a syntax error in colour.frag) or a broken include (include/lighting.glsl)
//     makes reloadShaders() fail naming shaders/<file>:<line> of the edit; the old program is gone:
//     every draw then fails with exactly that message, touches no pixel, and the error is logged
//     once; another mode whose stages do not use the file still draws; fixing the file alone does
//     not bring the program back, the next reloadShaders() does;
//   - after the fix the image equals the original bit for bit, with the same patch counts.
#include "drawing.hpp"
#include "gl_fixture.hpp"

#include <fdphong/metrics.hpp>

#include <unistd.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fdphong::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 64;
const Vec3 kBackground{0.1f, 0.1f, 0.12f};

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

// `text` with `line` inserted before the first line that starts with `before`; `at` gets the
// 1-based number the inserted line has in the result.
std::string insertBefore(const std::string& text, const std::string& before, const std::string& line, int& at) {
  std::istringstream in(text);
  std::string out, current;
  int number = 0;
  at = 0;
  while (std::getline(in, current)) {
    ++number;
    if (!at && current.rfind(before, 0) == 0) {
      out += line + "\n";
      at = number;
      ++number;
    }
    out += current + "\n";
  }
  return out;
}

// The message names shaders/<file>:<line> exactly (":12" must not pass for ":1").
::testing::AssertionResult namesFileLine(const std::string& message, const std::string& file, int line) {
  std::string key = "shaders/" + file + ":" + std::to_string(line);
  for (std::size_t at = message.find(key); at != std::string::npos; at = message.find(key, at + 1)) {
    std::size_t end = at + key.size();
    if (end == message.size() || !std::isdigit(static_cast<unsigned char>(message[end])))
      return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "\"" << message << "\" does not name " << key;
}

// fdphong's own error messages logged since `from` (the driver may log the compile error too,
// through KHR_debug, as "GL debug: ..." with its unmapped source numbers).
std::vector<std::string> fdphongLogErrors(std::size_t from) {
  std::vector<std::string> out;
  for (std::size_t i = from; i < gl().logErrors.size(); ++i)
    if (gl().logErrors[i].rfind("GL debug: ", 0) != 0) out.push_back(gl().logErrors[i]);
  return out;
}

struct TempShaderDirectory {
  fs::path path;
  TempShaderDirectory() {
    path = fs::temp_directory_path() /
           ("fdphong-hot-reload-" + std::string(backendName(gl().backend)) + "-" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::copy(fs::path(sourceDirectory()) / "shaders", path, fs::copy_options::recursive);
  }
  ~TempShaderDirectory() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

TEST(HotReload, BrokenEditIsNamedFixedEditDrawsTheOriginalAgain) {
  auto started = std::chrono::steady_clock::now();
  TempShaderDirectory dir;
  const fs::path colourFrag = dir.path / "colour.frag";
  const fs::path lighting = dir.path / "include" / "lighting.glsl";
  const std::string colourOriginal = readText(colourFrag);
  const std::string lightingOriginal = readText(lighting);
  ASSERT_FALSE(colourOriginal.empty());
  ASSERT_FALSE(lightingOriginal.empty());

  auto mesh = builtinMesh("sphere");
  ASSERT_TRUE(mesh) << mesh.error();
  auto target = OffscreenTarget::create(context(), kSize, kSize);
  ASSERT_TRUE(target);

  Config config;
  config.level = 3;
  config.shaderDirectory = dir.path.string();
  Config phong = config;
  phong.mode = ShadingMode::Phong;
  auto setUp = [&](Renderer& r) {
    r.setCamera(orbitCamera(30, 20, 3.0f, kSize, kSize));
    EXPECT_TRUE(r.setLights(testLights(2)));
  };
  auto draw = [&](Renderer& r) { return drawFrame(r, *mesh, *target, kBackground); };
  target->clear(kBackground, 0.0f);
  const Image background = target->read();
  const std::size_t logBefore = gl().logErrors.size();
  const int debugBefore = context().debugErrorCount();

  // The embedded shaders' image, then the copy's: the same.
  Config embeddedConfig = config;
  embeddedConfig.shaderDirectory.clear();
  auto embedded = Renderer::create(context(), embeddedConfig);
  ASSERT_TRUE(embedded) << embedded.error();
  setUp(*embedded);
  Frame reference = draw(*embedded);
  ASSERT_TRUE(reference.status) << reference.status.error();
  ASSERT_GT(coveredPixels(reference.image), kSize * kSize / 8);
  const PatchCounts referenceCounts = patchCounts(reference.stats);

  auto r = Renderer::create(context(), config);
  ASSERT_TRUE(r) << r.error();
  setUp(*r);
  Frame original = draw(*r);
  ASSERT_TRUE(original.status) << original.status.error();
  ASSERT_EQ(original.image.pixels, reference.image.pixels)
      << "the copied directory must draw what the embedded shaders draw";

  // A working edit: flat green. Without a reload nothing changes; with one, the edit draws.
  {
    int at = 0;
    writeText(colourFrag, insertBefore(colourOriginal, "void main()",
                                       "#define fdphongCombine(d, s, uv) vec4(0.0, 1.0, 0.0, 1.0)", at));
    Frame unreloaded = draw(*r);
    EXPECT_TRUE(unreloaded.status) << unreloaded.status.error();
    EXPECT_EQ(unreloaded.image.pixels, original.image.pixels) << "an edit took effect without reloadShaders()";
    Status reloaded = r->reloadShaders();
    ASSERT_TRUE(reloaded) << reloaded.error();
    Frame green = draw(*r);
    ASSERT_TRUE(green.status) << green.status.error();
    EXPECT_EQ(coveredPixels(green.image), coveredPixels(original.image));
    EXPECT_EQ(countColour(green.image, 0, 255, 0), coveredPixels(green.image))
        << "after reloadShaders() the edited colour.frag must be what draws";
    writeText(colourFrag, colourOriginal);
    ASSERT_TRUE(r->reloadShaders());
    EXPECT_EQ(draw(*r).image.pixels, original.image.pixels);
  }

  struct Break {
    const char* what;
    fs::path file;
    std::string relative;  // as the error names it, under shaders/
    const std::string& text;
    std::string before;  // the edit goes in front of the first line starting with this
  };
  const Break breaks[] = {
      {"a syntax error in a stage", colourFrag, "colour.frag", colourOriginal, "void main()"},
      {"a syntax error in an include", lighting, "include/lighting.glsl", lightingOriginal, "FdphongLit fdphongLight("},
  };
  for (const Break& b : breaks) {
    SCOPED_TRACE(b.what);
    int line = 0;
    writeText(b.file, insertBefore(b.text, b.before, "float fdphongBroken = ;", line));
    ASSERT_GT(line, 1) << "the edit's anchor \"" << b.before << "\" is not in " << b.relative;

    const std::size_t logs = gl().logErrors.size();
    Status reloaded = r->reloadShaders();
    ASSERT_FALSE(reloaded) << "reloadShaders() accepted " << b.relative << " with a syntax error at line " << line;
    const std::string error = reloaded.error();
    std::printf("%s: reloadShaders() -> %s\n", b.what, error.c_str());
    EXPECT_TRUE(namesFileLine(error, b.relative, line));
    EXPECT_NE(error.find("failed to compile"), std::string::npos) << error;
    const std::vector<std::string> logged = fdphongLogErrors(logs);
    ASSERT_EQ(logged.size(), 1u) << "the compile error is logged once";
    EXPECT_EQ(logged[0], error) << "the log carries the returned message";
    const std::size_t logsAfterReload = gl().logErrors.size();
    const int debugAfterReload = context().debugErrorCount();

    // The old program is gone: every draw fails with the same message and touches no pixel.
    for (int attempt = 0; attempt < 2; ++attempt) {
      Frame refused = draw(*r);
      EXPECT_FALSE(refused.status) << "draw() after a failed reload drew (with a stale program?)";
      EXPECT_EQ(refused.status.error(), error) << "draw() must report the reload's error";
      EXPECT_EQ(refused.image.pixels, background.pixels) << "a refused draw touched the framebuffer";
    }
    EXPECT_EQ(gl().logErrors.size(), logsAfterReload) << "later draws return the error without logging anything";
    EXPECT_EQ(context().debugErrorCount(), debugAfterReload) << "a refused draw makes no GL call that fails";

    // Fixing the file alone brings nothing back: the failure is kept until the next reload.
    writeText(b.file, b.text);
    Frame stillRefused = draw(*r);
    EXPECT_FALSE(stillRefused.status);
    EXPECT_EQ(stillRefused.status.error(), error);

    Status fixed = r->reloadShaders();
    ASSERT_TRUE(fixed) << fixed.error();
    Frame again = draw(*r);
    ASSERT_TRUE(again.status) << again.status.error();
    EXPECT_EQ(again.image.pixels, original.image.pixels)
        << "after the fix the image must equal the original: max " << maxChannelDifference(again.image, original.image);
    EXPECT_EQ(patchCounts(again.stats), referenceCounts) << "after the fix the patch counts must equal the original's";
  }

  // The broken stage only fails the programs that use it: Phong (phong.vert/.frag) still draws
  // through the same renderer, and going back to subdivision reports colour.frag again.
  {
    int line = 0;
    writeText(colourFrag, insertBefore(colourOriginal, "void main()", "float fdphongBroken = ;", line));
    Status reloaded = r->reloadShaders();
    ASSERT_FALSE(reloaded);
    EXPECT_TRUE(namesFileLine(reloaded.error(), "colour.frag", line));
    Status toPhong = r->setConfig(phong);
    EXPECT_TRUE(toPhong) << "phong does not use colour.frag: " << toPhong.error();
    Frame phongDrawn = draw(*r);
    EXPECT_TRUE(phongDrawn.status) << phongDrawn.status.error();
    EXPECT_GT(coveredPixels(phongDrawn.image), kSize * kSize / 8);
    Status back = r->setConfig(config);
    EXPECT_FALSE(back) << "the broken subdivision program came back without a reload";
    EXPECT_EQ(back.error(), reloaded.error());
    EXPECT_EQ(r->config().mode, ShadingMode::Subdivision)
        << "setConfig applies a valid config even when it cannot compile";
    EXPECT_EQ(draw(*r).status.error(), reloaded.error());
    writeText(colourFrag, colourOriginal);
    ASSERT_TRUE(r->reloadShaders());
    EXPECT_EQ(draw(*r).image.pixels, original.image.pixels);
  }

  EXPECT_EQ(context().drainErrors(), "");
  // Only the compile errors provoked above were logged: fdphong's, one per broken reload (three),
  // and whatever the driver said about them through KHR_debug (Mesa: one each), nothing else.
  const std::vector<std::string> ours = fdphongLogErrors(logBefore);
  EXPECT_EQ(ours.size(), 3u);
  for (const std::string& message : ours) EXPECT_NE(message.find("failed to compile"), std::string::npos) << message;
  int driverMessages = 0;
  for (std::size_t i = logBefore; i < gl().logErrors.size(); ++i)
    if (gl().logErrors[i].rfind("GL debug: ", 0) == 0) {
      ++driverMessages;
      EXPECT_NE(gl().logErrors[i].find("syntax error"), std::string::npos) << gl().logErrors[i];
    }
  EXPECT_EQ(context().debugErrorCount() - debugBefore, driverMessages)
      << "KHR_debug errors other than the compile errors";
  EXPECT_LE(driverMessages, 3);
  gl().logErrors.resize(logBefore);
  std::printf("hot reload: %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
