// fdphong-render: the headless main job. Renders a model or builtin scene in one mode to PNG,
// optionally compares it with per-pixel Phong of the same frame, and writes statistics as JSON.
// Exit codes: 0 ok, 1 render or input error, 2 usage.
#include "command_line.hpp"
#include "scene_view.hpp"
#include "stats_json.hpp"

#include <fdphong/headless.hpp>
#include <fdphong/image_io.hpp>
#include <fdphong/metrics.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <optional>

using namespace fdphong;

namespace {

constexpr const char* kTool = "fdphong-render";

// The command line. The Config fields that a flag sets as they are are bound to it directly.
struct Options {
  Config config;
  std::string model = io::defaultSceneName();
  std::string mode = "subdiv", pattern = "native", size = "800x600", backendName, background = "0.1,0.1,0.12";
  std::string camera, out, stats, compareTo, costModel;
  int lights = 3, frames = 5;
  float shininess = 0;
  double budgetMs = 0;  // --budget-ms: 0 = none
  bool noCull = false, noClip = false, noRecovery = false, noDualSpace = false, noHTest = false, blinn = false,
       noSpecialise = false;
  // Parsed from the strings above by checkOptions.
  int width = 0, height = 0;
  Vec3 backgroundColour;
  std::vector<float> orbit = {30, 20, 0};  // azimuth, elevation (degrees), distance (0 frames the scene)
};

std::string builtinNames() {
  std::string s;
  for (auto& n : io::builtinSceneNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

void addOptions(CLI::App& app, Options& o) {
  Config& c = o.config;
  app.add_option("model", o.model, "glTF (.gltf/.glb), OBJ (.obj) or builtin:NAME (" + builtinNames() + ")")
      ->capture_default_str();
  app.add_option(
         "--mode", o.mode,
         "phong | gouraud | subdiv | mixed | quadratic | auto (the cheapest per cluster that meets --error-target)")
      ->capture_default_str();
  app.add_option("--level", c.level, "uniform subdivision level, 1..64")->capture_default_str();
  app.add_option("--pattern", o.pattern, "native (GL triangle domain) | lattice (the paper's pattern)")
      ->capture_default_str();
  app.add_option("--size", o.size, "WIDTHxHEIGHT in pixels")->capture_default_str();
  app.add_option("--lights", o.lights, "number of point lights, 0.." + std::to_string(kMaxLights))
      ->capture_default_str();
  app.add_option("--shininess", o.shininess, "override every material's shininess (1..1024)");
  app.add_option("--backend", o.backendName, "egl | osmesa (default: $FDPHONG_BACKEND or egl)");
  app.add_option("--background", o.background, "R,G,B in 0..1")->capture_default_str();
  app.add_option("--camera", o.camera,
                 "AZIMUTH,ELEVATION,DISTANCE (degrees, degrees, world units; distance 0 frames the scene)");
  app.add_option("--out", o.out, "write the image to FILE.png");
  app.add_option("--stats", o.stats, "write statistics to FILE.json");
  app.add_option("--compare-to", o.compareTo, "phong: also render per-pixel Phong and add error metrics");
  app.add_option("--frames", o.frames, "timed frames after one warm-up frame (frame_ms is their median)")
      ->capture_default_str();
  app.add_option("--batch-budget", c.batchTriangleBudget, "generated triangles per draw range, a sub-draw of one multi-draw call (0 = automatic)")
      ->capture_default_str();
  app.add_flag("--no-cull", o.noCull, "no back-face culling (pre-culling per patch in subdiv mode)");
  app.add_flag("--no-clip", o.noClip, "no pre-clipping of patches outside the frustum");
  app.add_flag("--adaptive", c.adaptive, "per-edge levels from screen size and specular need instead of --level");
  app.add_option("--error-target", c.errorTarget,
                 "adaptive: tolerated RMS colour error over covered pixels, in 1/255 units")
      ->capture_default_str();
  app.add_option("--pixels-per-edge", c.pixelsPerEdge, "adaptive: shortest generated edge worth making, in pixels")
      ->capture_default_str();
  app.add_option("--max-level", c.maxLevel, "adaptive: cap on any edge's level (1..64)")->capture_default_str();
  app.add_flag("--no-htest", o.noHTest, "subdivide patches that cannot hold a highlight too (no H-test)");
  app.add_flag("--no-recovery", o.noRecovery,
               "naive forward differences on shared edges (shows the paper's Fig. 3 anomaly)");
  app.add_flag("--no-dual-space", o.noDualSpace, "project every generated vertex instead of the corners only");
  app.add_flag("--conventional", c.conventional,
               "conventional tessellation shader (barycentric, full transform per vertex)");
  app.add_flag("--blinn", o.blinn, "Blinn-Phong instead of Phong reflection");
  app.add_flag("--srgb", c.srgbOutput, "sRGB-encode the output (default: linear)");
  app.add_flag("--tint-paths", c.tintByPath,
               "tint each triangle by the path that drew it: Gouraud green, per-pixel Phong blue, subdivision red, "
               "mixed purple, quadratic yellow (auto mode's choice per cluster)");
  app.add_flag("--light-per-pixel", c.lightPerPixel,
               "draw the frame's own triangles lit per pixel, as Phong does (the reference "
               "--compare-to phong tells silhouette flips by)");
  app.add_flag("--clusters,!--no-clusters", c.clusters,
               "subdiv: the cluster tier, on by default (clusters culled, drawn plain by the Gouraud path, or as "
               "patches; decided on the CPU); --no-clusters sends every triangle to the patch path");
  app.add_option("--budget-ms", o.budgetMs,
                 "adaptive subdivision under a frame-time budget: each frame's error target is steered (FrameBudget) "
                 "so the frames meet B milliseconds; --error-target is where it starts; frame_ms is the median of the "
                 "last frames (implies --adaptive)");
  app.add_option("--cost-model", o.costModel,
                 "auto: PATCH_US,TRIANGLE_US,PIXEL_LIGHT_US,PATCH_DRAW_US, what a patch, a generated triangle, a "
                 "pixel lit by one light and drawing by the patch path at all cost here (default: llvmpipe's; "
                 "scripts/calibrate-costs measures them)");
  app.add_flag("--no-specialise", o.noSpecialise,
               "one general program for any lights (light count, types and flags decided per pixel/vertex)");
}

// The flags that only make sense together, or not at all together.
Status checkCombinations(const CLI::App& app, const Options& o) {
  if (app.count("--budget-ms")) {
    if (!(o.budgetMs > 0 && o.budgetMs <= 60000)) return Error{"--budget-ms must be in (0, 60000] milliseconds"};
    if ((o.config.mode != ShadingMode::Subdivision && o.config.mode != ShadingMode::Auto) || o.config.conventional)
      return Error{"--budget-ms steers adaptive subdivision: it needs --mode subdiv or auto (not --conventional)"};
    if (app.count("--level")) return Error{"--level and --budget-ms exclude each other (the budget sets the levels)"};
  }
  if (app.count("--level") && o.config.adaptive) return Error{"--level and --adaptive exclude each other"};
  const bool adaptive = o.config.adaptive || o.config.mode == ShadingMode::Auto;
  if ((app.count("--error-target") || app.count("--pixels-per-edge") || app.count("--max-level")) && !adaptive)
    return Error{"--error-target, --pixels-per-edge and --max-level need --adaptive or --mode auto"};
  if (app.count("--cost-model") && o.config.mode != ShadingMode::Auto) return Error{"--cost-model needs --mode auto"};
  if (!o.compareTo.empty() && o.compareTo != "phong")
    return Error{"--compare-to " + o.compareTo + ": only phong is supported"};
  return Status::success();
}

// --size, --background and --camera into numbers.
Status parseGeometry(Options& o) {
  if (!tools::parseSize(o.size, 1, 16384, o.width, o.height))
    return Error{"--size " + o.size + ": expected WIDTHxHEIGHT, each 1..16384"};
  std::vector<float> bg;
  if (!tools::parseList(o.background, ',', bg) || bg.size() != 3)
    return Error{"--background " + o.background + ": expected R,G,B"};
  for (float c : bg)
    if (!(c >= 0.0f && c <= 1.0f)) return Error{"--background " + o.background + ": each of R,G,B must be in 0..1"};
  o.backgroundColour = {bg[0], bg[1], bg[2]};
  if (!o.camera.empty()) {
    o.orbit.clear();
    if (!tools::parseList(o.camera, ',', o.orbit) || o.orbit.size() != 3)
      return Error{"--camera " + o.camera + ": expected AZIMUTH,ELEVATION,DISTANCE"};
  }
  return Status::success();
}

// Everything a usage error can be, after CLI11 has parsed: the first problem, named by its flag.
Status checkOptions(const CLI::App& app, Options& o) {
  Config& c = o.config;
  if (Status s = tools::parseShadingFlags(o.mode, o.pattern, c); !s) return s;
  c.cullBackFaces = !o.noCull;
  c.clip = !o.noClip;
  c.recovery = !o.noRecovery;
  c.dualSpace = !o.noDualSpace;
  c.hTest = !o.noHTest;
  c.specialise = !o.noSpecialise;
  if (app.count("--budget-ms") && c.mode == ShadingMode::Subdivision) c.adaptive = true;
  if (!o.costModel.empty()) {
    std::vector<double> v;
    if (!tools::parseList(o.costModel, ',', v) || v.size() != 4)
      return Error{"--cost-model " + o.costModel + ": expected PATCH_US,TRIANGLE_US,PIXEL_LIGHT_US,PATCH_DRAW_US"};
    c.costs = {v[0], v[1], v[2], v[3]};
  }
  c.reflection = o.blinn ? ReflectionModel::BlinnPhong : ReflectionModel::Phong;
  if (Status s = tools::validateConfigFlags(c); !s) return s;
  if (Status s = tools::checkLightCount(o.lights); !s) return s;
  if (app.count("--shininess") && !(o.shininess >= 1 && o.shininess <= 1024))
    return Error{"--shininess " + std::to_string(o.shininess) + " is out of range (1..1024)"};
  if (o.frames < 1 || o.frames > 1000)
    return Error{"--frames " + std::to_string(o.frames) + " is out of range (1..1000)"};
  if (Status s = checkCombinations(app, o); !s) return s;
  return parseGeometry(o);
}

nlohmann::json describeRun(const Context& context, const Options& o, HeadlessBackend backend,
                           const tools::GpuScene& gpu, const tools::FrameTiming& timing) {
  const Config& config = o.config;
  const bool subdivision = config.mode == ShadingMode::Subdivision;
  nlohmann::json j;
  j["renderer"] = context.info().renderer;
  j["gl_version"] = context.info().version;
  j["backend"] = fdphong::backendName(backend);
  j["model"] = o.model;
  j["mode"] = modeName(config.mode);
  j["level"] = !subdivision ? 0 : config.adaptive ? -1 : config.level;  // -1: adaptive
  j["pattern"] = subdivision ? patternName(config.pattern) : "none";
  j["conventional"] = config.conventional;
  j["recovery"] = config.recovery;
  j["dual_space"] = config.dualSpace;
  j["cull"] = config.cullBackFaces;
  j["clip"] = config.clip;
  j["htest"] = config.hTest;
  j["adaptive"] = config.adaptive;
  if (config.adaptive || config.mode == ShadingMode::Auto)
    j["error_target"] = timing.budgeted ? timing.errorTarget : config.errorTarget;
  if (timing.budgeted) {
    j["budget_ms"] = o.budgetMs;
    j["budget_settled_frames"] = timing.framesToSettle;  // frames until the target settled; 0: never
  }
  j["width"] = o.width;
  j["height"] = o.height;
  j["lights"] = o.lights;
  j["triangles"] = gpu.triangles;
  const Stats& st = timing.stats;
  tools::putPatchCounts(j, st);
  tools::putClusterCounts(j, st);
  j["patch_counts_measured"] = st.patchCountsMeasured;
  j["primitives_generated"] = st.primitivesGenerated;
  j["evaluation_invocations"] = st.evaluationInvocations;
  j["draw_calls"] = st.drawCalls;
  j["draw_ranges"] = st.drawRanges;
  j["frame_ms"] = timing.medianMs;
  j["specialise"] = config.specialise;
  j["clusters"] = config.clusters;
  // Programs compiled by the warm-up frame (the scene's variants, after the one of the
  // configuration) and during the timed frames (0: nothing recompiles from frame to frame).
  j["programs_built"] = timing.programsBuiltWarmup;
  j["programs_built_timed"] = timing.programsBuiltTimed;
  j["program_build_ms"] = timing.programBuildMs;
  j["gpu_ms"] = timing.gpuMs;
  j["frames"] = o.frames;
  return j;
}

// --compare-to phong: the same frame in per-pixel Phong, and the error metrics of `image` against it.
// The frame's own triangles lit per pixel (Config::lightPerPixel) tell its
// silhouette flips from its shading error (flips_told_by "triangles"), if they are the frame's (the
// same primitives generated); else the colour rules do ("colours").
Status compareWithPhong(const Context& context, Renderer& renderer, const tools::GpuScene& gpu, OffscreenTarget& target,
                        const Options& o, const tools::FrameTiming& timing, const Image& image, nlohmann::json& j) {
  Config reference = o.config;
  reference.mode = ShadingMode::Phong;
  if (Status s = renderer.setConfig(reference); !s) return s;
  target.clear(o.backgroundColour, 0.0f);
  if (Status s = tools::drawScene(context, renderer, gpu, nullptr, o.shininess); !s) return s;
  j["compare_to"] = "phong";
  const Image phong = target.read();
  Config frame = o.config;
  if (timing.budgeted) frame.errorTarget = timing.errorTarget;
  Result<std::optional<Image>> same = tools::litPerPixelFrame(context, renderer, gpu, target, frame, o.backgroundColour,
                                                              timing.stats.primitivesGenerated, o.shininess);
  if (!same) return Error{same.error()};
  const ImageComparison c = *same ? compareImages(phong, image, **same) : compareImages(phong, image);
  j["flips_told_by"] = *same ? "triangles" : "colours";
  tools::putComparison(j, c);
  tools::putComparisonDetails(j, c);
  tools::putSilhouetteFlips(j, c);
  return Status::success();
}

Status writeOutputs(const Options& o, const Image& image, const nlohmann::json& j) {
  if (!o.out.empty())
    if (Status s = writePng(o.out, image); !s) return s;
  if (o.stats.empty()) {
    std::printf("%s\n", j.dump(2).c_str());
    return Status::success();
  }
  std::ofstream file(o.stats);
  if (!(file << j.dump(2) << "\n")) return Error{o.stats + ": cannot write statistics"};
  return Status::success();
}

// Uploads, renders the timed frames, compares, writes: the run once a context exists.
Status renderScene(const Context& context, HeadlessBackend backend, const io::Scene& scene, const Options& o) {
  Result<tools::GpuScene> gpu = tools::upload(context, scene);
  if (!gpu) return Error{o.model + ": " + gpu.error()};
  Result<OffscreenTarget> target = OffscreenTarget::create(context, o.width, o.height);
  if (!target) return Error{target.error()};
  Result<Renderer> renderer = Renderer::create(context, o.config);
  if (!renderer) return Error{renderer.error()};
  const std::vector<float>& v = o.orbit;
  renderer->setCamera(tools::orbitCamera(scene, v[0], v[1], v[2], o.width, o.height));
  if (Status s = renderer->setLights(tools::defaultLights(scene, o.lights)); !s) return s;
  std::optional<FrameBudget> budget;
  if (o.budgetMs > 0) {
    FrameBudget::Settings settings;
    settings.budgetMs = o.budgetMs;
    settings.initialErrorTarget = o.config.errorTarget;
    budget.emplace(settings);
  }
  Result<tools::FrameTiming> timing = tools::timeFrames(context, *renderer, *gpu, *target, o.backgroundColour, 1,
                                                        o.frames, o.shininess, budget ? &*budget : nullptr);
  if (!timing) return Error{timing.error()};
  Image image = target->read();
  nlohmann::json j = describeRun(context, o, backend, *gpu, *timing);
  if (o.compareTo == "phong")
    if (Status s = compareWithPhong(context, *renderer, *gpu, *target, o, *timing, image, j); !s) return s;
  return writeOutputs(o, image, j);
}

int run(const Options& o) {
  Result<HeadlessBackend> backend = o.backendName.empty() ? defaultBackend() : parseBackend(o.backendName);
  if (!backend) return tools::usageError(kTool, backend.error());
  Result<io::Scene> scene = io::loadScene(o.model);
  if (!scene) return tools::toolError(kTool, scene.error());
  if (scene->objects.empty()) return tools::toolError(kTool, o.model + ": the scene has no triangles to draw");
  for (auto& w : scene->warnings) tools::printMessage(kTool, "warning: " + w);
  Result<HeadlessContext> headless = HeadlessContext::create(*backend);
  if (!headless) return tools::toolError(kTool, headless.error());
  ContextOptions options;
  options.log = tools::warningsTo(std::string(kTool) + ": ");
  Result<Context> context = Context::create(headless->getProcAddress(), options);
  if (!context) return tools::toolError(kTool, context.error());
  if (Status s = renderScene(*context, *backend, *scene, o); !s) return tools::toolError(kTool, s.error());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "fdphong-render: render a scene headless with per-pixel Phong, Gouraud or the paper's\n"
      "forward-difference subdivision, and measure it against per-pixel Phong."};
  Options options;
  addOptions(app, options);
  if (auto code = tools::parseCommandLine(app, argc, argv)) return *code;
  if (Status s = checkOptions(app, options); !s) return tools::usageError(kTool, s.error());
  return run(options);
}
