// Positive controls for the detectors other GL tests rely on (issue 18, item 4). A detector that
// never fires proves nothing when it stays silent, so each one is shown to fire on a real fault,
// reached through the public API, on this backend, and to stay silent without the fault.
//
// (a) The NaN marker: with FDPHONG_MARK_NONFINITE a non-finite colour comes out magenta (output.glsl).
//     Faults: finite inputs that overflow. A material diffuse of 3e38 lit by a light of intensity 4
//     overflows to +Inf in the diffuse sum; a light colour of 3e38 at intensity 4 is +Inf once
//     packed (colour x intensity), and +Inf x pow(s, shininess) = +Inf x 0 = NaN wherever the
//     highlight is out of reach. (The material's specular colour multiplies the specular sum only
//     after the light loop, so a huge material specular alone makes Inf at highlights, no NaN.)
//     capture() shows that the injected values really are Inf and NaN at the generated vertices.
// (b) The GL error check: Context::drainErrors() (glGetError, which Renderer::draw reports) and
//     Context::debugErrorCount() (KHR_debug errors, asserted zero by the adversarial and embedding
//     tests). Faults: a VAO name that was never generated, a VAO without an element buffer, and a
//     host's own bad call.
#include "drawing.hpp"
#include "gl_fixture.hpp"

