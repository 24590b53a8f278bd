// fdphong-bench: run time against error for every shading mode and peer (issue 9). Sweeps one
// axis at a time around 1920x1080, 8 lights, shininess 64; writes bench.csv, bench.json and the
// PNG of every run to --out; bench/report turns them into FLIP scores, plots and tables.
// Exit codes: 0 ok, 1 run error, 2 usage.
#include "report_files.hpp"
#include "runner.hpp"
#include "sweep.hpp"

#include <fdphong/headless.hpp>
#include <fdphong/io.hpp>

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

using namespace fdphong;
using namespace fdphong::bench;

namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string utcNow() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::string duration(double seconds) {
  int s = int(seconds + 0.5);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%dm%02ds", s / 60, s % 60);
  return buffer;
}

// A progress bar on stderr: redrawn in place on a terminal, a line every few runs otherwise (logs).
class ProgressBar {
 public:
  ProgressBar() : tty_(isatty(STDERR_FILENO) != 0) {}
  void show(const Progress& p) {
    if (p.total <= 0) return;
    double fraction = double(p.done) / p.total;
    std::string eta = p.done > 0 ? duration(p.elapsedSeconds / p.done * (p.total - p.done)) : "?";
    std::string label = p.view.empty() ? p.method : p.view + " " + p.method;
    if (tty_) {
      const int width = 30;
      int filled = int(fraction * width);
      std::fprintf(stderr, "\r\033[K[%s%s] %3d%% %d/%d %s  elapsed %s eta %s", std::string(std::size_t(filled), '#').c_str(),
                   std::string(std::size_t(width - filled), '.').c_str(), int(fraction * 100), p.done, p.total,
                   label.c_str(), duration(p.elapsedSeconds).c_str(), eta.c_str());
      if (p.done == p.total) std::fprintf(stderr, "\n");
    } else if (p.done % 10 == 0 || p.done == p.total) {
      std::fprintf(stderr, "fdphong-bench: %d/%d (%d%%) %s, elapsed %s, eta %s\n", p.done, p.total, int(fraction * 100),
                   label.c_str(), duration(p.elapsedSeconds).c_str(), eta.c_str());
    }
    std::fflush(stderr);
  }

 private:
  bool tty_;
};

