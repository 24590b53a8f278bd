#include "runner.hpp"

#include "cpu_recursive.hpp"
#include "lean_peer.hpp"
#include "machine.hpp"
#include "scene_view.hpp"

#include <fdphong/image_io.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

namespace fdphong::bench {
namespace {

using Clock = std::chrono::steady_clock;
const Vec3 kBackground{0.1f, 0.1f, 0.12f};

double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return out;
}

struct Timing {
  std::vector<double> wall, gpu, generate, submit;
  double warmupMs = 0;
  Stats stats;
};

// Warm-up frames, then timed frames until `frames` or the run's time budget is spent, then one
// untimed frame for the counts. Each frame: finish, clear + draw, finish: the wall time of the
// GPU's (llvmpipe's) work. `draw(stats, cpu)` gets nullptr in the timed frames: reading the
// library's Stats waits for each draw (tools::drawScene), which a timed frame must not do.
template <class DrawFrame>
Status timeFrames(const Context& context, OffscreenTarget& target, const RunOptions& o, DrawFrame draw, Timing& t) {
  int frames = o.frames;
  double spent = 0;
  for (int f = 0; f < o.warmup + frames; ++f) {
    context.finish();
    Clock::time_point start = Clock::now();
    target.clear(kBackground, 0.0f);
    CpuFrameTimes cpu{-1, -1};
    const bool warmup = f < o.warmup;
    if (Status s = draw(warmup ? &t.stats : nullptr, cpu); !s) return s;
    context.finish();
    double ms = msBetween(start, Clock::now());
    if (warmup) {
      t.warmupMs = std::max(t.warmupMs, ms);
      if (ms > o.maxRunSeconds * 1000) frames = 1;  // an expensive run: one timed frame is enough
      continue;
    }
    t.wall.push_back(ms);
    if (cpu.generateMs >= 0) t.generate.push_back(cpu.generateMs);
    if (cpu.submitMs >= 0) t.submit.push_back(cpu.submitMs);
    spent += ms;
    if (spent > o.maxRunSeconds * 1000) break;
  }
  target.clear(kBackground, 0.0f);
  CpuFrameTimes ignored{-1, -1};
  if (Status s = draw(&t.stats, ignored); !s) return s;
  context.finish();
  if (t.stats.gpuMilliseconds >= 0) t.gpu.push_back(t.stats.gpuMilliseconds);
  return Status::success();
}

const Row* findRow(const std::vector<Row>& rows, const std::string& view, const std::string& method) {
  for (const Row& r : rows)
    if (r.view == view && r.method == method) return &r;
  return nullptr;
}

std::string estimate(double triangles) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", triangles);
  return text;
}

// The columns of a row that say what ran (the measured ones are filled after the run).
Row describeRun(const Plan& plan, const View& view, const std::string& viewId, const Method& method) {
  Row row;
  row.view = viewId;
  row.axis = view.axis;
  row.scene = plan.scenes[std::size_t(view.scene)].label;
  row.width = view.width;
  row.height = view.height;
  row.lights = view.lights;
  row.shininess = view.shininess;
  row.method = method.label();
  row.family = method.family;
  const bool leanPeer = method.peer == Peer::LeanPhong || method.peer == Peer::LeanGouraud;
  row.peer = method.peer == Peer::CpuRecursive ? "cpu" : leanPeer ? "lean" : "fdphong";
  row.mode = method.peer == Peer::CpuRecursive ? "cpu-recursive" : modeName(method.config.mode);
  row.pattern = method.pattern();
  row.ablation = method.ablation;
  row.level = method.level();
  row.errorTarget = method.targeted() ? method.config.errorTarget : 0;
  const Config& c = method.config;
  bool library = method.peer == Peer::Library;
  bool subdivision = c.mode == ShadingMode::Subdivision && library && !c.conventional;
  row.dualSpace = subdivision && c.dualSpace;
  row.cull = c.cullBackFaces;
  row.clip = subdivision && c.clip;
  row.hTest = subdivision && c.hTest;
  row.recovery = subdivision && c.recovery;
  row.batching = c.mode == ShadingMode::Subdivision && library && c.batchTriangleBudget == 0;
  row.clusters = subdivision && c.clusters;
  return row;
}