#include "gl/context_impl.hpp"
#include "gl/handle.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace fdphong::testing {
namespace {

constexpr int kSize = 64;

const gl::Functions& G() { return context().impl().gl; }

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::vector<NamedConfig> modes() {
  return {{"phong", phongConfig()},
          {"gouraud", gouraudConfig()},
          {"subdiv native 4", subdivisionConfig(4)},
          {"subdiv lattice 4", subdivisionConfig(4, TessellationPattern::Lattice)},
          {"subdiv conventional 4", conventionalConfig(4)},
          {"subdiv adaptive", adaptiveConfig()}};
}

struct Injection {
  const char* name;
  Material material;
  float intensity;
  float lightColour;  // every channel of the light's colour
  // At the generated vertices (capture): +1 some vertex must have one, -1 none may, 0 either.
  int inf, nan;
};

std::vector<Injection> injections() {
  Material plain;
  Material hugeDiffuse;
  hugeDiffuse.diffuse = {3e38f, 3e38f, 3e38f};
  return {
      {"none (finite)", plain, 4.0f, 1.0f, -1, -1},
      {"diffuse overflow to Inf", hugeDiffuse, 4.0f, 1.0f, +1, -1},
      // Inf too: in the diffuse sum, and at the highlight, where pow(s, shininess) > 0
      {"specular Inf x 0 = NaN", plain, 4.0f, 3e38f, 0, +1},
  };
}

TEST(DetectorControls, NanMarkerFiresOnInjectedNonFiniteColours) {
  auto started = std::chrono::steady_clock::now();
  auto mesh = builtinMesh("sphere");
  ASSERT_TRUE(mesh) << mesh.error();
  auto target = OffscreenTarget::create(context(), kSize, kSize);
  ASSERT_TRUE(target);
  const int debugBefore = context().debugErrorCount();

  for (const Injection& inj : injections()) {
    std::vector<Light> lights = testLights(1);
    lights[0].intensity = inj.intensity;
    lights[0].colour = {inj.lightColour, inj.lightColour, inj.lightColour};
    for (const NamedConfig& m : modes()) {
      SCOPED_TRACE(std::string(inj.name) + ", " + m.name);
      Image images[2];
      for (bool marked : {false, true}) {
        Config c = m.config;
        if (marked) c.extraDefines = {"FDPHONG_MARK_NONFINITE"};
        auto r = Renderer::create(context(), c);
        ASSERT_TRUE(r) << r.error();
        r->setCamera(orbitCamera(20, 15, 3.0f, kSize, kSize));
        ASSERT_TRUE(r->setLights(lights));
        Status accepted = r->setMaterial(inj.material);
        ASSERT_TRUE(accepted) << "the injection must pass the API's checks: " << accepted.error();
        images[marked] = render(*r, *mesh, *target);
        if (marked && m.config.mode == ShadingMode::Subdivision) {
          // The injected values, as the evaluation stage emitted them.
          auto captured = r->capture(*mesh);
          ASSERT_TRUE(captured) << captured.error();
          bool inf = false, nan = false;
          for (const auto& v : *captured)
            for (float x : {v.diffuse.x, v.diffuse.y, v.diffuse.z, v.specular.x, v.specular.y, v.specular.z}) {
              inf = inf || std::isinf(x);
              nan = nan || std::isnan(x);
            }
          if (inj.inf) {
            EXPECT_EQ(inf, inj.inf > 0) << "Inf at a generated vertex";
          }
          if (inj.nan) {
            EXPECT_EQ(nan, inj.nan > 0) << "NaN at a generated vertex";
          }
        }
      }
      const Image& plain = images[0];
      const Image& marked = images[1];
      ASSERT_GT(coveredPixels(plain), kSize * kSize / 8) << "the scene must be drawn";
      long magentaPlain = countColour(plain, 255, 0, 255);
      long magentaMarked = countColour(marked, 255, 0, 255);
      EXPECT_EQ(magentaPlain, 0) << "magenta without the marker: the control would not tell the marker from the scene";
      bool injected = inj.inf > 0 || inj.nan > 0;
      if (injected) {
        // Most of the lit half of the sphere: at least a tenth of what is covered.
        EXPECT_GT(magentaMarked, coveredPixels(marked) / 10) << "the marker did not fire on a non-finite colour";
      } else {
        EXPECT_EQ(magentaMarked, 0) << "the marker fired on finite colours";
        EXPECT_EQ(plain.pixels, marked.pixels) << "the marker changed finite pixels";
      }
      std::printf("%-26s %-22s covered %5ld, magenta %5ld marked / %ld plain\n", inj.name, m.name.c_str(),
                  coveredPixels(marked), magentaMarked, magentaPlain);
      if (::testing::Test::HasFailure()) {
        std::string name = std::string(inj.name) + "-" + m.name;
        for (char& ch : name)
          if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '-';
        (void)writePng(outputDirectory() + "/marker-" + name + "-plain.png", plain);
        (void)writePng(outputDirectory() + "/marker-" + name + "-marked.png", marked);
      }
      EXPECT_EQ(context().drainErrors(), "");
    }
  }
  EXPECT_EQ(context().debugErrorCount(), debugBefore);
  std::printf("NaN marker controls: %.2f s\n", seconds(started));
}

// A name glGenVertexArrays never returned in this context (names are handed out from 1 upwards).
constexpr GLuint kNoSuchVao = 0x7ffff123u;
constexpr GLuint kNoSuchTexture = 0x7ffff321u;

TEST(DetectorControls, GlErrorChecksCatchProvokedErrors) {
  auto started = std::chrono::steady_clock::now();
  const gl::Functions& g = G();
  ASSERT_TRUE(context().info().debugOutput) << "KHR_debug is not available: debugErrorCount() would always be 0";
  auto mesh = builtinMesh("sphere");
  ASSERT_TRUE(mesh) << mesh.error();
  auto target = OffscreenTarget::create(context(), kSize, kSize);
  ASSERT_TRUE(target);
  ASSERT_EQ(context().drainErrors(), "");
  gl().logErrors.clear();

  // 1. The host's own error: glGetError and KHR_debug both see it, once.
  int before = context().debugErrorCount();
  g.BindVertexArray(kNoSuchVao);
  EXPECT_EQ(context().debugErrorCount(), before + 1) << "KHR_debug did not report glBindVertexArray(never generated)";
  EXPECT_EQ(context().drainErrors(), "GL_INVALID_OPERATION");
  EXPECT_EQ(context().drainErrors(), "") << "drainErrors() must drain";
  ASSERT_EQ(gl().logErrors.size(), 1u) << "the KHR_debug error reaches the log callback as an error";
  EXPECT_NE(gl().logErrors[0].find("GL debug: "), std::string::npos) << gl().logErrors[0];
  std::printf("host error logged as: %s\n", gl().logErrors[0].c_str());
  gl().logErrors.clear();

  for (Config c : {Config{}, [] {
                     Config p;
                     p.mode = ShadingMode::Phong;
                     return p;
                   }()}) {
    SCOPED_TRACE(modeName(c.mode));
    auto r = Renderer::create(context(), c);
    ASSERT_TRUE(r) << r.error();
    r->setCamera(orbitCamera(20, 15, 3.0f, kSize, kSize));
    ASSERT_TRUE(r->setLights(testLights(1)));

    // Negative control: a good draw raises nothing.
    target->clear({0, 0, 0});
    before = context().debugErrorCount();
    Status good = r->draw(*mesh);
    EXPECT_TRUE(good) << good.error();
    EXPECT_EQ(context().debugErrorCount(), before);
    const Image drawn = target->read();
    ASSERT_GT(coveredPixels(drawn), 0);

    // 2. drawVertexArray with a VAO name that does not exist: refused up front (glIsVertexArray),
    //    naming the VAO, without raising a GL error in the host's context (cases 1 and 3 are the
    //    KHR_debug detector's positive controls).
    target->clear({0, 0, 0});
    before = context().debugErrorCount();
    Status bogus = r->drawVertexArray(kNoSuchVao, mesh->indexCount());
    EXPECT_FALSE(bogus) << "a draw through a VAO name that does not exist succeeded";
    EXPECT_NE(bogus.error().find("GL_INVALID_OPERATION"), std::string::npos) << bogus.error();
    EXPECT_NE(bogus.error().find("vertex array " + std::to_string(kNoSuchVao)), std::string::npos) << bogus.error();
    EXPECT_EQ(context().debugErrorCount(), before) << "the refusal raised a GL error in the host's context";
    EXPECT_EQ(context().drainErrors(), "") << "the draw drained (and reported) its own errors";
    EXPECT_EQ(coveredPixels(target->read()), 0) << "nothing can have been drawn";
    std::printf("%s, VAO that does not exist: \"%s\", %d KHR_debug error(s)\n", modeName(c.mode), bogus.error().c_str(),
                context().debugErrorCount() - before);

    // 3. A base-colour texture name that does not exist: glBindTexture fails inside the draw.
    Material badTexture;
    badTexture.baseColourTexture = kNoSuchTexture;
    ASSERT_TRUE(r->setMaterial(badTexture));
    target->clear({0, 0, 0});
    before = context().debugErrorCount();
    Status noTexture = r->draw(*mesh);
    EXPECT_FALSE(noTexture) << "a draw binding a texture name that does not exist succeeded";
    EXPECT_NE(noTexture.error().find("GL_INVALID_OPERATION"), std::string::npos) << noTexture.error();
    EXPECT_GE(context().debugErrorCount(), before + 1) << "KHR_debug missed the error";
    EXPECT_EQ(context().drainErrors(), "");
    std::printf("%s, texture that does not exist: \"%s\", %d KHR_debug error(s)\n", modeName(c.mode),
                noTexture.error().c_str(), context().debugErrorCount() - before);
    ASSERT_TRUE(r->setMaterial(Material{}));

    // The renderer is still usable, and draws what it drew before, bit for bit.
    target->clear({0, 0, 0});
    before = context().debugErrorCount();
    Status again = r->draw(*mesh);
    EXPECT_TRUE(again) << again.error();
    EXPECT_EQ(context().debugErrorCount(), before);
    EXPECT_EQ(target->read().pixels, drawn.pixels);
    EXPECT_FALSE(gl().logErrors.empty()) << "the provoked errors reach the log callback";
    gl().logErrors.clear();
  }
  EXPECT_EQ(context().drainErrors(), "");
  std::printf("GL error controls: %.2f s\n", seconds(started));
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
