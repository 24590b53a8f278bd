#include "runner.hpp"

#include "cpu_recursive.hpp"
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

namespace fdphong::bench {
namespace {

using Clock = std::chrono::steady_clock;
const Vec3 kBackground{0.1f, 0.1f, 0.12f};
constexpr float kAzimuth = 30, kElevation = 20;  // fdphong-render's default camera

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

// Warm-up frames, then timed frames until `frames` or the run's time budget is spent.
// Each frame: finish, clear + draw, finish: the wall time of the GPU's (llvmpipe's) work.
template <class DrawFrame>
Status timeFrames(const Context& context, OffscreenTarget& target, const RunOptions& o, DrawFrame draw, Timing& t) {
  int frames = o.frames;
  double spent = 0;
  for (int f = 0; f < o.warmup + frames; ++f) {
    context.finish();
    Clock::time_point start = Clock::now();
    target.clear(kBackground, 0.0f);
    CpuFrameTimes cpu{-1, -1};
    if (Status s = draw(t.stats, cpu); !s) return s;
    context.finish();
    double ms = msBetween(start, Clock::now());
    if (f < o.warmup) {
      t.warmupMs = std::max(t.warmupMs, ms);
      if (ms > o.maxRunSeconds * 1000) frames = 1;  // an expensive run: one timed frame is enough
      continue;
    }
    t.wall.push_back(ms);
    if (t.stats.gpuMilliseconds >= 0) t.gpu.push_back(t.stats.gpuMilliseconds);
    if (cpu.generateMs >= 0) t.generate.push_back(cpu.generateMs);
    if (cpu.submitMs >= 0) t.submit.push_back(cpu.submitMs);
    spent += ms;
    if (spent > o.maxRunSeconds * 1000) break;
  }
  return Status::success();
}

const Row* findRow(const std::vector<Row>& rows, const std::string& view, const std::string& method) {
  for (const Row& r : rows)
    if (r.view == view && r.method == method) return &r;
  return nullptr;
}

}  // namespace

Status runPlan(const Context& context, const Plan& plan, const std::vector<io::Scene>& scenes, const RunOptions& o,
               const std::function<void(const Progress&)>& onProgress,
               const std::function<void(const RunResults&)>& onView, RunResults& results) {
  Clock::time_point begin = Clock::now();
  std::map<int, tools::GpuScene> uploaded;
  Result<Renderer> renderer = Renderer::create(context, Config{});
  if (!renderer) return Error{renderer.error()};
  std::unique_ptr<CpuRecursivePeer> cpuPeer;
  std::string cpuPeerError;
  if (o.backend != HeadlessBackend::Egl) {
    cpuPeerError = "the CPU recursive peer draws through libepoxy, which needs EGL (use --backend egl)";
  } else {
    for (int level : {1, 2, 3, 4, 6, 8, 12, 16, 24, 32})
      if (std::string e = checkAgainstReference(level); !e.empty()) return Error{"CPU recursive peer: " + e};
    Result<std::unique_ptr<CpuRecursivePeer>> peer = CpuRecursivePeer::create();
    if (peer) cpuPeer = std::move(peer).value();
    else cpuPeerError = peer.error();
  }

  Progress progress;
  for (const auto& m : plan.methods) progress.total += int(m.size());
  for (std::size_t vi = 0; vi < plan.views.size(); ++vi) {
    const View& view = plan.views[vi];
    const io::Scene& scene = scenes[std::size_t(view.scene)];
    const std::string viewId = view.id(plan.scenes);
    auto found = uploaded.find(view.scene);
    if (found == uploaded.end()) {
      Result<tools::GpuScene> gpu = tools::upload(context, scene);
      if (!gpu) return Error{viewId + ": " + gpu.error()};
      found = uploaded.emplace(view.scene, std::move(gpu).value()).first;
    }
    const tools::GpuScene& gpu = found->second;
    Result<OffscreenTarget> target = OffscreenTarget::create(context, view.width, view.height);
    if (!target) return Error{viewId + ": " + target.error()};
    Camera camera = tools::orbitCamera(scene, kAzimuth, kElevation, 0, view.width, view.height);
    std::vector<Light> lights = tools::defaultLights(scene, view.lights);
    renderer->setCamera(camera);
    if (Status s = renderer->setLights(lights); !s) return Error{viewId + ": " + s.error()};
    std::string imageDir = "images/" + viewId;
    if (o.images) std::filesystem::create_directories(std::filesystem::path(o.outDir) / imageDir);

    Image reference;
    std::string referencePath;
    for (const Method& method : plan.methods[vi]) {
      progress.view = viewId;
      progress.method = method.label();
      progress.elapsedSeconds = msBetween(begin, Clock::now()) / 1000;
      if (onProgress) onProgress(progress);
      ++progress.done;

      // Caps: runs that would take minutes on llvmpipe are listed as skipped, with the reason.
      auto skip = [&](const std::string& why) { results.skipped.push_back({viewId, method.label(), why}); };
      char estimate[64];
      std::snprintf(estimate, sizeof estimate, "%.3g", method.estimatedTriangles);
      if (method.peer == Peer::CpuRecursive) {
        if (!cpuPeer) { skip(cpuPeerError); continue; }
        if (method.estimatedTriangles > o.maxCpuTriangles) { skip(std::string("estimated ") + estimate + " CPU triangles > --max-cpu-triangles"); continue; }
      } else if (method.estimatedTriangles > o.maxGpuTriangles) {
        skip(std::string("estimated ") + estimate + " generated triangles > --max-gpu-triangles");
        continue;
      }
      if (!method.singleDrawOf.empty()) {
        const Row* on = findRow(results.rows, viewId, method.singleDrawOf);
        if (!on) { skip("its batched companion \"" + method.singleDrawOf + "\" did not run"); continue; }
        double largest = double(on->stats.primitivesGenerated);  // all objects: a bound on one mesh's draw
        if (largest > o.maxSingleDraw) {
          char n[64];
          std::snprintf(n, sizeof n, "%.3g", largest);
          skip(std::string("one draw of ") + n + " triangles > --max-single-draw");
          continue;
        }
      }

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
      row.peer = method.peer == Peer::CpuRecursive ? "cpu" : "fdphong";
      row.mode = method.peer == Peer::CpuRecursive ? "cpu-recursive" : modeName(method.config.mode);
      row.pattern = method.pattern();
      row.ablation = method.ablation;
      row.level = method.level();
      row.errorTarget = method.config.adaptive ? method.config.errorTarget : 0;
      const Config& c = method.config;
      bool subdivision = c.mode == ShadingMode::Subdivision && method.peer == Peer::Library && !c.conventional;
      row.dualSpace = subdivision && c.dualSpace;
      row.cull = c.cullBackFaces;
      row.clip = subdivision && c.clip;
      row.hTest = subdivision && c.hTest;
      row.recovery = subdivision && c.recovery;
      row.batching = c.mode == ShadingMode::Subdivision && method.peer == Peer::Library && c.batchTriangleBudget == 0;
      row.baseTriangles = gpu.triangles;
      row.warmup = o.warmup;

      resetPeakMemory();
      Timing t;
      Status ran = Status::success();
      if (method.peer == Peer::Library) {
        if (Status s = renderer->setConfig(c); !s) return Error{viewId + " " + row.method + ": " + s.error()};
        ran = timeFrames(context, *target, o, [&](Stats& stats, CpuFrameTimes&) {
          return tools::drawScene(*renderer, gpu, stats, view.shininess);
        }, t);
      } else {
        ran = timeFrames(context, *target, o, [&](Stats& stats, CpuFrameTimes& cpu) {
          return cpuPeer->draw(scene, camera, lights, view.shininess, c.level, stats, cpu);
        }, t);
      }
      if (!ran) return Error{viewId + " " + row.method + ": " + ran.error()};
      Image image = target->read();
      row.peakRssMiB = peakMemoryMiB();
      row.frames = int(t.wall.size());
      row.frameMs = median(t.wall);
      row.frameMsMin = *std::min_element(t.wall.begin(), t.wall.end());
      row.frameMsMax = *std::max_element(t.wall.begin(), t.wall.end());
      row.warmupMs = t.warmupMs;
      row.gpuMs = median(t.gpu);
      row.cpuGenerateMs = median(t.generate);
      row.cpuSubmitMs = median(t.submit);
      row.stats = t.stats;
      if (reference.empty()) {  // the first method of a view is per-pixel Phong
        reference = image;
        referencePath = o.images ? imageDir + "/" + slug(row.method) + ".png" : "";
      }
      row.error = compareImages(reference, image);
      row.reference = referencePath;
      if (o.images) {
        row.image = imageDir + "/" + slug(row.method) + ".png";
        // RGBA: alpha marks coverage, so bench/report scores FLIP over covered pixels as PSNR is.
        if (Status s = writePng((std::filesystem::path(o.outDir) / row.image).string(), image, true); !s) return s;
      }
      results.rows.push_back(row);
    }
    if (onView) onView(results);
  }
  progress.view.clear();
  progress.method = "done";
  progress.elapsedSeconds = msBetween(begin, Clock::now()) / 1000;
  if (onProgress) onProgress(progress);
  return Status::success();
}

}  // namespace fdphong::bench
