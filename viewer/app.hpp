// fdphong-viewer's state and frame: the scene, three renderers (current mode, per-pixel Phong
// reference, wireframe pass), their offscreen targets, the compositor and the ImGui panel.
#pragma once

#include "compositor.hpp"
#include "options.hpp"
#include "orbit.hpp"
#include "scene_view.hpp"

#include <fdphong/fdphong.hpp>
#include <fdphong/io.hpp>
#include <fdphong/metrics.hpp>

#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace fdphong::viewer {

class App {
 public:
  App(GLFWwindow* window, Options options);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  /// After the window and the ImGui backends exist. Returns false with `error` when fdphong cannot
  /// work in this context (no GL 4.0, shaders rejected).
  bool init(std::string& error);
  /// Runs until the window closes (or --frames are done). The exit code.
  int run();

  // Input (from the GLFW callbacks).
  void onKey(int key, int mods);
  void onScroll(double dy);
  void onDrop(const std::string& path);

 private:
  struct LoadedScene {
    std::string source;
    io::Scene scene;
    tools::GpuScene gpu;
  };

  bool createRenderers(std::string& error);
  bool loadModel(const std::string& source, bool resetView);
  void applyConfig();
  void ensureTargets(int width, int height);
  void handleMouse();
  void animate(double dt);
  void renderFrame(int fbWidth, int fbHeight);
  void steerBudget();
  Status drawObjects(Renderer& renderer, Stats* total);
  void drawUi(int fbWidth, int fbHeight);
  void drawPanel();
  void drawShadingSection();
  void drawSubdivisionControls();
  void drawViewSection();
  void drawLightsSection();
  void drawMaterialSection();
  void drawSceneSection();
  void drawDisplaySection();
  void drawStats();
  void drawHelp();
  void drawBanner();
  void drawLegend(int fbWidth, int fbHeight);
  void drawSplitLabels(int fbWidth, int fbHeight);
  std::string takeScreenshot(const std::string& path, int fbWidth, int fbHeight);
  std::string nextScreenshotPath();
  void resetView();
  void resetLights(int count);
  std::vector<Light> effectiveLights() const;
  void setMode(ShadingMode mode);
  /// The highest level Config::validate accepts in this context (GL_MAX_TESS_GEN_LEVEL).
  int levelLimit() const;
  void reloadShaders();
  void checkShaderFiles();
  void setError(const std::string& message);

  GLFWwindow* window_;
  Options options_;
  std::optional<Context> context_;
  std::optional<Renderer> current_, reference_, wire_;
  std::optional<OffscreenTarget> currentTarget_, referenceTarget_, wireTarget_;
  std::optional<Compositor> compositor_;  ///< after the Context, destroyed before it
  std::unique_ptr<LoadedScene> scene_;

  Config config_;
  bool configDirty_ = true;
  View view_ = View::Shaded;
  float split_ = 0.5f;  ///< divider position, fraction of the width
  float heatScale_ = 16.0f;  ///< 1/255 units at the top of the ramp
  Vec3 wireColour_{0.2f, 0.9f, 1.0f};
  float wireOpacity_ = 0.7f;
  Vec3 background_{0.1f, 0.1f, 0.12f};

  std::vector<Light> lights_;
  bool animateLights_ = false;
  float lightAngle_ = 0;  ///< degrees around the vertical axis through the scene centre
  float lightSpeed_ = 30;  ///< degrees per second
  bool overrideShininess_ = false, overrideColours_ = false;
  Material material_;

  Orbit orbit_;
  bool dragging_ = false;
  double lastX_ = 0, lastY_ = 0;
  int dragButton_ = -1;

  bool showPanel_ = true, showHelp_ = false, showStats_ = true;
  bool vsync_ = true;
  bool screenshotUi_ = false;
  bool screenshotRequested_ = false;
  int screenshotCounter_ = 0;
  std::string lastScreenshot_;
  std::string pendingLoad_;
  char pathBuffer_[1024] = {};
  std::string loadError_;  ///< shown in the banner until dismissed or a load succeeds
  std::string renderError_;  ///< configuration / shader errors (hot reload), until the next apply or reload
  std::string drawError_;  ///< the last frame's draw error, if any
  std::string warnings_;

  // Hot reload.
  bool watchShaders_ = true;
  std::filesystem::file_time_type shaderStamp_{};
  double lastShaderCheck_ = 0;

  // Frame budget: steers config_.errorTarget (adaptive subdivision) from the current mode's
  // draw time; reset when the model or the viewport changes.
  bool budgetOn_ = false;
  float budgetMs_ = 16.6f;
  FrameBudget budget_;

  // Statistics.
  Stats stats_;
  double cpuFrameMs_ = 0, drawMs_ = 0, gpuMs_ = -1;
  std::deque<float> frameHistory_;
  std::optional<ImageComparison> comparison_;
  int comparisonAge_ = 1000;
  std::string rendererName_, glVersion_;
  long frame_ = 0;
  std::chrono::steady_clock::time_point lastFrame_;
};

}  // namespace fdphong::viewer