int fail(const std::string& message) {
  std::fprintf(stderr, "\nfdphong-bench: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fdphong-bench: run time against error of per-pixel Phong, Gouraud, forward-difference subdivision\n"
               "(uniform, adaptive, each paper scheme switched off), the conventional TES and the CPU recursive\n"
               "subdivision of the paper. Writes OUT/bench.csv, OUT/bench.json and OUT/images/; see docs/benchmarks.md."};
  std::string out = "out/bench", backendName, scenes, axes;
  PlanOptions plan;
  RunOptions run;
  bool list = false, noImages = false;
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_flag("--quick", plan.quick, "a small sweep (one scene, 640x360, every family once): for ./scripts/test");
  app.add_option("--backend", backendName, "egl | osmesa (default: $FDPHONG_BACKEND or egl; the CPU peer needs egl)");
  app.add_option("--scenes", scenes, "only these scenes: sphere,spheres,engine,dense");
  app.add_option("--axes", axes, "only these axes: scene,size,lights,shininess");
  app.add_option("--engine", plan.enginePath, "the glTF of the 'engine' scene")->capture_default_str();
  app.add_option("--warmup", run.warmup, "untimed frames before timing")->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--frames", run.frames, "timed frames per run at most (frame_ms is their median)")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--max-run-seconds", run.maxRunSeconds, "stop timing a run after this much frame time")
      ->capture_default_str()->check(CLI::Range(0.0, 3600.0));
  app.add_option("--max-gpu-triangles", run.maxGpuTriangles, "skip GPU runs estimated to generate more triangles")
      ->capture_default_str();
  app.add_option("--max-cpu-triangles", run.maxCpuTriangles, "skip CPU recursive runs estimated to generate more")
      ->capture_default_str();
  app.add_option("--max-single-draw", run.maxSingleDraw, "skip 'batching off' where one draw would take more triangles")
      ->capture_default_str();
  app.add_flag("--no-images", noImages, "do not write PNGs (bench/report then has no FLIP)");
  app.add_flag("--list", list, "print the planned runs and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  plan.scenes = splitList(scenes);
  plan.axes = splitList(axes);
  if (plan.quick && (app.count("--frames") == 0)) run.frames = 3;
  if (plan.quick && (app.count("--max-run-seconds") == 0)) run.maxRunSeconds = 0.5;
  run.images = !noImages;
  run.outDir = out;

  Result<HeadlessBackend> backend = backendName.empty() ? defaultBackend() : parseBackend(backendName);
  if (!backend) {
    std::fprintf(stderr, "fdphong-bench: %s\n", backend.error().c_str());
    return 2;
  }
  run.backend = *backend;

  std::vector<SceneSpec> specs = planScenes(plan);
  if (specs.empty()) {
    std::fprintf(stderr, "fdphong-bench: --scenes %s matches no scene\n", scenes.c_str());
    return 2;
  }
  std::vector<io::Scene> loaded;
  std::vector<std::size_t> triangles;
  for (const SceneSpec& s : specs) {
    Result<io::Scene> scene = io::loadScene(s.source);
    if (!scene) return fail(s.label + ": " + scene.error());
    triangles.push_back(scene->triangleCount());
    loaded.push_back(std::move(scene).value());
  }
  Plan p = makePlan(plan, triangles);
  if (list) {
    for (std::size_t v = 0; v < p.views.size(); ++v)
      for (const Method& m : p.methods[v])
        std::printf("%s\t%s\t%.3g\n", p.views[v].id(p.scenes).c_str(), m.label().c_str(), m.estimatedTriangles);
    return 0;
  }

  Result<HeadlessContext> headless = HeadlessContext::create(*backend);
  if (!headless) return fail(headless.error());
  ContextOptions options;
  options.log = [](LogLevel severity, std::string_view message) {
    if (severity >= LogLevel::Warning) std::fprintf(stderr, "\nfdphong-bench: %.*s\n", int(message.size()), message.data());
  };
  Result<Context> context = Context::create(headless->getProcAddress(), options);
  if (!context) return fail(context.error());

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return fail(out + ": " + ec.message());
  RunMeta meta;
  meta.renderer = context->info().renderer;
  meta.vendor = context->info().vendor;
  meta.glVersion = context->info().version;
  meta.backend = backendName.empty() ? fdphong::backendName(*backend) : backendName;
  meta.machine = describeMachine();
  for (int i = 0; i < argc; ++i) meta.command += (i ? " " : "") + std::string(argv[i]);
  meta.startedUtc = utcNow();
  meta.quick = plan.quick;
  meta.options = run;
  std::fprintf(stderr, "fdphong-bench: %s (%s), %s, %d cores, commit %.12s%s -> %s\n", meta.renderer.c_str(),
               meta.backend.c_str(), meta.machine.cpuModel.c_str(), meta.machine.usableCores,
               meta.machine.runCommit.c_str(), meta.machine.dirty ? " (dirty)" : "", out.c_str());

  auto start = std::chrono::steady_clock::now();
  const std::string csv = (std::filesystem::path(out) / "bench.csv").string();
  const std::string json = (std::filesystem::path(out) / "bench.json").string();
  ProgressBar bar;
  RunResults results;
  Status writeStatus = Status::success();
  auto save = [&](const RunResults& r) {
    meta.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (Status s = writeCsv(csv, meta, r); !s) writeStatus = s;
    if (Status s = writeJson(json, meta, r); !s) writeStatus = s;
  };
  Status s = runPlan(*context, p, loaded, run, [&](const Progress& pr) { bar.show(pr); }, save, results);
  save(results);
  if (!s) return fail(s.error());
  if (!writeStatus) return fail(writeStatus.error());
  std::fprintf(stderr, "fdphong-bench: %zu runs, %zu skipped, %s: %s, %s\n", results.rows.size(), results.skipped.size(),
               duration(meta.seconds).c_str(), csv.c_str(), json.c_str());
  return 0;
}
