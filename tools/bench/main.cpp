// fdphong-bench: run time against error for every shading mode and peer (issue 9). Sweeps one
// axis at a time around 1920x1080, 8 lights, shininess 64; writes bench.csv, bench.json and the
// PNG of every run to --out; bench/report turns them into FLIP scores, plots and tables.
// Exit codes: 0 ok, 1 run error, 2 usage.
#include "command_line.hpp"
#include "level_oracle.hpp"
#include "report_files.hpp"
#include "runner.hpp"
#include "sweep.hpp"

#include <fdphong/headless.hpp>
#include <fdphong/io.hpp>

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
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
      std::fprintf(stderr, "\r\033[K[%s%s] %3d%% %d/%d %s  elapsed %s eta %s",
                   std::string(std::size_t(filled), '#').c_str(), std::string(std::size_t(width - filled), '.').c_str(),
                   int(fraction * 100), p.done, p.total, label.c_str(), duration(p.elapsedSeconds).c_str(),
                   eta.c_str());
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

constexpr const char* kTool = "fdphong-bench";

// Run errors start on a line of their own: the progress bar may hold the current one.
int fail(const std::string& message) {
  std::fputc('\n', stderr);
  return tools::toolError(kTool, message);
}

struct BenchOptions {
  std::string out = "out/bench", backendName, scenes, axes, axisScenes, families;
  PlanOptions plan;
  RunOptions run;
  bool list = false, noImages = false, levelOracle = false;
  std::string oraclePatches;
};

void addOptions(CLI::App& app, BenchOptions& o) {
  RunOptions& run = o.run;
  app.add_option("--out", o.out, "output directory")->capture_default_str();
  app.add_flag("--quick", o.plan.quick, "a small sweep (one scene, 640x360, every family once): for ./scripts/test");
  app.add_option("--backend", o.backendName, "egl | osmesa (default: $FDPHONG_BACKEND or egl; the CPU peer needs egl)");
  app.add_option("--scenes", o.scenes, "only these scenes: sphere,spheres,torus,engine,dense");
  app.add_option("--axes", o.axes, "only these axes: scene,size,lights,shininess");
  app.add_option("--axis-scenes", o.axisScenes,
                 "the scenes the size, lights and shininess axes run on (default: spheres)");
  app.add_option("--families", o.families,
                 "only these families (per-pixel Phong, the reference, always runs): phong,gouraud,phong-lean,\n"
                 "gouraud-lean,uniform,adaptive,conventional,ablation,cpu-recursive,budget");
  app.add_option("--engine", o.plan.enginePath, "the glTF of the 'engine' scene")->capture_default_str();
  app.add_option("--warmup", run.warmup, "untimed frames before timing")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  app.add_option("--frames", run.frames, "timed frames per run at most (frame_ms is their median)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--max-run-seconds", run.maxRunSeconds, "stop timing a run after this much frame time")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--max-gpu-triangles", run.maxGpuTriangles, "skip GPU runs estimated to generate more triangles")
      ->capture_default_str();
  app.add_option("--max-cpu-triangles", run.maxCpuTriangles, "skip CPU recursive runs estimated to generate more")
      ->capture_default_str();
  app.add_option("--max-single-draw", run.maxSingleDraw, "skip 'batching off' where one draw would take more triangles")
      ->capture_default_str();
  app.add_flag("--no-images", o.noImages, "do not write PNGs (bench/report then has no FLIP)");
  app.add_flag("--corpus", o.plan.corpus,
               "the corpus instead of the sweep: fdphong's seeded generators (blob, dense-blob, jittered-torus,\n"
               "slivers, terrain) and every model under --corpus-models that loads with at most 200k triangles,\n"
               "each at 1920x1080, 8 lights, its own shininess: uniform levels 2..16 against adaptive targets 0.5..16");
  app.add_option("--corpus-models", o.plan.corpusModelDir,
                 "the corpus's folder of real models (Debian's assimp-testmodels)")
      ->capture_default_str();
  app.add_flag("--level-oracle", o.levelOracle,
               "instead of timing: every patch's error at every level from the CPU model, the fewest triangles one\n"
               "level per patch needs for the error of each uniform and adaptive run (captured), in\n"
               "OUT/level-oracle.csv and OUT/level-oracle.md (docs/benchmarks.md)");
  app.add_option("--level-oracle-patches", o.oraclePatches,
                 "with --level-oracle: this run's levels per patch against the oracle's at its error, in\n"
                 "OUT/level-oracle-patches/VIEW.csv (a method label: \"adaptive e2\", \"uniform native L8\")")
      ->needs("--level-oracle");
  app.add_flag("--list", o.list, "print the planned runs and exit");
}

