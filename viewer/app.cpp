#include "app.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <fdphong/image_io.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace fdphong::viewer {
namespace {
constexpr float kDegrees = 3.14159265358979f / 180.0f;

double seconds() { return glfwGetTime(); }

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

Vec3 rotateY(Vec3 v, float degrees) {
  float c = std::cos(degrees * kDegrees), s = std::sin(degrees * kDegrees);
  return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}
}  // namespace

App::App(GLFWwindow* window, Options options)
    : window_(window), options_(std::move(options)), config_(options_.config) {
  view_ = options_.view;
  showPanel_ = options_.panel;
  showStats_ = options_.stats;
  vsync_ = options_.vsync;
  screenshotUi_ = options_.screenshotUi;
  resetView();
  watchShaders_ = !config_.shaderDirectory.empty();
}

App::~App() {
  // fdphong objects before the Context (the window's GL context outlives the App).
  wire_.reset();
  reference_.reset();
  current_.reset();
  wireTarget_.reset();
  referenceTarget_.reset();
  currentTarget_.reset();
  compositor_.reset();
  scene_.reset();
  context_.reset();
}

void App::setError(const std::string& message) {
  loadError_ = message;
  std::fprintf(stderr, "fdphong-viewer: %s\n", message.c_str());
  std::fflush(stderr);
}

// The current, reference and wireframe renderers; shaders on disk that fail leave the viewer on the
// embedded copies (hot reload can recover).
bool App::createRenderers(std::string& error) {
  Result<Renderer> renderer = Renderer::create(*context_, config_);
  if (!renderer && !config_.shaderDirectory.empty()) {
    renderError_ = "shaders in " + config_.shaderDirectory + ": " + renderer.error() + "\n(using the embedded shaders)";
    std::fprintf(stderr, "fdphong-viewer: %s\n", renderError_.c_str());
    config_.shaderDirectory.clear();
    watchShaders_ = false;
    renderer = Renderer::create(*context_, config_);
  }
  if (!renderer) {
    error = renderer.error();
    return false;
  }
  current_.emplace(std::move(renderer).value());
  for (auto* slot : {&reference_, &wire_}) {
    Result<Renderer> r = Renderer::create(*context_, config_);
    if (!r) {
      error = r.error();
      return false;
    }
    slot->emplace(std::move(r).value());
  }
  return true;
}

bool App::init(std::string& error) {
  ContextOptions contextOptions;
  contextOptions.log = [last = std::string()](LogLevel level, std::string_view message) mutable {
    // A broken shader fails again on every draw: say it once.
    if (level < LogLevel::Warning || message == last) return;
    last = std::string(message);
    std::fprintf(stderr, "fdphong-viewer: %.*s\n", int(message.size()), message.data());
  };
  Result<Context> context = Context::create([](const char* name) { return glfwGetProcAddress(name); }, contextOptions);
  if (!context) {
    error = context.error();
    return false;
  }
  context_.emplace(std::move(context).value());
  rendererName_ = context_->info().renderer;
  glVersion_ = context_->info().version;
  compositor_.emplace();
  if (!compositor_->init(*context_, error)) return false;
  if (!createRenderers(error)) return false;
  configDirty_ = true;

  if (!loadModel(options_.model, false)) {
    std::string why = loadError_;
    if (options_.model == io::defaultSceneName() || !loadModel(io::defaultSceneName(), false)) {
      error = why;
      return false;
    }
    loadError_ = why + "\nShowing " + io::defaultSceneName() + " instead.";  // the banner names the model that failed
  }
  std::snprintf(pathBuffer_, sizeof pathBuffer_, "%s", scene_->source.c_str());
  resetLights(options_.lights);
  if (options_.budgetMs > 0) {
    budgetOn_ = true;
    budgetMs_ = options_.budgetMs;
    FrameBudget::Settings b;
    b.budgetMs = double(budgetMs_);
    b.initialErrorTarget = config_.errorTarget;
    budget_ = FrameBudget(b);
  }
  if (!config_.shaderDirectory.empty()) {
    lastShaderCheck_ = -1;
    checkShaderFiles();  // record the current stamp
  }
  glfwSwapInterval(options_.frames > 0 ? 0 : (vsync_ ? 1 : 0));
  lastFrame_ = std::chrono::steady_clock::now();
  return true;
}

