// Command line of fdphong-viewer: what to open and, for tests and scripted screenshots, what to
// render and when to stop.
#pragma once

#include <fdphong/renderer.hpp>

#include <optional>
#include <string>
#include <utility>

namespace fdphong::viewer {

enum class View { Shaded, Split, Heatmap };
const char* viewName(View view);  ///< "shaded", "split", "heatmap"

struct Options {
  std::string model;  ///< file or builtin:NAME; empty = io::defaultSceneName()
  /// --mode, --level (8 here, finer than Config's default), --pattern, --adaptive, --wireframe and
  /// --shader-dir (empty: the shaders embedded in the library, no hot reload).
  Config config = [] {
    Config c;
    c.level = 8;
    return c;
  }();
  View view = View::Shaded;
  int width = 1280, height = 800;  ///< window size in screen coordinates
  int lights = 3;
  float budgetMs = 0;  ///< --budget-ms: start with the frame budget on (adaptive); 0 = off
  float azimuth = 30, elevation = 20, distance = 0;  ///< fdphong-render's default camera
  bool vsync = true;
  bool panel = true;
  bool stats = true;  ///< the stats overlay

  // Automation.
  int frames = 0;  ///< > 0: render this many frames, then exit 0
  std::string screenshot;  ///< written after the last frame (with --frames)
  std::string screenshotDir = ".";  ///< where P writes viewer-NNNN.png
  bool screenshotUi = false;  ///< screenshots include the panel and overlays
  std::optional<std::pair<int, std::string>> modelAfter;  ///< at frame N, load FILE as if dropped

  float uiScale = 0;  ///< 0 = from the monitor's content scale
};

/// Parses argv. Returns the exit code to end with (0 for --help, 2 for usage errors, messages
/// already printed) or nullopt to go on.
std::optional<int> parseOptions(int argc, char** argv, Options& options);

}  // namespace fdphong::viewer