void recordTiming(const Timing& t, Row& row) {
  row.frames = int(t.wall.size());
  row.frameMs = median(t.wall);
  row.frameMsMin = *std::min_element(t.wall.begin(), t.wall.end());
  row.frameMsMax = *std::max_element(t.wall.begin(), t.wall.end());
  row.warmupMs = t.warmupMs;
  row.gpuMs = median(t.gpu);
  row.cpuGenerateMs = median(t.generate);
  row.cpuSubmitMs = median(t.submit);
  row.stats = t.stats;
}

// One sweep: the renderer, the CPU peer and the scenes on the GPU serve every view.
class Sweep {
 public:
  Sweep(const Context& context, const Plan& plan, const std::vector<io::Scene>& scenes, const RunOptions& o,
        RunResults& results)
      : context_(context), plan_(plan), scenes_(scenes), o_(o), results_(results) {}

  Status prepare();
  /// Every method of view `vi`, each after `beforeRun(viewId, method)`.
  template <class BeforeRun>
  Status runView(std::size_t vi, BeforeRun beforeRun);

 private:
  // What the methods of one view share.
  struct ViewRun {
    const View* view = nullptr;
    std::string id, imageDir;
    const io::Scene* scene = nullptr;
    const tools::GpuScene* gpu = nullptr;
    std::optional<OffscreenTarget> target;
    Camera camera;
    std::vector<Light> lights;
    Image reference;  // per-pixel Phong, the view's first method
    std::string referencePath;
    std::map<std::string, Image> library;  // the library's phong and gouraud images, for the lean peers
  };

  Status setUpView(std::size_t vi, ViewRun& v);
  std::string skipReason(const ViewRun& v, const Method& method) const;
  Status runMethod(ViewRun& v, const Method& method);
  Status time(ViewRun& v, const Method& method, Timing& t);
  Status steerToBudget(ViewRun& v, const Method& method);
  Status compareAndSave(ViewRun& v, const Method& method, const Image& image, Row& row);

  const Context& context_;
  const Plan& plan_;
  const std::vector<io::Scene>& scenes_;
  const RunOptions& o_;
  RunResults& results_;
  std::optional<Renderer> renderer_;
  std::unique_ptr<CpuRecursivePeer> cpuPeer_;
  std::string cpuPeerError_;  // why there is no CPU peer
  std::unique_ptr<LeanPeer> leanPeer_;
  std::string leanPeerError_;  // why there are no lean peers
  std::pair<double, float> budgetReached_{0, 0};  // the last budget run: its budget (ms) and the target reached
  std::map<int, tools::GpuScene> uploaded_;
};

Status Sweep::prepare() {
  Result<Renderer> renderer = Renderer::create(context_, Config{});
  if (!renderer) return Error{renderer.error()};
  renderer_.emplace(std::move(renderer).value());
  if (o_.backend != HeadlessBackend::Egl) {
    cpuPeerError_ = "the CPU recursive peer draws through libepoxy, which needs EGL (use --backend egl)";
    leanPeerError_ = "the lean peers draw through libepoxy, which needs EGL (use --backend egl)";
    return Status::success();
  }
  Result<std::unique_ptr<LeanPeer>> lean = LeanPeer::create();
  if (lean)
    leanPeer_ = std::move(lean).value();
  else
    leanPeerError_ = lean.error();
  for (int level : {1, 2, 3, 4, 6, 8, 12, 16, 24, 32})
    if (std::string e = checkAgainstReference(level); !e.empty()) return Error{"CPU recursive peer: " + e};
  Result<std::unique_ptr<CpuRecursivePeer>> peer = CpuRecursivePeer::create();
  if (peer)
    cpuPeer_ = std::move(peer).value();
  else
    cpuPeerError_ = peer.error();
  return Status::success();
}

Status Sweep::setUpView(std::size_t vi, ViewRun& v) {
  v.view = &plan_.views[vi];
  const View& view = *v.view;
  v.id = view.id(plan_.scenes);
  v.scene = &scenes_[std::size_t(view.scene)];
  auto found = uploaded_.find(view.scene);
  if (found == uploaded_.end()) {
    Result<tools::GpuScene> gpu = tools::upload(context_, *v.scene);
    if (!gpu) return Error{v.id + ": " + gpu.error()};
    found = uploaded_.emplace(view.scene, std::move(gpu).value()).first;
  }
  v.gpu = &found->second;
  Result<OffscreenTarget> target = OffscreenTarget::create(context_, view.width, view.height);
  if (!target) return Error{v.id + ": " + target.error()};
  v.target.emplace(std::move(target).value());
  v.camera = viewCamera(*v.scene, view);
  v.lights = tools::defaultLights(*v.scene, view.lights);
  renderer_->setCamera(v.camera);
  if (Status s = renderer_->setLights(v.lights); !s) return Error{v.id + ": " + s.error()};
  v.imageDir = "images/" + v.id;
  if (o_.images) std::filesystem::create_directories(std::filesystem::path(o_.outDir) / v.imageDir);
  return Status::success();
}

