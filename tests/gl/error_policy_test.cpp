// fdphong's GL error policy, from the host's side: an error the host raised before calling fdphong
// is the host's. fdphong neither swallows it silently (it is logged as a warning that says whose it
// is, and Context::drainErrors() still returns it) nor reports it as its own failure (the upload,
// the draw, the capture and the offscreen target succeed and draw what they draw without it).
#include "gl_fixture.hpp"

#include "gl/context_impl.hpp"

#include <fdphong/headless.hpp>

#include <functional>

namespace fdphong::testing {
namespace {

constexpr int kSize = 64;
constexpr GLuint kNoSuchVao = 987654;

// The host's mistake: glBindVertexArray of a name never generated (GL_INVALID_OPERATION).
void hostError() { context().impl().gl.BindVertexArray(kNoSuchVao); }

template <typename T>
Status statusOf(const Result<T>& r) {
  return r ? Status::success() : Status(Error{r.error()});
}

int covered(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.at(x, y)[3] != 0;
  return n;
}

TEST(ErrorPolicy, TheHostsPendingErrorIsNeitherSwallowedNorBlamedOnFdphong) {
  std::vector<std::string> warnings;
  ContextOptions options;
  options.log = [&](LogLevel level, std::string_view message) {
    if (level == LogLevel::Warning) warnings.emplace_back(message);
  };
  auto own = Context::create(gl().headless->getProcAddress(), options);
  ASSERT_TRUE(own) << own.error();
  ASSERT_EQ(own->drainErrors(), "");
  auto scene = io::builtinScene("sphere");
  ASSERT_TRUE(scene);

  // Reference: everything made and drawn with no error pending.
  auto mesh = Mesh::create(*own, scene->objects[0].mesh);
  ASSERT_TRUE(mesh) << mesh.error();
  auto target = OffscreenTarget::create(*own, kSize, kSize);
  ASSERT_TRUE(target) << target.error();
  auto renderer = Renderer::create(*own);
  ASSERT_TRUE(renderer) << renderer.error();
  renderer->setCamera(orbitCamera(20, 15, 3.0f, kSize, kSize));
  ASSERT_TRUE(renderer->setLights(testLights(2)));
  target->clear({0, 0, 0}, 0);
  ASSERT_TRUE(renderer->draw(*mesh));
  const Image reference = target->read();
  ASSERT_GT(covered(reference), kSize * kSize / 8) << "the sphere must cover the target";
  ASSERT_EQ(own->drainErrors(), "");
  ASSERT_TRUE(warnings.empty());

  struct Step {
    const char* what;
    std::function<Status()> run;
  };
  const Step steps[] = {
      {"mesh upload", [&] { return statusOf(Mesh::create(*own, scene->objects[0].mesh)); }},
      {"texture upload", [&] { return statusOf(Texture::create(*own, Image(4, 4))); }},
      {"offscreen target creation", [&] { return statusOf(OffscreenTarget::create(*own, 8, 8)); }},
      {"draw",
       [&] {
         target->clear({0, 0, 0}, 0);
         return renderer->draw(*mesh);
       }},
      {"capture", [&] { return statusOf(renderer->capture(*mesh)); }},
  };
  for (const Step& step : steps) {
    SCOPED_TRACE(step.what);
    warnings.clear();
    hostError();
    Status s = step.run();
    EXPECT_TRUE(s) << "fdphong reported the host's error as its own: " << s.error();
    ASSERT_EQ(warnings.size(), 1u) << "the host's pending error must be logged once";
    EXPECT_NE(warnings[0].find("GL_INVALID_OPERATION"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("host"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find(step.what), std::string::npos) << warnings[0];
    EXPECT_EQ(own->drainErrors(), "GL_INVALID_OPERATION") << "the host's error must still be there to drain";
    EXPECT_EQ(own->drainErrors(), "");
  }
  // The draw under a pending host error drew what it draws without one.
  target->clear({0, 0, 0}, 0);
  hostError();
  ASSERT_TRUE(renderer->draw(*mesh));
  EXPECT_EQ(target->read().pixels, reference.pixels);
  EXPECT_EQ(own->drainErrors(), "GL_INVALID_OPERATION");

  // Positive control: an error fdphong's own call raises is reported by that call (a texture name
  // that does not exist, bound inside the draw), and is not left behind for the host.
  Material broken;
  broken.baseColourTexture = 876543;
  ASSERT_TRUE(renderer->setMaterial(broken));
  warnings.clear();
  Status failed = renderer->draw(*mesh);
  EXPECT_FALSE(failed) << "a GL error raised inside the draw was not reported";
  EXPECT_NE(failed.error().find("GL_INVALID_OPERATION"), std::string::npos) << failed.error();
  EXPECT_TRUE(warnings.empty()) << "fdphong's own error is not the host's: " << warnings.front();
  EXPECT_EQ(own->drainErrors(), "");
}

}  // namespace
}  // namespace fdphong::testing
int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
