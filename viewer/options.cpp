#include "options.hpp"

#include "command_line.hpp"

#include <fdphong/io.hpp>

#include <CLI/CLI.hpp>

#include <filesystem>
#include <vector>

namespace fdphong::viewer {
namespace {

constexpr const char* kTool = "fdphong-viewer";
constexpr const char* kViewNames[] = {"shaded", "split", "heatmap"};  // in the order of View

// What CLI11 reads as text (or as a flag the Options hold inverted), turned into Options after.
struct Flags {
  std::string mode = "auto", pattern = "native", view = "shaded", size, camera;
  std::vector<std::string> modelAfter;
  bool noVsync = false, noPanel = false, noStats = false, embedded = false;
};

void addShadingOptions(CLI::App& app, Options& o, Flags& f) {
  app.add_option("model", o.model, "glTF (.gltf/.glb), OBJ (.obj) or builtin:NAME; default " + io::defaultSceneName());
  app.add_option("--mode", f.mode,
                 "auto (the cheapest per cluster that meets the error target) | phong | gouraud | "
                 "subdiv | mixed | quadratic")
      ->capture_default_str();
  app.add_option("--level", o.config.level, "uniform subdivision level, 1..64")->capture_default_str();
  app.add_option("--pattern", f.pattern, "native | lattice")->capture_default_str();
  app.add_flag("--adaptive", o.config.adaptive, "adaptive per-edge levels instead of the uniform level");
  app.add_option("--view", f.view, "shaded | split (Phong | current) | heatmap (error against Phong)")
      ->capture_default_str();
  app.add_flag("--wireframe", o.config.wireframe, "draw the generated triangles over the image");
  app.add_flag("--tint-paths", o.config.tintByPath,
               "tint each triangle by the path that drew it (Gouraud green, per-pixel Phong blue, subdivision red)");
  app.add_option("--size", f.size, "window size WIDTHxHEIGHT (screen coordinates; default 1280x800)");
  app.add_option("--budget-ms", o.budgetMs,
                 "start with the frame budget on at B ms (implies --adaptive; the panel's \"frame budget\")");
  app.add_option("--lights", o.lights, "number of point lights, 0.." + std::to_string(kMaxLights))
      ->capture_default_str();
  app.add_option("--camera", f.camera,
                 "AZIMUTH,ELEVATION,DISTANCE (degrees, degrees, world units; 0 frames the scene)");
  app.add_flag("--no-vsync", f.noVsync, "start with vsync off");
  app.add_flag("--no-panel", f.noPanel, "start with the panel hidden (Tab shows it)");
  app.add_flag("--no-stats", f.noStats, "start with the stats overlay hidden");
}

void addAutomationOptions(CLI::App& app, Options& o, Flags& f) {
  app.add_option("--frames", o.frames, "render N frames, write --screenshot, exit 0 (automation)");
  app.add_option("--screenshot", o.screenshot, "with --frames: PNG written after the last frame");
  app.add_option("--screenshot-dir", o.screenshotDir, "where P writes viewer-NNNN.png")->capture_default_str();
  app.add_flag("--screenshot-ui", o.screenshotUi,
               "screenshots include the panel and overlays (default: the image only)");
  app.add_option("--model-after", f.modelAfter, "N FILE: at frame N load FILE as if it was dropped on the window")
      ->expected(2);
  app.add_option("--shader-dir", o.config.shaderDirectory,
                 "directory searched before the embedded shaders, watched for hot reload (default: none)");
  app.add_flag("--embedded-shaders", f.embedded,
               "use only the shaders compiled into fdphong (the default; overrides --shader-dir)");
  app.add_option("--ui-scale", o.uiScale, "panel scale (default: the monitor's content scale)");
}

Status parseView(const std::string& text, View& view) {
  for (int i = 0; i < 3; ++i)
    if (text == kViewNames[i]) {
      view = View(i);
      return Status::success();
    }
  return Error{"--view " + text + ": expected shaded, split or heatmap"};
}

// --size and --camera: the window and the starting orbit.
Status parseGeometry(const Flags& f, Options& o) {
  if (!f.size.empty() && !tools::parseSize(f.size, 64, 8192, o.width, o.height))
    return Error{"--size " + f.size + ": expected WIDTHxHEIGHT, each 64..8192"};
  if (f.camera.empty()) return Status::success();
  std::vector<float> c;
  if (!tools::parseList(f.camera, ',', c) || c.size() != 3 || c[2] < 0)
    return Error{"--camera " + f.camera + ": expected AZIMUTH,ELEVATION,DISTANCE (distance >= 0)"};
  o.azimuth = c[0];
  o.elevation = c[1];
  o.distance = c[2];
  return Status::success();
}

Status parseAutomation(const Flags& f, Options& o) {
  if (o.budgetMs < 0 || o.budgetMs > 60000) return Error{"--budget-ms must be in (0, 60000] milliseconds"};
  if (o.budgetMs > 0) o.config.adaptive = true;
  if (o.frames < 0 || o.frames > 100000) return Error{"--frames must be 0..100000"};
  if (!o.screenshot.empty() && o.frames == 0) return Error{"--screenshot needs --frames N"};
  if (f.modelAfter.empty()) return Status::success();
  std::vector<int> frame;
  if (!tools::parseList(f.modelAfter[0], ',', frame) || frame.size() != 1)
    return Error{"--model-after " + f.modelAfter[0] + ": expected a frame number, then a file"};
  if (frame[0] < 1) return Error{"--model-after: the frame number must be >= 1"};
  o.modelAfter = std::make_pair(frame[0], f.modelAfter[1]);
  return Status::success();
}

Status checkOptions(const CLI::App& app, const Flags& f, Options& o) {
  if (Status s = tools::parseShadingFlags(f.mode, f.pattern, o.config); !s) return s;
  if (Status s = tools::validateConfigFlags(o.config); !s) return s;
  if (Status s = parseView(f.view, o.view); !s) return s;
  if (Status s = tools::checkLightCount(o.lights); !s) return s;
  if (Status s = parseGeometry(f, o); !s) return s;
  if (Status s = parseAutomation(f, o); !s) return s;
  if (!(o.uiScale == 0 || (o.uiScale >= 0.5f && o.uiScale <= 4.0f))) return Error{"--ui-scale must be 0.5..4"};
  o.vsync = !f.noVsync;
  o.panel = !f.noPanel;
  o.stats = !f.noStats;
  std::string& shaders = o.config.shaderDirectory;
  if (f.embedded) shaders.clear();
  if (app.count("--shader-dir") && !shaders.empty() && !std::filesystem::is_directory(shaders))
    return Error{"--shader-dir " + shaders + " is not a directory"};
  if (o.model.empty()) o.model = io::defaultSceneName();
  return Status::success();
}

}  // namespace

const char* viewName(View view) { return kViewNames[int(view)]; }

std::optional<int> parseOptions(int argc, char** argv, Options& o) {
  CLI::App app{
      "fdphong-viewer: look at per-pixel Phong, Gouraud and the paper's forward-difference\n"
      "subdivision interactively. Keys: press H in the window (or see docs/viewer.md).\n"
      "Needs a display with OpenGL 4.0; without one use fdphong-render (headless)."};
  Flags flags;
  addShadingOptions(app, o, flags);
  addAutomationOptions(app, o, flags);
  if (auto code = tools::parseCommandLine(app, argc, argv)) return code;
  if (Status s = checkOptions(app, flags, o); !s) return tools::usageError(kTool, s.error());
  return std::nullopt;
}

}  // namespace fdphong::viewer