// After parsing: the lists split, --quick's shorter timing where not given explicitly.
void finishOptions(const CLI::App& app, BenchOptions& o) {
  o.plan.scenes = splitList(o.scenes);
  o.plan.axes = splitList(o.axes);
  o.plan.axisScenes = splitList(o.axisScenes);
  o.plan.families = splitList(o.families);
  if (o.plan.quick && (app.count("--frames") == 0)) o.run.frames = 3;
  if (o.plan.quick && (app.count("--max-run-seconds") == 0)) o.run.maxRunSeconds = 0.5;
  o.run.images = !o.noImages;
  o.run.outDir = o.out;
}

// The corpus's models: those that load, with 1..kCorpusTriangles triangles, each distinct mesh once
// (the test models repeat one box in many encodings).
constexpr std::size_t kCorpusTriangles = 200000;

std::vector<SceneSpec> loadCorpus(const std::vector<SceneSpec>& specs, std::vector<io::Scene>& loaded,
                                  std::vector<std::size_t>& triangles) {
  std::vector<SceneSpec> kept;
  std::vector<std::string> fingerprints;
  for (const SceneSpec& s : specs) {
    Result<io::Scene> scene = io::loadScene(s.source);
    if (!scene) {
      std::fprintf(stderr, "fdphong-bench: corpus: %s left out: %s\n", s.source.c_str(), scene.error().c_str());
      continue;
    }
    const std::size_t n = scene->triangleCount();
    char print[160];
    std::snprintf(print, sizeof print, "%zu %zu %.6g %.6g %.6g %.6g", n, scene->objects.size(),
                  double(scene->boundsMin.x), double(scene->boundsMin.y), double(scene->boundsMax.x),
                  double(scene->boundsMax.z));
    const bool repeated = std::find(fingerprints.begin(), fingerprints.end(), print) != fingerprints.end();
    if (n == 0 || n > kCorpusTriangles || repeated) {
      std::fprintf(stderr, "fdphong-bench: corpus: %s left out: %s\n", s.source.c_str(),
                   n == 0     ? "no triangles"
                   : repeated ? "the same mesh as an earlier file"
                              : "over 200k triangles");
      continue;
    }
    fingerprints.push_back(print);
    kept.push_back(s);
    triangles.push_back(n);
    loaded.push_back(std::move(scene).value());
  }
  return kept;
}

Status loadScenes(const std::vector<SceneSpec>& specs, std::vector<io::Scene>& loaded,
                  std::vector<std::size_t>& triangles) {
  for (const SceneSpec& s : specs) {
    Result<io::Scene> scene = io::loadScene(s.source);
    if (!scene) return Error{s.label + ": " + scene.error()};
    triangles.push_back(scene->triangleCount());
    loaded.push_back(std::move(scene).value());
  }
  return Status::success();
}

void printPlan(const Plan& p) {
  for (std::size_t v = 0; v < p.views.size(); ++v)
    for (const Method& m : p.methods[v])
      std::printf("%s\t%s\t%.3g\n", p.views[v].id(p.scenes).c_str(), m.label().c_str(), m.estimatedTriangles);
}

RunMeta describeRun(const Context& context, const BenchOptions& o, HeadlessBackend backend, int argc, char** argv) {
  RunMeta meta;
  meta.renderer = context.info().renderer;
  meta.vendor = context.info().vendor;
  meta.glVersion = context.info().version;
  meta.backend = o.backendName.empty() ? fdphong::backendName(backend) : o.backendName;
  meta.machine = describeMachine();
  for (int i = 0; i < argc; ++i) meta.command += (i ? " " : "") + std::string(argv[i]);
  meta.startedUtc = utcNow();
  meta.quick = o.plan.quick;
  meta.options = o.run;
  return meta;
}

// Runs the plan, rewriting bench.csv and bench.json after every view and at the end.
int sweep(const Context& context, const BenchOptions& o, RunMeta& meta, const Plan& p,
          const std::vector<io::Scene>& loaded) {
  std::fprintf(stderr, "fdphong-bench: %s (%s), %s, %d cores, commit %.12s%s -> %s\n", meta.renderer.c_str(),
               meta.backend.c_str(), meta.machine.cpuModel.c_str(), meta.machine.usableCores,
               meta.machine.runCommit.c_str(), meta.machine.dirty ? " (dirty)" : "", o.out.c_str());
  auto start = std::chrono::steady_clock::now();
  const std::string csv = (std::filesystem::path(o.out) / "bench.csv").string();
  const std::string json = (std::filesystem::path(o.out) / "bench.json").string();
  ProgressBar bar;
  RunResults results;
  Status writeStatus = Status::success();
  auto save = [&](const RunResults& r) {
    meta.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (Status s = writeCsv(csv, meta, r); !s) writeStatus = s;
    if (Status s = writeJson(json, meta, r); !s) writeStatus = s;
  };
  Status s = runPlan(
      context, p, loaded, o.run, [&](const Progress& pr) { bar.show(pr); }, save, results);
  save(results);
  if (!s) return fail(s.error());
  if (!writeStatus) return fail(writeStatus.error());
  std::fprintf(stderr, "fdphong-bench: %zu runs, %zu skipped, %s: %s, %s\n", results.rows.size(),
               results.skipped.size(), duration(meta.seconds).c_str(), csv.c_str(), json.c_str());
  return 0;
}

