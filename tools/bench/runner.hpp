// Runs a Plan: per view the per-pixel Phong reference first, then every method timed (median of
// glFinish-bounded frames after warm-up), counted (Stats), measured for peak memory, compared with
// the reference image of the same frame, and saved as PNG for bench/report (FLIP).
#pragma once

#include "sweep.hpp"

#include <fdphong/fdphong.hpp>
#include <fdphong/headless.hpp>
#include <fdphong/io.hpp>
#include <fdphong/metrics.hpp>

#include <functional>
#include <string>
#include <vector>

namespace fdphong::bench {

struct RunOptions {
  int warmup = 1;  ///< untimed frames first (the first also compiles)
  int frames = 5;  ///< timed frames at most
  double maxRunSeconds = 2.0;  ///< stop timing a run after this much frame time (at least one frame)
  double maxGpuTriangles = 8e6;  ///< skip uniform runs estimated to generate more
  double maxCpuTriangles = 3e6;  ///< skip CPU recursive runs estimated to generate more
  double maxSingleDraw = 2e6;  ///< skip "batching off" when one draw would take more
  bool images = true;  ///< write PNGs (bench/report needs them for FLIP)
  std::string outDir;  ///< images go to outDir/images/<view>/
  HeadlessBackend backend = HeadlessBackend::Egl;
};

struct Row {
  // what ran
  std::string view, axis, scene;
  int width = 0, height = 0, lights = 0;
  float shininess = 0;
  std::string method, family, peer, mode, pattern, ablation;
  int level = 0;
  float errorTarget = 0;  ///< adaptive and auto only
  bool dualSpace = false, cull = false, clip = false, hTest = false, recovery = false, batching = false;
  bool clusters = false;  ///< the cluster tier (library subdivision)
  double budgetMs = 0;  ///< budget family: the frame-time budget it steered to (errorTarget: where it ended)
  // time
  double frameMs = -1, frameMsMin = -1, frameMsMax = -1, warmupMs = -1, gpuMs = -1;
  double cpuGenerateMs = -1, cpuSubmitMs = -1;  ///< CPU recursive peer only
  int frames = 0, warmup = 0;
  // work
  std::size_t baseTriangles = 0;
  Stats stats;
  double peakRssMiB = -1;
  // error against per-pixel Phong of the same frame
  ImageComparison error;
  /// How `error` tells silhouette flips from shading: "triangles" (the run's frame again with
  /// Config::lightPerPixel), "colours" (the colour rules: Phong, the peers, or another frame drawn).
  std::string flipsToldBy = "colours";
  std::string image, reference;  ///< PNG paths relative to outDir ("" without images)
  // lean peers: the image against the library's run of the same mode (Method::counterpart)
  std::string counterpart;  ///< its method label; "" for none
  ImageComparison counterpartError;  ///< over the pixels the counterpart covers
  int counterpartMaxDifference = -1;  ///< largest RGBA channel difference over the whole frame (coverage too)
  long counterpartPixelsDiffering = -1;  ///< pixels with any RGBA channel different
};

struct Skipped {
  std::string view, method, reason;
};

struct Progress {
  int done = 0, total = 0;
  std::string view, method;
  double elapsedSeconds = 0;
};

struct RunResults {
  std::vector<Row> rows;
  std::vector<Skipped> skipped;
};

/// Runs every view of `plan`. `onProgress` before each run; `onView` after each view with all
/// results so far (the caller rewrites its output files, so an interrupted sweep keeps its data).
Status runPlan(const Context& context, const Plan& plan, const std::vector<io::Scene>& scenes,
               const RunOptions& options, const std::function<void(const Progress&)>& onProgress,
               const std::function<void(const RunResults&)>& onView, RunResults& results);

}  // namespace fdphong::bench