namespace {
// Loader errors already name the file; say it once.
std::string cannotLoad(const std::string& source, const std::string& error) {
  return "cannot load " + (error.rfind(source, 0) == 0 ? error : source + ": " + error);
}
}  // namespace

bool App::loadModel(const std::string& source, bool resetViewAfter) {
  budget_.reset();  // another scene: another frame time
  Result<io::Scene> scene = io::loadScene(source);
  if (!scene) {
    setError(cannotLoad(source, scene.error()) + (scene_ ? "\nThe previous scene is kept." : ""));
    return false;
  }
  if (scene->objects.empty()) {
    setError("cannot load " + source + ": the scene has no triangles to draw" +
             std::string(scene_ ? "\nThe previous scene is kept." : ""));
    return false;
  }
  Result<tools::GpuScene> gpu = tools::upload(*context_, *scene);
  if (!gpu) {
    setError(cannotLoad(source, gpu.error()) + (scene_ ? "\nThe previous scene is kept." : ""));
    return false;
  }
  auto loaded = std::make_unique<LoadedScene>();
  loaded->source = source;
  loaded->scene = std::move(scene).value();
  loaded->gpu = std::move(gpu).value();
  warnings_.clear();
  for (const std::string& w : loaded->scene.warnings) {
    warnings_ += w + "\n";
    std::fprintf(stderr, "fdphong-viewer: warning: %s\n", w.c_str());
  }
  scene_ = std::move(loaded);
  loadError_.clear();
  if (!scene_->gpu.materials.empty()) {
    Material m = scene_->gpu.materials.front();
    material_.ambient = m.ambient;
    material_.diffuse = m.diffuse;
    material_.specular = m.specular;
    material_.shininess = m.shininess;
  }
  std::snprintf(pathBuffer_, sizeof pathBuffer_, "%s", source.c_str());
  std::string title = "fdphong-viewer - " + source;
  glfwSetWindowTitle(window_, title.c_str());
  if (resetViewAfter) {
    resetView();
    resetLights(int(lights_.size()));
  }
  comparisonAge_ = 1000;
  std::printf("fdphong-viewer: loaded %s (%zu objects, %zu triangles)\n", source.c_str(), scene_->scene.objects.size(),
              scene_->gpu.triangles);
  std::fflush(stdout);
  return true;
}

void App::resetView() {
  orbit_ = Orbit{};
  orbit_.azimuth = options_.azimuth;
  orbit_.elevation = options_.elevation;
  orbit_.distance = options_.distance;
}

void App::resetLights(int count) {
  std::vector<Light> defaults = tools::defaultLights(scene_->scene, count);
  lights_ = defaults;
  lightAngle_ = 0;
}

std::vector<Light> App::effectiveLights() const {
  std::vector<Light> lights = lights_;
  if (lightAngle_ == 0) return lights;
  Vec3 centre = sceneCentre(scene_->scene);
  for (Light& l : lights) {
    l.position = centre + rotateY(l.position - centre, lightAngle_);
    l.direction = rotateY(l.direction, lightAngle_);
  }
  return lights;
}

void App::setMode(ShadingMode mode) {
  config_.mode = mode;
  configDirty_ = true;
}

int App::levelLimit() const { return context_->info().maxTessGenLevel; }

void App::applyConfig() {
  configDirty_ = false;
  comparisonAge_ = 1000;
  Config c = config_;
  c.wireframe = false;
  std::string errors;
  if (Status s = current_->setConfig(c); !s) errors += s.error() + "\n";
  Config r = c;
  r.mode = ShadingMode::Phong;
  if (Status s = reference_->setConfig(r); !s) errors += "Phong reference: " + s.error() + "\n";
  Config w = c;
  w.wireframe = true;
  w.collectStats = false;
  if (Status s = wire_->setConfig(w); !s) errors += "wireframe: " + s.error() + "\n";
  renderError_ = errors;
  if (!errors.empty()) std::fprintf(stderr, "fdphong-viewer: %s", errors.c_str());
}

