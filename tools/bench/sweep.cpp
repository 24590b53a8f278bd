#include "sweep.hpp"

#include "scene_view.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <filesystem>
#include <cstdio>

namespace fdphong::bench {
namespace {

const std::vector<int> kLevels = {1, 2, 3, 4, 6, 8, 12, 16, 24, 32};
const std::vector<float> kErrorTargets = {0.5f, 1, 2, 4, 8, 16};
constexpr double kMaxSingleDraw = 2e6;  // generated triangles one draw may take in an ablation

bool wanted(const std::vector<std::string>& filter, const std::string& name) {
  return filter.empty() || std::find(filter.begin(), filter.end(), name) != filter.end();
}

Method libraryMethod(const std::string& family, ShadingMode mode) {
  Method m;
  m.family = family;
  m.config.mode = mode;
  return m;
}

Method uniform(int level, TessellationPattern pattern, std::size_t patches) {
  Method m = libraryMethod("uniform", ShadingMode::Subdivision);
  m.config.level = level;
  m.config.pattern = pattern;
  m.estimatedTriangles =
      double(patches) * (pattern == TessellationPattern::Lattice ? latticeTriangles(level) : nativeTriangles(level));
  return m;
}

Method adaptive(float target) {
  Method m = libraryMethod("adaptive", ShadingMode::Subdivision);
  m.config.adaptive = true;
  m.config.errorTarget = target;
  return m;
}

Method budgeted(double factor) {
  Method m = adaptive(2);
  m.family = "budget";
  m.budgetFactor = factor;
  return m;
}

Method conventional(int level, std::size_t patches) {
  Method m = uniform(level, TessellationPattern::Native, patches);
  m.family = "conventional";
  m.config.conventional = true;
  return m;
}

Method cpuRecursive(int level, std::size_t patches) {
  Method m;
  m.peer = Peer::CpuRecursive;
  m.family = "cpu-recursive";
  m.config.mode = ShadingMode::Subdivision;
  m.config.level = level;
  m.estimatedTriangles = double(patches) * level * level;
  return m;
}

// Each scheme of the paper switched off alone, around `on` (uniform or adaptive, all schemes on).
std::vector<Method> ablations(const Method& on) {
  std::vector<Method> out;
  for (const char* scheme : {"dual_space", "culling", "htest", "recovery", "batching", "specialisation", "clusters"}) {
    Method m = on;
    m.family = "ablation";
    m.ablation = scheme;
    std::string s = scheme;
    if (s == "dual_space") m.config.dualSpace = false;
    if (s == "culling") m.config.cullBackFaces = m.config.clip = false;
    if (s == "htest") m.config.hTest = false;
    if (s == "recovery") m.config.recovery = false;
    if (s == "specialisation") m.config.specialise = false;  // the general program: lights decided per vertex
    if (s == "clusters") m.config.clusters = false;  // every triangle to the patch path
    if (s == "batching") {
      m.config.batchTriangleBudget = INT_MAX;  // one draw call per mesh
      m.singleDrawOf = on.label();
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace

double nativeTriangles(int level) {
  double l2 = double(level) * level;
  return level % 2 == 0 ? 1.5 * l2 : (3 * l2 - 1) / 2;
}
double latticeTriangles(int level) { return 2.0 * level * level; }

int Method::level() const {
  if (peer == Peer::CpuRecursive) return config.level;
  if (config.mode != ShadingMode::Subdivision) return 0;
  return config.adaptive ? -1 : config.level;
}

std::string Method::pattern() const {
  if (peer == Peer::CpuRecursive) return "recursive";
  if (config.mode != ShadingMode::Subdivision) return "none";
  return patternName(config.pattern);
}

std::string Method::label() const {
  if (family == "phong" || family == "gouraud" || family == "phong-lean" || family == "gouraud-lean" ||
      family == "mixed" || family == "quadratic")
    return family;
  if (family == "budget") {
    char b[48];
    std::snprintf(b, sizeof b, "budget %gx gouraud", budgetFactor);
    return b;
  }
  char target[32];
  std::snprintf(target, sizeof target, "%g", double(config.errorTarget));
  std::string where = targeted() ? std::string("e") + target : "L" + std::to_string(config.level);
  if (family == "uniform") return "uniform " + pattern() + " " + where;
  if (family == "ablation" && config.mode != ShadingMode::Subdivision)
    return "ablation " + ablation + " " + modeName(config.mode);
  if (family == "ablation" && config.adaptive) return "ablation " + ablation + " adaptive " + where;
  if (family == "ablation") return "ablation " + ablation + " " + where;
  return family + " " + where;  // adaptive eT, auto eT, conventional LN, cpu-recursive LN
}

std::string View::id(const std::vector<SceneSpec>& scenes) const {
  char s[32];
  std::snprintf(s, sizeof s, "%g", double(shininess));
  if (shininess <= 0) std::snprintf(s, sizeof s, "mat");
  return scenes[std::size_t(scene)].label + "-" + std::to_string(width) + "x" + std::to_string(height) + "-l" +
         std::to_string(lights) + "-s" + s;
}

std::vector<SceneSpec> corpusGenerators() {
  return {{"blob-1", "builtin:blob:1"},
          {"blob-2", "builtin:blob:2"},
          {"blob-3", "builtin:blob:3"},
          {"dense-blob-1", "builtin:dense-blob:1"},
          {"jittered-torus-1", "builtin:jittered-torus:1"},
          {"jittered-torus-2", "builtin:jittered-torus:2"},
          {"slivers-1", "builtin:slivers:1"},
          {"slivers-2", "builtin:slivers:2"},
          {"terrain-1", "builtin:terrain:1"}};
}

std::vector<SceneSpec> corpusModels(const std::string& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (it->is_regular_file(ec) && (ext == ".obj" || ext == ".gltf" || ext == ".glb")) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  std::vector<SceneSpec> out;
  for (const auto& f : files) {
    std::string label = f.stem().string();
    for (const SceneSpec& o : out)
      if (o.label == label) label = f.parent_path().filename().string() + "-" + label;
    out.push_back({label, f.string()});
  }
  return out;
}

std::vector<int> corpusLevels() { return {2, 3, 4, 5, 6, 8, 10, 12, 16}; }
std::vector<float> corpusTargets() { return {0.5f, 1, 2, 4, 8, 16}; }

std::vector<SceneSpec> planScenes(const PlanOptions& options) {
  if (options.quick) return {{"sphere", "builtin:sphere"}};
  if (options.corpus) {
    std::vector<SceneSpec> all = corpusGenerators(), out;
    for (SceneSpec& m : corpusModels(options.corpusModelDir)) all.push_back(m);
    for (auto& s : all)
      if (wanted(options.scenes, s.label)) out.push_back(s);
    return out;
  }
  std::vector<SceneSpec> all = {{"sphere", "builtin:sphere"},
                                {"spheres", "builtin:spheres"},
                                {"torus", "builtin:torus"},
                                {"engine", options.enginePath},
                                {"dense", "builtin:dense"}};
  std::vector<SceneSpec> out;
  for (auto& s : all)
    if (wanted(options.scenes, s.label)) out.push_back(s);
  return out;
}

namespace {

Method lean(Peer peer, const std::string& family, ShadingMode mode, const std::string& counterpart) {
  Method m = libraryMethod(family, mode);
  m.peer = peer;
  m.counterpart = counterpart;
  return m;
}

// Every view starts with these: per-pixel Phong (the reference), Gouraud, the lean peers of both,
// and the paper's rivals that need no level: mixed shading and quadratic interpolation.
std::vector<Method> phongAndGouraud() {
  return {libraryMethod("phong", ShadingMode::Phong),
          libraryMethod("gouraud", ShadingMode::Gouraud),
          lean(Peer::LeanPhong, "phong-lean", ShadingMode::Phong, "phong"),
          lean(Peer::LeanGouraud, "gouraud-lean", ShadingMode::Gouraud, "gouraud"),
          libraryMethod("mixed", ShadingMode::Mixed),
          libraryMethod("quadratic", ShadingMode::Quadratic)};
}

// Phong and Gouraud with the general program (Config::specialise off): what specialisation saves
// per pixel and per base vertex (the subdivision ablations above show it per generated vertex).
std::vector<Method> generalPrograms() {
  std::vector<Method> out;
  for (Method m : {libraryMethod("phong", ShadingMode::Phong), libraryMethod("gouraud", ShadingMode::Gouraud)}) {
    m.family = "ablation";
    m.ablation = "specialisation";
    m.config.specialise = false;
    out.push_back(m);
  }
  return out;
}

// --families: the reference (per-pixel Phong, first) stays, every row is compared with it.
void keepFamilies(const std::vector<std::string>& families, std::vector<Method>& methods) {
  methods.erase(std::remove_if(methods.begin(), methods.end(),
                               [&](const Method& m) { return m.family != "phong" && !wanted(families, m.family); }),
                methods.end());
}

// A small sweep for ./scripts/test: every family once, small frame.
void addQuickViews(Plan& plan, std::size_t patches) {
  View base{"base", 0, 640, 360, 8, 64};
  std::vector<Method> m = phongAndGouraud();
  for (int l : {1, 2, 4, 8}) m.push_back(uniform(l, TessellationPattern::Native, patches));
  m.push_back(uniform(4, TessellationPattern::Lattice, patches));
  for (float t : {1.0f, 4.0f}) m.push_back(adaptive(t));
  m.push_back(conventional(4, patches));
  for (Method& a : ablations(uniform(4, TessellationPattern::Native, patches))) m.push_back(a);
  for (int l : {2, 4}) m.push_back(cpuRecursive(l, patches));
  plan.views.push_back(base);
  plan.methods.push_back(m);
  View oneLight{"lights", 0, 640, 360, 1, 64};
  plan.views.push_back(oneLight);
  std::vector<Method> few = phongAndGouraud();
  few.push_back(uniform(4, TessellationPattern::Native, patches));
  few.push_back(adaptive(2));
  plan.methods.push_back(few);
}

// The base view of a scene: every family.
std::vector<Method> sceneMethods(std::size_t patches) {
  std::vector<Method> m = phongAndGouraud();
  for (int l : kLevels) m.push_back(uniform(l, TessellationPattern::Native, patches));
  for (int l : kLevels) m.push_back(uniform(l, TessellationPattern::Lattice, patches));
  for (float t : kErrorTargets) m.push_back(adaptive(t));
  for (int l : kLevels) m.push_back(conventional(l, patches));
  // Ablation around uniform level 8 (or the largest level whose single draw stays under the
  // cap on the dense scenes) and around adaptive at the default target.
  int ablationLevel = 8;
  while (ablationLevel > 1 && double(patches) * nativeTriangles(ablationLevel) > kMaxSingleDraw) ablationLevel /= 2;
  for (Method& a : ablations(uniform(ablationLevel, TessellationPattern::Native, patches))) m.push_back(a);
  for (Method& a : ablations(adaptive(2))) m.push_back(a);
  for (Method& a : generalPrograms()) m.push_back(a);
  for (int l : kLevels) m.push_back(cpuRecursive(l, patches));
  // Quality reached against a frame-time budget (after gouraud, whose time sets the budgets).
  for (double f : {1.5, 2.0, 3.0, 5.0}) m.push_back(budgeted(f));
  return m;
}

// One axis at a time around the base, on `scene`.
std::vector<View> axisViews(const PlanOptions& options, int scene) {
  std::vector<View> views;
  if (wanted(options.axes, "size"))
    for (auto [w, h] : {std::pair{1280, 720}, std::pair{3840, 2160}}) views.push_back({"size", scene, w, h, 8, 64});
  if (wanted(options.axes, "lights"))
    for (int n : {1, 4, 16}) views.push_back({"lights", scene, 1920, 1080, n, 64});
  if (wanted(options.axes, "shininess"))
    for (float sh : {16.0f, 256.0f}) views.push_back({"shininess", scene, 1920, 1080, 8, sh});
  return views;
}

std::vector<Method> axisMethods(std::size_t patches) {
  std::vector<Method> m = phongAndGouraud();
  for (int l : kLevels) m.push_back(uniform(l, TessellationPattern::Native, patches));
  for (float t : kErrorTargets) m.push_back(adaptive(t));
  for (int l : {2, 4, 8, 16}) m.push_back(conventional(l, patches));
  for (int l : {2, 4, 8}) m.push_back(cpuRecursive(l, patches));
  return m;
}

}  // namespace

Plan makePlan(const PlanOptions& options, const std::vector<std::size_t>& baseTriangles) {
  Plan plan;
  plan.scenes = planScenes(options);
  auto patches = [&](int scene) { return baseTriangles[std::size_t(scene)]; };
  if (options.quick) {
    addQuickViews(plan, patches(0));
    for (auto& m : plan.methods) keepFamilies(options.families, m);
    return plan;
  }
  if (options.corpus) {
    for (int s = 0; s < int(plan.scenes.size()); ++s) {
      plan.views.push_back({"corpus", s, 1920, 1080, 8, 0});
      std::vector<Method> m = {
          libraryMethod("phong", ShadingMode::Phong), libraryMethod("gouraud", ShadingMode::Gouraud),
          libraryMethod("mixed", ShadingMode::Mixed), libraryMethod("quadratic", ShadingMode::Quadratic),
          libraryMethod("auto", ShadingMode::Auto)};
      for (int l : corpusLevels()) m.push_back(uniform(l, TessellationPattern::Native, patches(s)));
      for (float t : corpusTargets()) m.push_back(adaptive(t));
      plan.methods.push_back(m);
    }
    for (auto& m : plan.methods) keepFamilies(options.families, m);
    return plan;
  }
  for (int s = 0; s < int(plan.scenes.size()); ++s) {
    if (!wanted(options.axes, "scene")) break;
    plan.views.push_back({"scene", s, 1920, 1080, 8, 64});
    plan.methods.push_back(sceneMethods(patches(s)));
  }
  // The axes run on the multi-object scene unless --axis-scenes names others.
  std::vector<int> axisScenes;
  for (int s = 0; s < int(plan.scenes.size()); ++s) {
    const std::string& label = plan.scenes[std::size_t(s)].label;
    if (options.axisScenes.empty() ? label == "spheres" : wanted(options.axisScenes, label)) axisScenes.push_back(s);
  }
  if (axisScenes.empty() && options.axisScenes.empty() && !plan.scenes.empty()) axisScenes.push_back(0);
  for (int axisScene : axisScenes)
    for (const View& v : axisViews(options, axisScene)) {
      plan.views.push_back(v);
      plan.methods.push_back(axisMethods(patches(v.scene)));
    }
  for (auto& m : plan.methods) keepFamilies(options.families, m);
  return plan;
}

Camera viewCamera(const io::Scene& scene, const View& view) {
  constexpr float kAzimuth = 30, kElevation = 20;  // fdphong-render's default camera
  return tools::orbitCamera(scene, kAzimuth, kElevation, 0, view.width, view.height);
}

}  // namespace fdphong::bench