// Caps: runs that would take minutes on llvmpipe are listed as skipped, with the reason ("" = run).
std::string Sweep::skipReason(const ViewRun& v, const Method& method) const {
  if (method.peer == Peer::LeanPhong || method.peer == Peer::LeanGouraud) {
    if (!leanPeer_) return leanPeerError_;
  } else if (method.peer == Peer::CpuRecursive) {
    if (!cpuPeer_) return cpuPeerError_;
    if (method.estimatedTriangles > o_.maxCpuTriangles)
      return "estimated " + estimate(method.estimatedTriangles) + " CPU triangles > --max-cpu-triangles";
  } else if (method.estimatedTriangles > o_.maxGpuTriangles) {
    return "estimated " + estimate(method.estimatedTriangles) + " generated triangles > --max-gpu-triangles";
  }
  if (method.budgetFactor > 0 && !findRow(results_.rows, v.id, "gouraud"))
    return "the budget runs need the view's gouraud run (--families gouraud)";
  if (method.singleDrawOf.empty()) return {};
  const Row* on = findRow(results_.rows, v.id, method.singleDrawOf);
  if (!on) return "its batched companion \"" + method.singleDrawOf + "\" did not run";
  double largest = double(on->stats.primitivesGenerated);  // all objects: a bound on one mesh's draw
  if (largest > o_.maxSingleDraw) return "one draw of " + estimate(largest) + " triangles > --max-single-draw";
  return {};
}

Status Sweep::time(ViewRun& v, const Method& method, Timing& t) {
  const Config& c = method.config;
  const float shininess = v.view->shininess;
  if (method.peer == Peer::Library) {
    if (Status s = renderer_->setConfig(c); !s) return s;
    if (method.budgetFactor > 0)
      if (Status s = steerToBudget(v, method); !s) return s;
    return timeFrames(
        context_, *v.target, o_,
        [&](Stats* stats, CpuFrameTimes&) { return tools::drawScene(context_, *renderer_, *v.gpu, stats, shininess); },
        t);
  }
  if (method.peer == Peer::LeanPhong || method.peer == Peer::LeanGouraud) {
    const bool perPixel = method.peer == Peer::LeanPhong;
    // The peers' own counts cost one query wait per frame, after its last draw.
    return timeFrames(
        context_, *v.target, o_,
        [&](Stats* stats, CpuFrameTimes&) {
          Stats scratch;
          return leanPeer_->draw(*v.gpu, v.camera, v.lights, shininess, perPixel, stats ? *stats : scratch);
        },
        t);
  }
  return timeFrames(
      context_, *v.target, o_,
      [&](Stats* stats, CpuFrameTimes& cpu) {
        Stats scratch;
        return cpuPeer_->draw(*v.scene, v.camera, v.lights, shininess, c.level, stats ? *stats : scratch, cpu);
      },
      t);
}

// The budget family: FrameBudget steers the error target over kSteeringFrames frames towards
// budgetFactor x the view's fdphong Gouraud frame time; the renderer is left at the target it
// reached, which the run then times like any other.
Status Sweep::steerToBudget(ViewRun& v, const Method& method) {
  const Row* gouraud = findRow(results_.rows, v.id, "gouraud");
  if (!gouraud || !(gouraud->frameMs > 0)) return Error{"the budget runs need the view's gouraud run"};
  FrameBudget::Settings settings;
  settings.budgetMs = method.budgetFactor * gouraud->frameMs;
  settings.initialErrorTarget = method.config.errorTarget;
  FrameBudget budget(settings);
  // The steering frames are tools::timeFrames' own loop under the budget (no warm-up: the run's
  // timing after this has its own); it leaves the renderer at the target it reached.
  constexpr int kSteeringFrames = 30;
  Result<tools::FrameTiming> steered = tools::timeFrames(context_, *renderer_, *v.gpu, *v.target, kBackground, 0,
                                                         kSteeringFrames, v.view->shininess, &budget);
  if (!steered) return Error{steered.error()};
  budgetReached_ = {settings.budgetMs, steered->errorTarget};
  return Status::success();
}

