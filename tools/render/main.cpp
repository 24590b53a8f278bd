// fdphong-render: the headless main job. Renders a model or builtin scene in one mode to PNG,
// optionally compares it with per-pixel Phong of the same frame, and writes statistics as JSON.
// Exit codes: 0 ok, 1 render or input error, 2 usage.
#include "scene_view.hpp"

#include <fdphong/headless.hpp>
#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace fdphong;

namespace {

template <class T>
bool parseList(const std::string& text, char separator, std::vector<T>& out) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) {
    std::stringstream value(item);
    T v;
    if (!(value >> v) || !value.eof()) return false;
    out.push_back(v);
  }
  return true;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "fdphong-render: %s\n", message.c_str());
  return 1;
}

int usage(const std::string& message) {
  std::fprintf(stderr, "fdphong-render: %s\nRun with --help for usage.\n", message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fdphong-render: render a scene headless with per-pixel Phong, Gouraud or the paper's\n"
               "forward-difference subdivision, and measure it against per-pixel Phong."};
  std::string model = io::defaultSceneName();
  std::string mode = "subdiv", pattern = "native", size = "800x600", backendName, background = "0.1,0.1,0.12";
  std::string camera, out, stats, compareTo;
  int level = 4, lights = 3, frames = 5, batchBudget = 0;
  float shininess = 0;
  bool noCull = false, noClip = false, noRecovery = false, noDualSpace = false, conventional = false;
  bool blinn = false, srgb = false, noHTest = false, adaptive = false;
  float errorTarget = 2.0f, pixelsPerEdge = 1.0f;
  int maxLevel = 64;
  app.add_option("model", model, "glTF (.gltf/.glb), OBJ (.obj) or builtin:NAME (" + [] {
    std::string s;
    for (auto& n : io::builtinSceneNames()) s += (s.empty() ? "" : ", ") + n;
    return s;
  }() + ")")->capture_default_str();
  app.add_option("--mode", mode, "phong | gouraud | subdiv")->capture_default_str();
  app.add_option("--level", level, "uniform subdivision level, 1..64")->capture_default_str();
  app.add_option("--pattern", pattern, "native (GL triangle domain) | lattice (the paper's pattern)")->capture_default_str();
  app.add_option("--size", size, "WIDTHxHEIGHT in pixels")->capture_default_str();
  app.add_option("--lights", lights, "number of point lights, 0..16")->capture_default_str();
  app.add_option("--shininess", shininess, "override every material's shininess (1..1024)");
  app.add_option("--backend", backendName, "egl | osmesa (default: $FDPHONG_BACKEND or egl)");
  app.add_option("--background", background, "R,G,B in 0..1")->capture_default_str();
  app.add_option("--camera", camera, "AZIMUTH,ELEVATION,DISTANCE (degrees, degrees, world units; distance 0 frames the scene)");
  app.add_option("--out", out, "write the image to FILE.png");
  app.add_option("--stats", stats, "write statistics to FILE.json");
  app.add_option("--compare-to", compareTo, "phong: also render per-pixel Phong and add error metrics");
  app.add_option("--frames", frames, "timed frames after one warm-up frame (frame_ms is their median)")->capture_default_str();
  app.add_option("--batch-budget", batchBudget, "generated triangles per draw call (0 = automatic)")->capture_default_str();
  app.add_flag("--no-cull", noCull, "no back-face culling (pre-culling per patch in subdiv mode)");
  app.add_flag("--no-clip", noClip, "no pre-clipping of patches outside the frustum");
  app.add_flag("--adaptive", adaptive, "per-edge levels from screen size and specular need instead of --level");
  app.add_option("--error-target", errorTarget, "adaptive: tolerated RMS colour error over covered pixels, in 1/255 units")
      ->capture_default_str();
  app.add_option("--pixels-per-edge", pixelsPerEdge, "adaptive: shortest generated edge worth making, in pixels")
      ->capture_default_str();
  app.add_option("--max-level", maxLevel, "adaptive: cap on any edge's level (1..64)")->capture_default_str();
  app.add_flag("--no-htest", noHTest, "subdivide patches that cannot hold a highlight too (no H-test)");
  app.add_flag("--no-recovery", noRecovery, "naive forward differences on shared edges (shows the paper's Fig. 3 anomaly)");
  app.add_flag("--no-dual-space", noDualSpace, "project every generated vertex instead of the corners only");
  app.add_flag("--conventional", conventional, "conventional tessellation shader (barycentric, full transform per vertex)");
  app.add_flag("--blinn", blinn, "Blinn-Phong instead of Phong reflection");
  app.add_flag("--srgb", srgb, "sRGB-encode the output (default: linear)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  Config config;
  Result<ShadingMode> parsedMode = parseMode(mode);
  if (!parsedMode) return usage("--" + parsedMode.error());
  config.mode = *parsedMode;
  Result<TessellationPattern> parsedPattern = parsePattern(pattern);
  if (!parsedPattern) return usage("--" + parsedPattern.error());
  if (level < 1 || level > 64) return usage("--level " + std::to_string(level) + " is out of range (1..64)");
  if (lights < 0 || lights > kMaxLights) return usage("--lights " + std::to_string(lights) + " is out of range (0..16)");
  if (app.count("--shininess") && !(shininess >= 1 && shininess <= 1024))
    return usage("--shininess " + std::to_string(shininess) + " is out of range (1..1024)");
  if (frames < 1 || frames > 1000) return usage("--frames " + std::to_string(frames) + " is out of range (1..1000)");
  if (batchBudget < 0) return usage("--batch-budget must be >= 0");
  if (app.count("--level") && adaptive) return usage("--level and --adaptive exclude each other");
  if ((app.count("--error-target") || app.count("--pixels-per-edge") || app.count("--max-level")) && !adaptive)
    return usage("--error-target, --pixels-per-edge and --max-level need --adaptive");
  if (!(errorTarget > 0 && errorTarget <= 255)) return usage("--error-target " + std::to_string(errorTarget) + " is out of range (0..255]");
  if (!(pixelsPerEdge >= 0.5f && pixelsPerEdge <= 4096)) return usage("--pixels-per-edge is out of range (0.5..4096)");
  if (maxLevel < 1 || maxLevel > 64) return usage("--max-level " + std::to_string(maxLevel) + " is out of range (1..64)");
  if (adaptive && *parsedPattern == TessellationPattern::Lattice) return usage("--adaptive needs --pattern native (the lattice takes one level for all edges)");
  if (!compareTo.empty() && compareTo != "phong") return usage("--compare-to " + compareTo + ": only phong is supported");
  std::vector<int> wh;
  std::string sizeText = size;
  for (char& c : sizeText) c = c == 'x' ? ',' : c;
  if (!parseList(sizeText, ',', wh) || wh.size() != 2 || wh[0] < 1 || wh[1] < 1 || wh[0] > 16384 || wh[1] > 16384)
    return usage("--size " + size + ": expected WIDTHxHEIGHT, each 1..16384");
  std::vector<float> bg;
  if (!parseList(background, ',', bg) || bg.size() != 3) return usage("--background " + background + ": expected R,G,B");
  for (float c : bg)
    if (!(c >= 0.0f && c <= 1.0f)) return usage("--background " + background + ": each of R,G,B must be in 0..1");
  std::vector<float> cam = {30, 20, 0};
  if (!camera.empty()) {
    cam.clear();
    if (!parseList(camera, ',', cam) || cam.size() != 3)
      return usage("--camera " + camera + ": expected AZIMUTH,ELEVATION,DISTANCE");
  }
  for (float v : cam)
    if (!std::isfinite(v)) return usage("--camera " + camera + ": values must be finite");
  config.level = level;
  config.pattern = *parsedPattern;
  config.cullBackFaces = !noCull;
  config.clip = !noClip;
  config.recovery = !noRecovery;
  config.dualSpace = !noDualSpace;
  config.conventional = conventional;
  config.reflection = blinn ? ReflectionModel::BlinnPhong : ReflectionModel::Phong;
  config.srgbOutput = srgb;
  config.batchTriangleBudget = batchBudget;
  config.hTest = !noHTest;
  config.adaptive = adaptive;
  config.errorTarget = errorTarget;
  config.pixelsPerEdge = pixelsPerEdge;
  config.maxLevel = maxLevel;

  Result<HeadlessBackend> backend = backendName.empty() ? defaultBackend() : parseBackend(backendName);
  if (!backend) return usage(backend.error());
  Result<io::Scene> scene = io::loadScene(model);
  if (!scene) return fail(scene.error());
  if (scene->objects.empty()) return fail(model + ": the scene has no triangles to draw");
  for (auto& w : scene->warnings) std::fprintf(stderr, "fdphong-render: warning: %s\n", w.c_str());

  Result<HeadlessContext> headless = HeadlessContext::create(*backend);
  if (!headless) return fail(headless.error());
  ContextOptions options;
  options.log = [](LogLevel severity, std::string_view message) {
    if (severity >= LogLevel::Warning) std::fprintf(stderr, "fdphong-render: %.*s\n", int(message.size()), message.data());
  };
  Result<Context> context = Context::create(headless->getProcAddress(), options);
  if (!context) return fail(context.error());
  Result<tools::GpuScene> gpu = tools::upload(*context, *scene);
  if (!gpu) return fail(model + ": " + gpu.error());
  Result<OffscreenTarget> target = OffscreenTarget::create(*context, wh[0], wh[1]);
  if (!target) return fail(target.error());
  Result<Renderer> renderer = Renderer::create(*context, config);
  if (!renderer) return fail(renderer.error());
  renderer->setCamera(tools::orbitCamera(*scene, cam[0], cam[1], cam[2], wh[0], wh[1]));
  if (Status s = renderer->setLights(tools::defaultLights(*scene, lights)); !s) return fail(s.error());
  Vec3 backgroundColour{bg[0], bg[1], bg[2]};

  Result<tools::FrameTiming> timing = tools::timeFrames(*context, *renderer, *gpu, *target, backgroundColour, 1, frames, shininess);
  if (!timing) return fail(timing.error());
  Image image = target->read();

  nlohmann::json j;
  j["renderer"] = context->info().renderer;
  j["gl_version"] = context->info().version;
  j["backend"] = fdphong::backendName(*backend);
  j["model"] = model;
  j["mode"] = modeName(config.mode);
  j["level"] = config.mode != ShadingMode::Subdivision ? 0 : adaptive ? -1 : level;  // -1: adaptive
  j["pattern"] = config.mode == ShadingMode::Subdivision ? patternName(config.pattern) : "none";
  j["conventional"] = conventional;
  j["recovery"] = config.recovery;
  j["dual_space"] = config.dualSpace;
  j["cull"] = config.cullBackFaces;
  j["clip"] = config.clip;
  j["htest"] = config.hTest;
  j["adaptive"] = config.adaptive;
  if (adaptive) j["error_target"] = errorTarget;
  j["width"] = wh[0];
  j["height"] = wh[1];
  j["lights"] = lights;
  j["triangles"] = gpu->triangles;
  const Stats& st = timing->stats;
  j["patches"] = st.patches;
  j["patches_culled"] = st.patchesCulledBackFace + st.patchesCulledFrustum;
  j["patches_culled_backface"] = st.patchesCulledBackFace;
  j["patches_culled_frustum"] = st.patchesCulledFrustum;
  j["patches_whole"] = st.patchesWhole;
  j["patches_subdivided"] = st.patchesSubdivided;
  j["patch_counts_measured"] = st.patchCountsMeasured;
  j["primitives_generated"] = st.primitivesGenerated;
  j["evaluation_invocations"] = st.evaluationInvocations;
  j["draw_calls"] = st.drawCalls;
  j["frame_ms"] = timing->medianMs;
  j["gpu_ms"] = timing->gpuMs;
  j["frames"] = frames;

  if (compareTo == "phong") {
    Config reference = config;
    reference.mode = ShadingMode::Phong;
    if (Status s = renderer->setConfig(reference); !s) return fail(s.error());
    target->clear(backgroundColour, 0.0f);
    Stats ignored;
    if (Status s = tools::drawScene(*renderer, *gpu, ignored, shininess); !s) return fail(s.error());
    Image phong = target->read();
    ImageComparison c = compareImages(phong, image);
    j["compare_to"] = "phong";
    j["psnr"] = c.psnr;
    j["rmse"] = c.rmse;
    j["max_error"] = c.maxError;
    j["pixels_over_2"] = c.pixelsOver2;
    j["pixels_over_8"] = c.pixelsOver8;
    j["covered_pixels"] = c.coveredPixels;
    j["crack_pixels"] = c.crackPixels;
  }
  if (!out.empty())
    if (Status s = writePng(out, image); !s) return fail(s.error());
  if (!stats.empty()) {
    std::ofstream file(stats);
    if (!(file << j.dump(2) << "\n")) return fail(stats + ": cannot write statistics");
  } else {
    std::printf("%s\n", j.dump(2).c_str());
  }
  return 0;
}