void App::reloadShaders() {
  std::string errors;
  for (auto* r : {&current_, &reference_, &wire_})
    if (Status s = (*r)->reloadShaders(); !s && errors.find(s.error()) == std::string::npos) errors += s.error() + "\n";
  renderError_ = errors;
  comparisonAge_ = 1000;
  if (!errors.empty())
    std::fprintf(stderr, "fdphong-viewer: shader reload: %s", errors.c_str());
  else
    std::printf("fdphong-viewer: shaders reloaded from %s\n",
                config_.shaderDirectory.empty() ? "the library" : config_.shaderDirectory.c_str());
  std::fflush(stdout);
}

void App::checkShaderFiles() {
  if (!watchShaders_ || config_.shaderDirectory.empty()) return;
  double now = seconds();
  if (lastShaderCheck_ >= 0 && now - lastShaderCheck_ < 0.5) return;
  bool first = lastShaderCheck_ < 0;
  lastShaderCheck_ = now;
  std::error_code ec;
  auto newest = std::filesystem::file_time_type::min();  // libstdc++ file_clock times before 2174 are negative
  for (auto it = std::filesystem::recursive_directory_iterator(config_.shaderDirectory, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    auto t = it->last_write_time(ec);
    if (!ec && t > newest) newest = t;
  }
  if (first) {
    shaderStamp_ = newest;
    return;
  }
  if (newest != shaderStamp_) {
    shaderStamp_ = newest;
    reloadShaders();
  }
}

// The frame budget: the current mode's draw time this frame sets the next frame's error target.
void App::steerBudget() {
  const bool steered =
      config_.mode == ShadingMode::Auto || (config_.adaptive && config_.mode == ShadingMode::Subdivision);
  if (!budgetOn_ || !steered) return;
  if (budget_.settings().budgetMs != double(budgetMs_)) budget_.setBudget(double(budgetMs_));
  const float next = budget_.update(drawMs_);
  if (next != config_.errorTarget) {
    config_.errorTarget = next;
    configDirty_ = true;
  }
}

void App::ensureTargets(int width, int height) {
  if (currentTarget_ && currentTarget_->width() == width && currentTarget_->height() == height) return;
  budget_.reset();  // a new viewport: another frame time
  currentTarget_.reset();
  referenceTarget_.reset();
  wireTarget_.reset();
  for (auto* slot : {&currentTarget_, &referenceTarget_, &wireTarget_}) {
    Result<OffscreenTarget> t = OffscreenTarget::create(*context_, width, height);
    if (!t) {
      renderError_ = "offscreen target " + std::to_string(width) + "x" + std::to_string(height) + ": " + t.error();
      return;
    }
    slot->emplace(std::move(t).value());
  }
  comparisonAge_ = 1000;
}

// One frame of the renderer (its statistics, auto mode's error shared by the objects). With `total`,
// its frame statistics: the latest frame whose results are all in (the one before, normally).
// Nothing waits for a draw.
Status App::drawObjects(Renderer& renderer, Stats* total) {
  // The statistics first, after the last frame's swap and before this frame's draws (asked later,
  // the question would flush llvmpipe's scene mid-frame).
  if (total) *total = renderer.frameStats().total;
  renderer.beginFrame();
  const tools::GpuScene& g = scene_->gpu;
  for (std::size_t i = 0; i < g.meshes.size(); ++i) {
    Material m = g.materials[i];
    if (overrideShininess_) m.shininess = material_.shininess;
    if (overrideColours_) {
      m.ambient = material_.ambient;
      m.diffuse = material_.diffuse;
      m.specular = material_.specular;
    }
    if (Status s = renderer.setMaterial(m); !s) return s;
    if (Status s = renderer.draw(g.meshes[i], g.transforms[i]); !s) return s;
  }
  return Status::success();
}

void App::animate(double dt) {
  if (animateLights_) lightAngle_ = std::fmod(lightAngle_ + float(dt) * lightSpeed_, 360.0f);
}

void App::renderFrame(int width, int height) {
  ensureTargets(width, height);
  if (configDirty_) applyConfig();
  if (!currentTarget_ || !referenceTarget_ || !wireTarget_) {
    compositor_->bindWindow(width, height, background_);
    return;
  }
  Camera camera = orbit_.camera(scene_->scene, width, height);
  std::vector<Light> lights = effectiveLights();
  std::string drawErrors;
  for (auto* r : {&current_, &reference_, &wire_}) {
    (*r)->setCamera(camera);
    if (Status s = (*r)->setLights(lights); !s) drawErrors = s.error();
  }
  auto start = std::chrono::steady_clock::now();
  currentTarget_->clear(background_, 0.0f);
  if (Status s = drawObjects(*current_, &stats_); !s) drawErrors = s.error();
  // The frame budget steers on the time the shaded frame takes to finish; without it the draw
  // time is the CPU's submission alone (no wait).
  if (budgetOn_) context_->finish();
  drawMs_ = msSince(start);
  gpuMs_ = stats_.gpuMilliseconds;
  steerBudget();
  bool needReference = view_ != View::Shaded;
  if (needReference) {
    referenceTarget_->clear(background_, 0.0f);
    if (Status s = drawObjects(*reference_, nullptr); !s) drawErrors = "Phong reference: " + s.error();
    if (++comparisonAge_ >= 10) {
      comparison_ = compareImages(referenceTarget_->read(), currentTarget_->read());
      comparisonAge_ = 0;
    }
  }
  bool wire = config_.wireframe;
  if (wire) {
    compositor_->prepareWirePass(currentTarget_->framebuffer(), wireTarget_->framebuffer(), width, height);
    compositor_->lineOffset(true);
    if (Status s = drawObjects(*wire_, nullptr); !s) drawErrors = "wireframe: " + s.error();
    compositor_->lineOffset(false);
  }
  drawError_ = drawErrors;
  compositor_->bindWindow(width, height, background_);
  CompositeParams p;
  p.width = width;
  p.height = height;
  p.current = currentTarget_->colourTexture();
  p.reference = needReference ? referenceTarget_->colourTexture() : 0;
  p.wire = wire ? wireTarget_->colourTexture() : 0;
  p.view = view_ == View::Shaded ? 0 : view_ == View::Split ? 1 : 2;
  p.splitX = std::round(split_ * float(width));
  p.heatFullScale = heatScale_;
  p.wireColour = wireColour_;
  p.wireOpacity = wireOpacity_;
  p.background = background_;
  compositor_->composite(p);
}

int App::run() {
  int exitCode = 0;
  while (!glfwWindowShouldClose(window_)) {
    auto frameStart = std::chrono::steady_clock::now();
    ++frame_;
    glfwPollEvents();
    if (options_.modelAfter && frame_ == options_.modelAfter->first) loadModel(options_.modelAfter->second, true);
    if (!pendingLoad_.empty()) {
      std::string path = pendingLoad_;
      pendingLoad_.clear();
      loadModel(path, true);
    }
    checkShaderFiles();
    double dt = std::chrono::duration<double>(frameStart - lastFrame_).count();
    lastFrame_ = frameStart;
    animate(dt);

    int fbW = 0, fbH = 0;
    glfwGetFramebufferSize(window_, &fbW, &fbH);
    if (fbW <= 0 || fbH <= 0) {  // minimised
      glfwWaitEventsTimeout(0.1);
      continue;
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    handleMouse();
    drawUi(fbW, fbH);  // widgets change the state drawn below
    renderFrame(fbW, fbH);

    bool last = options_.frames > 0 && frame_ >= options_.frames;
    std::string shotPath;
    if (last && !options_.screenshot.empty())
      shotPath = options_.screenshot;
    else if (screenshotRequested_)
      shotPath = nextScreenshotPath();
    screenshotRequested_ = false;
    std::string shotError;
    if (!shotPath.empty() && !screenshotUi_) shotError = takeScreenshot(shotPath, fbW, fbH);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!shotPath.empty() && screenshotUi_) shotError = takeScreenshot(shotPath, fbW, fbH);
    if (!shotError.empty()) {
      setError("screenshot: " + shotError);
      if (last) exitCode = 1;
    }
    glfwSwapBuffers(window_);
    cpuFrameMs_ = msSince(frameStart);
    frameHistory_.push_back(float(cpuFrameMs_));
    if (frameHistory_.size() > 120) frameHistory_.pop_front();
    if (last) break;
  }
  return exitCode;
}

}  // namespace fdphong::viewer
