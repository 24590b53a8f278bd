// Shared set-up of the GL tests: a headless context on the backend named by --backend=egl|osmesa
// (or $FDPHONG_BACKEND), an fdphong::Context, and a few scene helpers. Every GL test binary prints
// the backend and GL_RENDERER first, so a failure report says what it ran on.
#pragma once

#include <fdphong/fdphong.hpp>
#include <fdphong/headless.hpp>
#include <fdphong/io.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace fdphong::testing {

/// The context every test of this binary shares (created once in main).
struct GlEnvironment {
  HeadlessBackend backend = HeadlessBackend::Egl;
  std::unique_ptr<HeadlessContext> headless;
  std::unique_ptr<Context> context;
  std::vector<std::string> logErrors;  ///< LogLevel::Error messages seen (GL debug errors included)
};
GlEnvironment& gl();
inline const Context& context() { return *gl().context; }

/// main() for GL test binaries: parses --backend=, creates the context, runs the tests.
int runGlTests(int argc, char** argv);

/// A camera looking at the origin from (azimuth, elevation) degrees at `distance`.
Camera orbitCamera(float azimuthDegrees, float elevationDegrees, float distance, int width, int height,
                   float fovyDegrees = 40.0f, float zNear = 0.05f, float zFar = 100.0f);
/// The default test light set: `count` point lights around the scene, deterministic.
std::vector<Light> testLights(int count = 1);

/// Renders `mesh` with `config` into a fresh target, returns the image (background alpha 0).
Image render(Renderer& renderer, const Mesh& mesh, OffscreenTarget& target, const Mat4& model = Mat4::identity());

/// Directory for artefacts of failing tests (build tree): $FDPHONG_TEST_OUTPUT or ./test-output.
std::string outputDirectory();
/// Source directory of the project (for goldens and shaders), from the FDPHONG_SOURCE_DIR define.
std::string sourceDirectory();

}  // namespace fdphong::testing
