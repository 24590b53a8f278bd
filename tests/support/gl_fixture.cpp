#include "gl_fixture.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace fdphong::testing {

GlEnvironment& gl() {
  static GlEnvironment environment;
  return environment;
}

int runGlTests(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  Result<HeadlessBackend> backend = defaultBackend();
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--backend=", 10) == 0) backend = parseBackend(argv[i] + 10);
  if (!backend) {
    std::fprintf(stderr, "%s\n", backend.error().c_str());
    return 2;
  }
  GlEnvironment& env = gl();
  env.backend = *backend;
  Result<HeadlessContext> headless = HeadlessContext::create(env.backend);
  if (!headless) {
    std::fprintf(stderr, "FAILED: no headless GL 4.5 context on backend %s: %s\n", backendName(env.backend),
                 headless.error().c_str());
    return 1;
  }
  env.headless = std::make_unique<HeadlessContext>(std::move(headless).value());
  ContextOptions options;
  options.debugOutput = true;
  options.log = [](LogLevel level, std::string_view message) {
    if (level == LogLevel::Error) gl().logErrors.emplace_back(message);
    if (level >= LogLevel::Warning) std::fprintf(stderr, "[fdphong] %.*s\n", int(message.size()), message.data());
  };
  Result<Context> context = Context::create(env.headless->getProcAddress(), options);
  if (!context) {
    std::fprintf(stderr, "FAILED: %s\n", context.error().c_str());
    return 1;
  }
  env.context = std::make_unique<Context>(std::move(context).value());
  std::printf("backend: %s\nGL_RENDERER: %s\nGL_VERSION: %s\n", backendName(env.backend),
              env.context->info().renderer.c_str(), env.context->info().version.c_str());
  int result = RUN_ALL_TESTS();
  env.context.reset();
  env.headless.reset();
  return result;
}

Camera orbitCamera(float azimuth, float elevation, float distance, int width, int height, float fovy, float zNear,
                   float zFar) {
  const float rad = 3.14159265358979f / 180.0f;
  Vec3 eye{distance * std::cos(elevation * rad) * std::sin(azimuth * rad), distance * std::sin(elevation * rad),
           distance * std::cos(elevation * rad) * std::cos(azimuth * rad)};
  Camera c;
  c.view = lookAt(eye, {0, 0, 0}, {0, 1, 0});
  c.projection = perspective(fovy * rad, float(width) / float(height), zNear, zFar);
  c.viewportWidth = width;
  c.viewportHeight = height;
  return c;
}

std::vector<Light> testLights(int count) {
  std::vector<Light> lights;
  for (int i = 0; i < count; ++i) {
    Light l;
    float a = 0.7f + 2.4f * float(i);
    l.position = {3.0f * std::cos(a), 2.5f + 0.5f * float(i % 3), 3.0f * std::sin(a) + 2.0f};
    l.colour = {1.0f, 0.95f - 0.1f * float(i % 2), 0.9f};
    l.intensity = count > 1 ? 1.5f / std::sqrt(float(count)) : 1.0f;
    lights.push_back(l);
  }
  return lights;
}

Image render(Renderer& renderer, const Mesh& mesh, OffscreenTarget& target, const Mat4& model) {
  target.clear({0.1f, 0.1f, 0.12f}, 0.0f);
  Status drawn = renderer.draw(mesh, model);
  EXPECT_TRUE(drawn.ok()) << drawn.error();
  return target.read();
}

std::string outputDirectory() {
  const char* env = std::getenv("FDPHONG_TEST_OUTPUT");
  std::string dir = env && *env ? env : "test-output";
  std::filesystem::create_directories(dir);
  return dir;
}

std::string sourceDirectory() { return FDPHONG_SOURCE_DIR; }

}  // namespace fdphong::testing