// --level-oracle: the oracle over the plan's views, its files rewritten after each view.
int levelOracle(const Context& context, const BenchOptions& o, const Plan& p, const std::vector<io::Scene>& loaded) {
  const std::string csv = (std::filesystem::path(o.out) / "level-oracle.csv").string();
  const std::string md = (std::filesystem::path(o.out) / "level-oracle.md").string();
  std::vector<OracleView> views;
  Status written = Status::success();
  OracleOptions options;
  options.patchesOf = o.oraclePatches;
  options.patchesDir = (std::filesystem::path(o.out) / "level-oracle-patches").string();
  if (!options.patchesOf.empty()) {
    // The label must name one of the runs the oracle prices, or nothing would be written.
    std::vector<std::string> labels;
    for (const std::vector<Method>& methods : p.methods)
      for (const Method& m : methods)
        if (pricedByTheOracle(m) && std::find(labels.begin(), labels.end(), m.label()) == labels.end())
          labels.push_back(m.label());
    if (std::find(labels.begin(), labels.end(), options.patchesOf) == labels.end()) {
      std::string list;
      for (const std::string& l : labels) list += (list.empty() ? "" : ", ") + ("\"" + l + "\"");
      return tools::toolError(kTool, "--level-oracle-patches: no run is labelled \"" + options.patchesOf +
                                         "\"; the oracle prices " + (list.empty() ? "none" : list), 2);
    }
    std::error_code ec;
    std::filesystem::create_directories(options.patchesDir, ec);
    if (ec) return fail(options.patchesDir + ": " + ec.message());
  }
  Status s = runLevelOracle(context, p, loaded, options, [&](const OracleView& v) {
    views.push_back(v);
    std::fprintf(stderr, "fdphong-bench: oracle %zu/%zu %s: %zu patches, %zu runs\n", views.size(), p.views.size(),
                 v.view.c_str(), v.patches, v.runs.size());
    if (Status w = writeOracleCsv(csv, views); !w) written = w;
    if (Status w = writeOracleMarkdown(md, views); !w) written = w;
  });
  if (!s) return fail(s.error());
  if (!written) return fail(written.error());
  std::fprintf(stderr, "fdphong-bench: %s, %s\n", csv.c_str(), md.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "fdphong-bench: run time against error of per-pixel Phong, Gouraud, forward-difference subdivision\n"
      "(uniform, adaptive, each paper scheme switched off), the conventional TES, the CPU recursive\n"
      "subdivision of the paper and lean hand-written Phong and Gouraud shaders.\n"
      "Writes OUT/bench.csv, OUT/bench.json and OUT/images/; see docs/benchmarks.md."};
  BenchOptions o;
  addOptions(app, o);
  if (auto code = tools::parseCommandLine(app, argc, argv)) return *code;
  finishOptions(app, o);
  Result<HeadlessBackend> backend = o.backendName.empty() ? defaultBackend() : parseBackend(o.backendName);
  if (!backend) return tools::toolError(kTool, backend.error(), 2);
  o.run.backend = *backend;

  std::vector<SceneSpec> specs = planScenes(o.plan);
  if (specs.empty()) return tools::toolError(kTool, "--scenes " + o.scenes + " matches no scene", 2);
  std::vector<io::Scene> loaded;
  std::vector<std::size_t> triangles;
  if (o.plan.corpus) {
    specs = loadCorpus(specs, loaded, triangles);
    o.plan.scenes.clear();  // the plan's scenes: those that loaded, in the same order
    for (const SceneSpec& s : specs) o.plan.scenes.push_back(s.label);
    if (specs.empty()) return fail("--corpus: no mesh loaded");
  } else if (Status s = loadScenes(specs, loaded, triangles); !s) {
    return fail(s.error());
  }
  Plan p = makePlan(o.plan, triangles);
  if (o.list) {
    printPlan(p);
    return 0;
  }

  Result<HeadlessContext> headless = HeadlessContext::create(*backend);
  if (!headless) return fail(headless.error());
  ContextOptions options;
  options.log = tools::warningsTo("\nfdphong-bench: ");
  Result<Context> context = Context::create(headless->getProcAddress(), options);
  if (!context) return fail(context.error());
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) return fail(o.out + ": " + ec.message());
  if (o.levelOracle) return levelOracle(*context, o, p, loaded);
  RunMeta meta = describeRun(*context, o, *backend, argc, argv);
  return sweep(*context, o, meta, p, loaded);
}
