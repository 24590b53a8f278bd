#include "options.hpp"

#include <fdphong/io.hpp>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

namespace fdphong::viewer {

const char* viewName(View view) {
  switch (view) {
    case View::Shaded: return "shaded";
    case View::Split: return "split";
    case View::Heatmap: return "heatmap";
  }
  return "?";
}

namespace {
int usage(const std::string& message) {
  std::fprintf(stderr, "fdphong-viewer: %s\nRun with --help for usage.\n", message.c_str());
  return 2;
}

bool parseFloats(std::string text, char separator, std::vector<float>& out) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) {
    std::stringstream value(item);
    float v = 0;
    if (!(value >> v) || !value.eof() || !std::isfinite(v)) return false;
    out.push_back(v);
  }
  return true;
}
}  // namespace

std::optional<int> parseOptions(int argc, char** argv, Options& o) {
  CLI::App app{"fdphong-viewer: look at per-pixel Phong, Gouraud and the paper's forward-difference\n"
               "subdivision interactively. Keys: press H in the window (or see docs/viewer.md).\n"
               "Needs a display with OpenGL 4.0; without one use fdphong-render (headless)."};
  std::string mode = "subdiv", pattern = "native", view = "shaded", size, camera;
  std::vector<std::string> modelAfter;
  bool noVsync = false, noPanel = false, noStats = false, embedded = false;
#ifdef FDPHONG_VIEWER_SHADER_DIR
  o.shaderDir = FDPHONG_VIEWER_SHADER_DIR;
#endif
  app.add_option("model", o.model, "glTF (.gltf/.glb), OBJ (.obj) or builtin:NAME; default " + io::defaultSceneName());
  app.add_option("--mode", mode, "phong | gouraud | subdiv")->capture_default_str();
  app.add_option("--level", o.level, "uniform subdivision level, 1..64")->capture_default_str();
  app.add_option("--pattern", pattern, "native | lattice")->capture_default_str();
  app.add_flag("--adaptive", o.adaptive, "adaptive per-edge levels instead of the uniform level");
  app.add_option("--view", view, "shaded | split (Phong | current) | heatmap (error against Phong)")->capture_default_str();
  app.add_flag("--wireframe", o.wireframe, "draw the generated triangles over the image");
  app.add_option("--size", size, "window size WIDTHxHEIGHT (screen coordinates; default 1280x800)");
  app.add_option("--lights", o.lights, "number of point lights, 0..16")->capture_default_str();
  app.add_option("--camera", camera, "AZIMUTH,ELEVATION,DISTANCE (degrees, degrees, world units; 0 frames the scene)");
  app.add_flag("--no-vsync", noVsync, "start with vsync off");
  app.add_flag("--no-panel", noPanel, "start with the panel hidden (Tab shows it)");
  app.add_flag("--no-stats", noStats, "start with the stats overlay hidden");
  app.add_option("--frames", o.frames, "render N frames, write --screenshot, exit 0 (automation)");
  app.add_option("--screenshot", o.screenshot, "with --frames: PNG written after the last frame");
  app.add_option("--screenshot-dir", o.screenshotDir, "where P writes viewer-NNNN.png")->capture_default_str();
  app.add_flag("--screenshot-ui", o.screenshotUi, "screenshots include the panel and overlays (default: the image only)");
  app.add_option("--model-after", modelAfter, "N FILE: at frame N load FILE as if it was dropped on the window")
      ->expected(2);
  app.add_option("--shader-dir", o.shaderDir, "directory searched before the embedded shaders (hot reload)")
      ->capture_default_str();
  app.add_flag("--embedded-shaders", embedded, "use only the shaders compiled into fdphong (no hot reload)");
  app.add_option("--ui-scale", o.uiScale, "panel scale (default: the monitor's content scale)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  Result<ShadingMode> parsedMode = parseMode(mode);
  if (!parsedMode) return usage("--" + parsedMode.error());
  o.mode = *parsedMode;
  if (o.level < 1 || o.level > 64) return usage("--level " + std::to_string(o.level) + " is out of range (1..64)");
  Result<TessellationPattern> parsedPattern = parsePattern(pattern);
  if (!parsedPattern) return usage("--" + parsedPattern.error());
  o.pattern = *parsedPattern;
  if (view == "shaded") o.view = View::Shaded;
  else if (view == "split") o.view = View::Split;
  else if (view == "heatmap") o.view = View::Heatmap;
  else return usage("--view " + view + ": expected shaded, split or heatmap");
  if (!size.empty()) {
    std::string text = size;
    for (char& c : text) c = c == 'x' ? ',' : c;
    std::vector<float> wh;
    if (!parseFloats(text, ',', wh) || wh.size() != 2 || wh[0] < 64 || wh[1] < 64 || wh[0] > 8192 || wh[1] > 8192 ||
        wh[0] != std::floor(wh[0]) || wh[1] != std::floor(wh[1]))
      return usage("--size " + size + ": expected WIDTHxHEIGHT, each 64..8192");
    o.width = int(wh[0]);
    o.height = int(wh[1]);
  }
  if (o.lights < 0 || o.lights > kMaxLights) return usage("--lights " + std::to_string(o.lights) + " is out of range (0..16)");
  if (!camera.empty()) {
    std::vector<float> c;
    if (!parseFloats(camera, ',', c) || c.size() != 3 || c[2] < 0)
      return usage("--camera " + camera + ": expected AZIMUTH,ELEVATION,DISTANCE (distance >= 0)");
    o.azimuth = c[0];
    o.elevation = c[1];
    o.distance = c[2];
  }
  if (o.frames < 0 || o.frames > 100000) return usage("--frames must be 0..100000");
  if (!o.screenshot.empty() && o.frames == 0) return usage("--screenshot needs --frames N");
  if (!modelAfter.empty()) {
    int n = 0;
    try {
      std::size_t used = 0;
      n = std::stoi(modelAfter[0], &used);
      if (used != modelAfter[0].size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      return usage("--model-after " + modelAfter[0] + ": expected a frame number, then a file");
    }
    if (n < 1) return usage("--model-after: the frame number must be >= 1");
    o.modelAfter = std::make_pair(n, modelAfter[1]);
  }
  if (!(o.uiScale == 0 || (o.uiScale >= 0.5f && o.uiScale <= 4.0f))) return usage("--ui-scale must be 0.5..4");
  o.vsync = !noVsync;
  o.panel = !noPanel;
  o.stats = !noStats;
  if (embedded) o.shaderDir.clear();
  if (!o.shaderDir.empty() && !std::filesystem::is_directory(o.shaderDir)) {
    if (app.count("--shader-dir")) return usage("--shader-dir " + o.shaderDir + " is not a directory");
    o.shaderDir.clear();  // the build tree's source dir moved: embedded shaders only
  }
  if (o.model.empty()) o.model = io::defaultSceneName();
  return std::nullopt;
}

}  // namespace fdphong::viewer