Status Sweep::compareAndSave(ViewRun& v, const Method& method, const Image& image, Row& row) {
  if (v.reference.empty()) {  // the first method of a view is per-pixel Phong
    v.reference = image;
    v.referencePath = o_.images ? v.imageDir + "/" + slug(row.method) + ".png" : "";
  }
  // The run's own triangles lit per pixel tell its silhouette flips from its shading error (the
  // library's runs only: the peers draw other triangles).
  std::optional<Image> same;
  if (method.peer == Peer::Library) {
    Config frame = method.config;
    if (method.budgetFactor > 0) frame.errorTarget = budgetReached_.second;
    Result<std::optional<Image>> lit = tools::litPerPixelFrame(context_, *renderer_, *v.gpu, *v.target, frame,
                                                               kBackground, row.stats.primitivesGenerated,
                                                               v.view->shininess);
    if (!lit) return Error{lit.error()};
    same = std::move(*lit);
  }
  row.error = same ? compareImages(v.reference, image, *same) : compareImages(v.reference, image);
  row.flipsToldBy = same ? "triangles" : "colours";
  row.reference = v.referencePath;
  if (method.peer == Peer::Library && (row.method == "phong" || row.method == "gouraud")) v.library[row.method] = image;
  if (auto counterpart = v.library.find(method.counterpart); counterpart != v.library.end()) {
    row.counterpart = method.counterpart;
    row.counterpartError = compareImages(counterpart->second, image);
    row.counterpartMaxDifference = maxChannelDifference(counterpart->second, image);
    row.counterpartPixelsDiffering = pixelsOverTolerance(counterpart->second, image, 0);
  }
  if (!o_.images) return Status::success();
  row.image = v.imageDir + "/" + slug(row.method) + ".png";
  // RGBA: alpha marks coverage, so bench/report scores FLIP over covered pixels as PSNR is.
  return writePng((std::filesystem::path(o_.outDir) / row.image).string(), image, true);
}

Status Sweep::runMethod(ViewRun& v, const Method& method) {
  if (std::string why = skipReason(v, method); !why.empty()) {
    results_.skipped.push_back({v.id, method.label(), why});
    return Status::success();
  }
  Row row = describeRun(plan_, *v.view, v.id, method);
  row.baseTriangles = v.gpu->triangles;
  row.warmup = o_.warmup;
  resetPeakMemory();
  Timing t;
  if (Status s = time(v, method, t); !s) return Error{v.id + " " + row.method + ": " + s.error()};
  Image image = v.target->read();
  row.peakRssMiB = peakMemoryMiB();
  recordTiming(t, row);
  if (method.budgetFactor > 0) {
    row.budgetMs = budgetReached_.first;
    row.errorTarget = budgetReached_.second;
  }
  if (Status s = compareAndSave(v, method, image, row); !s) return s;
  results_.rows.push_back(row);
  return Status::success();
}

template <class BeforeRun>
Status Sweep::runView(std::size_t vi, BeforeRun beforeRun) {
  ViewRun v;
  if (Status s = setUpView(vi, v); !s) return s;
  for (const Method& method : plan_.methods[vi]) {
    beforeRun(v.id, method);
    if (Status s = runMethod(v, method); !s) return s;
  }
  return Status::success();
}

}  // namespace

Status runPlan(const Context& context, const Plan& plan, const std::vector<io::Scene>& scenes, const RunOptions& o,
               const std::function<void(const Progress&)>& onProgress,
               const std::function<void(const RunResults&)>& onView, RunResults& results) {
  Clock::time_point begin = Clock::now();
  Sweep sweep(context, plan, scenes, o, results);
  if (Status s = sweep.prepare(); !s) return s;
  Progress progress;
  for (const auto& m : plan.methods) progress.total += int(m.size());
  auto report = [&] {
    progress.elapsedSeconds = msBetween(begin, Clock::now()) / 1000;
    if (onProgress) onProgress(progress);
  };
  for (std::size_t vi = 0; vi < plan.views.size(); ++vi) {
    Status s = sweep.runView(vi, [&](const std::string& viewId, const Method& method) {
      progress.view = viewId;
      progress.method = method.label();
      report();
      ++progress.done;
    });
    if (!s) return s;
    if (onView) onView(results);
  }
  progress.view.clear();
  progress.method = "done";
  report();
  return Status::success();
}

}  // namespace fdphong::bench
