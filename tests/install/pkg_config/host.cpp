// A host without CMake: built with `c++ $(pkg-config --cflags --libs fdphong fdphong-io
// fdphong-headless)` against the installed prefix (run_pkg_config_consumer.sh), so a .pc with a
// missing library, a wrong order of the static libraries or a wrong path fails to build or link.
// It then uses every library it linked: a headless EGL context (headless), an icosphere
// (io, types), a subdivision render and its statistics (core), a PNG round trip (image).
// Exit 0 when all holds. Usage: host OUTPUT_PNG
#include <fdphong/fdphong.hpp>
#include <fdphong/headless.hpp>
#include <fdphong/image_io.hpp>
#include <fdphong/io.hpp>
#include <fdphong/metrics.hpp>

#include <cstdio>

namespace {

int failures = 0;
void check(bool ok, const char* what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
  failures += ok ? 0 : 1;
}

template <class T>
bool usable(const fdphong::Result<T>& result, const char* what) {
  if (!result) std::fprintf(stderr, "%s: %s\n", what, result.error().c_str());
  return bool(result);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  auto headless = fdphong::HeadlessContext::create(fdphong::HeadlessBackend::Egl);
  if (!usable(headless, "headless context")) return 1;
  auto context = fdphong::Context::create(headless->getProcAddress());
  if (!usable(context, "fdphong context")) return 1;
  const fdphong::MeshData sphere = fdphong::io::makeIcosphere(2);  // 20 * 4^2 = 320 triangles
  auto mesh = fdphong::Mesh::create(*context, sphere);
  auto target = fdphong::OffscreenTarget::create(*context, 64, 64);
  fdphong::Config config;  // subdivision, level 4, native pattern; no filter: every patch is subdivided
  config.cullBackFaces = false;
  config.clip = false;
  config.hTest = false;
  auto renderer = fdphong::Renderer::create(*context, config);
  if (!usable(mesh, "mesh") || !usable(target, "target") || !usable(renderer, "renderer")) return 1;

  fdphong::Camera camera;
  camera.view = fdphong::lookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
  camera.projection = fdphong::perspective(0.9f, 1.0f, 0.1f, 10.0f);
  camera.viewportWidth = camera.viewportHeight = 64;
  renderer->setCamera(camera);
  check(renderer->setLights({fdphong::Light{}}).ok(), "one light accepted");
  target->clear({0, 0, 0});
  fdphong::Status drawn = renderer->draw(*mesh);
  if (!drawn) std::fprintf(stderr, "draw: %s\n", drawn.error().c_str());
  check(drawn.ok(), "the sphere is drawn");
  const fdphong::Stats& stats = renderer->stats();
  std::printf("%llu patches, %llu triangles generated\n", (unsigned long long)stats.patches,
              (unsigned long long)stats.primitivesGenerated);
  check(stats.patches == 320, "320 patches submitted");
  // GL's triangle domain at inner and outer level 4: 18 triangles between the outer ring and the
  // ring inside it, 6 around the centre.
  check(stats.primitivesGenerated == 320 * 24, "24 triangles generated per patch at level 4");

  const fdphong::Image image = target->read();
  long covered = 0;
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) covered += image.pixels[i] == 255 ? 1 : 0;
  // A unit sphere 3 units away under a 0.9 rad field of view is a disc of radius
  // 32 * tan(asin(1/3)) / tan(0.45) = 23.4 pixels, area ~1720; the icosphere's flat faces lie
  // inside the sphere and cover a little less.
  std::printf("%ld of %d pixels covered\n", covered, 64 * 64);
  check(covered > 1550 && covered <= 1725, "the sphere covers a disc of the expected size");
  check(image.pixels[4 * (32 * 64 + 32)] > 0, "the centre of the disc is lit");

  check(fdphong::writePng(argv[1], image, true).ok(), "the render is written as PNG");
  auto back = fdphong::readPng(argv[1]);
  check(back.ok() && fdphong::maxChannelDifference(image, *back) == 0, "the PNG reads back bit for bit");
  return failures == 0 ? 0 : 1;
}
