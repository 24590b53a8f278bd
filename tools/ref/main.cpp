// fdphong-ref: the paper's CPU results from running code.
//
//   fdphong-ref table1 [--json] [--attributes N] [--max-level N] [--gpu [--backend egl|osmesa]]
//       Table 1 (16 sub-triangles, 5 attributes) from the operation counters, then the same
//       table for L = 2..max-level (64). Exit 1 when the counted L = 4 values differ from the paper.
//       --gpu adds, at every level, the GPU's evaluation invocations and primitives per patch of
//       both tessellation patterns, measured on a headless context (rows with source "gpu").
//   fdphong-ref stress [--json] [--png FILE] [--quick] [--window N] [--tile N] [--cases N]
//                      [--pairs N] [--min-level N] [--max-level N] [--seed N]
//                      [--arithmetic NAME]... [--png-level N] [--png-arithmetic NAME] [--png-size N]
//       Random and adversarial triangles at every level in every arithmetic, naive vs recovery;
//       lost / double / spill pixel counts. Exit 1 when recovery is not 0/0 everywhere.
// Exit codes: 0 ok, 1 failure, 2 usage.
#include "gpu_counts.hpp"

#include <fdphong/image_io.hpp>
#include <fdphong/reference/pipeline.hpp>
#include <fdphong/reference/stress.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace ref = fdphong::reference;
using nlohmann::json;

namespace {

constexpr const char* kUsage =
    "usage: fdphong-ref table1 [--json] [--attributes N] [--max-level N] [--gpu [--backend egl|osmesa]]\n"
    "       fdphong-ref stress [--json] [--png FILE] [--quick] [--window N] [--tile N] [--cases N] [--pairs N]\n"
    "                          [--min-level N] [--max-level N] [--seed N] [--arithmetic NAME]...\n"
    "                          [--png-level N] [--png-arithmetic NAME] [--png-size N]\n"
    "arithmetics: float32 float16 fixed16.16 fixed24.8\n";

int usage(const std::string& problem) {
  if (!problem.empty()) std::cerr << "fdphong-ref: " << problem << "\n";
  std::cerr << kUsage;
  return 2;
}

/// Parses a positive integer in [lo, hi]; false on anything else.
bool parseInt(const std::string& text, long lo, long hi, long& out) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < lo || value > hi) return false;
  out = value;
  return true;
}

json countersJson(const ref::OperationCounters& c) {
  return {{"memory_reads", c.memoryReads},
          {"memory_writes", c.memoryWrites},
          {"memory_accesses", c.memoryAccesses()},
          {"stack_pushes", c.stackPushes},
          {"stack_pops", c.stackPops},
          {"max_stack_depth", c.maxStackDepth},
          {"vertices_generated", c.verticesGenerated},
          {"vector_additions", c.vectorAdditions},
          {"attribute_interpolations", c.attributeInterpolations},
          {"projective_transforms", c.projectiveTransforms},
          {"perspective_divisions", c.perspectiveDivisions},
          {"clip_cull_tests", c.clipCullTests},
          {"h_tests", c.hTests},
          {"matrix_inversions_3x3", c.matrixInversions3x3},
          {"matrix_multiplications_3x3", c.matrixMultiplications3x3},
          {"matrix_multiplications_1x3", c.matrixMultiplications1x3},
          {"setup_cost_3x3_equivalent", c.setupCost3x3Equivalent()}};
}

/// Integral values as JSON integers (counts), others as numbers.
json number(double value) {
  if (value == std::floor(value) && std::fabs(value) < 9.0e15) return json(static_cast<long long>(value));
  return json(value);
}

json reportJson(const ref::Table1Report& r) {
  json rows = json::array();
  for (const auto& row : r.rows) {
    if (row.source == "gpu") {
      rows.push_back({{"key", row.key},
                      {"label", row.label},
                      {"source", row.source},
                      {"native", number(row.conventional)},
                      {"lattice", number(row.proposed)},
                      {"note", row.note}});
      continue;
    }
    json j = {{"key", row.key},
              {"label", row.label},
              {"source", row.source},
              {"conventional", number(row.conventional)},
              {"proposed", number(row.proposedRounded())},
              {"proposed_exact", row.proposed},
              {"reduction_percent", row.reductionPercent()},
              {"reduction_percent_exact", row.reductionPercentExact()},
              {"note", row.note}};
    if (row.paperConventional) {
      j["paper"] = {{"conventional", number(*row.paperConventional)},
                    {"proposed", number(*row.paperProposed)},
                    {"reduction_percent", row.paperReductionPercent.value_or(0)}};
      j["matches_paper"] = row.matchesPaper();
    }
    rows.push_back(j);
  }
  return {{"level", r.level},
          {"sub_triangles", r.subTriangles},
          {"vertices", r.vertices},
          {"attributes", r.attributeCount},
          {"rows", rows},
          {"conventional_counters", countersJson(r.conventionalCounters)},
          {"proposed_counters", countersJson(r.proposedCounters)}};
}

int runTable1(const std::vector<std::string>& args) {
  bool asJson = false, gpu = false;
  std::string backendName;
  long attributes = 5, maxLevel = 64;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json") {
      asJson = true;
    } else if (a == "--gpu") {
      gpu = true;
    } else if (a == "--backend" && i + 1 < args.size()) {
      backendName = args[++i];
    } else if (a == "--attributes" && i + 1 < args.size()) {
      if (!parseInt(args[++i], 0, ref::kMaxVertexAttributes, attributes)) return usage("bad --attributes");
    } else if (a == "--max-level" && i + 1 < args.size()) {
      if (!parseInt(args[++i], 2, 256, maxLevel)) return usage("bad --max-level");
    } else {
      return usage("unknown table1 option " + a);
    }
  }
  if (!backendName.empty() && !gpu) return usage("--backend needs --gpu");
  ref::Table1Report paperCase = ref::makeTable1Report(4, int(attributes));
  std::vector<ref::Table1Report> levels;
  for (int level = 2; level <= maxLevel; ++level) levels.push_back(ref::makeTable1Report(level, int(attributes)));
  std::optional<fdphong::reftool::GpuCounts> gpuCounts;
  if (gpu) {
    fdphong::Result<fdphong::HeadlessBackend> backend =
        backendName.empty() ? fdphong::defaultBackend() : fdphong::parseBackend(backendName);
    if (!backend) return usage(backend.error());
    std::vector<int> gpuLevels;
    for (int level = 2; level <= maxLevel; ++level) gpuLevels.push_back(level);
    if (maxLevel < 4) gpuLevels.push_back(4);
    fdphong::Result<fdphong::reftool::GpuCounts> measured = fdphong::reftool::measureGpuCounts(*backend, gpuLevels);
    if (!measured) {
      std::cerr << "fdphong-ref: --gpu: " << measured.error() << "\n";
      return 1;
    }
    gpuCounts = std::move(measured).value();
    fdphong::reftool::appendGpuRows(paperCase, *gpuCounts);
    for (auto& r : levels) fdphong::reftool::appendGpuRows(r, *gpuCounts);
  }
  bool matches = true;
  for (const auto& row : paperCase.rows) {
    if (row.paperConventional && !row.matchesPaper()) matches = false;
  }
  if (attributes == 5 && paperCase.rows.size() < 4) matches = false;

  if (asJson) {
    json out;
    out["paper_case"] = reportJson(paperCase);
    out["matches_paper"] = matches;
    json levelRows = json::array();
    for (const auto& r : levels) levelRows.push_back(reportJson(r));
    out["levels"] = levelRows;
    json ablation = json::array();
    for (const auto& [name, counters] : ref::ablationCounters(4, int(attributes))) {
      ablation.push_back({{"configuration", name}, {"counters", countersJson(counters)}});
    }
    out["ablation_level4"] = ablation;
    if (gpuCounts) {
      out["gpu"] = {{"backend", gpuCounts->backend},
                    {"renderer", gpuCounts->renderer},
                    {"version", gpuCounts->version},
                    {"invocations_measured", gpuCounts->invocationsMeasured},
                    {"invocations_exact", gpuCounts->exactInvocations},
                    {"max_tess_gen_level", gpuCounts->maxLevel},
                    {"levels_measured", gpuCounts->levels.size()}};
    }
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << ref::formatTable1(paperCase);
    std::cout << (matches ? "all four rows match the paper's Table 1\n" : "MISMATCH against the paper's Table 1\n");
    if (gpuCounts) {
      std::cout << "GPU rows: one patch per draw, H-test off, measured on " << gpuCounts->backend << " ("
                << gpuCounts->renderer << ", " << gpuCounts->version << ")"
                << (gpuCounts->invocationsMeasured ? "" : "; no pipeline-statistics query: invocations read 0") << "\n";
    }
    std::cout << "\nAblation at L = 4 (memory / projections / clip-cull / 3x3-equivalent setup):\n";
    for (const auto& [name, c] : ref::ablationCounters(4, int(attributes))) {
      std::printf("  %-44s %5llu %5llu %5llu %8.2f\n", name.c_str(), static_cast<unsigned long long>(c.memoryAccesses()),
                  static_cast<unsigned long long>(c.projectiveTransforms), static_cast<unsigned long long>(c.clipCullTests),
                  c.setupCost3x3Equivalent());
    }
    std::cout << "\nThe same table for L = 2.." << maxLevel << " (L*L sub-triangles, " << attributes
              << " attributes; 3x3.prop unrounded):\n";
    std::cout << ref::formatTable1Levels(levels);
  }
  return matches || attributes != 5 ? 0 : 1;
}

int runStress(const std::vector<std::string>& args) {
  ref::StressOptions options;
  bool asJson = false;
  std::string png;
  long pngLevel = 16, pngSize = 256;
  ref::Arithmetic pngArithmetic = ref::Arithmetic::Float16;
  std::vector<ref::Arithmetic> chosen;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    long v = 0;
    auto next = [&](long lo, long hi) { return i + 1 < args.size() && parseInt(args[++i], lo, hi, v); };
    if (a == "--json") {
      asJson = true;
    } else if (a == "--quick") {
      options.randomCases = 6;
      options.randomPairs = 3;
      options.windowSize = 32;
      options.tileSize = 4;
    } else if (a == "--png" && i + 1 < args.size()) {
      png = args[++i];
    } else if (a == "--window") {
      if (!next(4, 1024)) return usage("bad --window");
      options.windowSize = int(v);
    } else if (a == "--tile") {
      if (!next(1, 256)) return usage("bad --tile");
      options.tileSize = int(v);
    } else if (a == "--cases") {
      if (!next(0, 100000)) return usage("bad --cases");
      options.randomCases = int(v);
    } else if (a == "--pairs") {
      if (!next(0, 100000)) return usage("bad --pairs");
      options.randomPairs = int(v);
    } else if (a == "--min-level") {
      if (!next(1, 256)) return usage("bad --min-level");
      options.minLevel = int(v);
    } else if (a == "--max-level") {
      if (!next(1, 256)) return usage("bad --max-level");
      options.maxLevel = int(v);
    } else if (a == "--seed") {
      if (!next(0, 2147483647)) return usage("bad --seed");
      options.seed = std::uint64_t(v);
    } else if (a == "--png-level") {
      if (!next(1, 256)) return usage("bad --png-level");
      pngLevel = v;
    } else if (a == "--png-size") {
      if (!next(16, 4096)) return usage("bad --png-size");
      pngSize = v;
    } else if ((a == "--arithmetic" || a == "--png-arithmetic") && i + 1 < args.size()) {
      const auto format = ref::parseArithmetic(args[++i]);
      if (!format) return usage("unknown arithmetic " + args[i]);
      if (a == "--arithmetic") chosen.push_back(*format);
      else pngArithmetic = *format;
    } else {
      return usage("unknown stress option " + a);
    }
  }
  if (options.minLevel > options.maxLevel) return usage("--min-level above --max-level");
  if (!chosen.empty()) options.arithmetics = chosen;

  const ref::StressReport report = ref::runStress(options);
  std::uint64_t figureLost = 0, figureDouble = 0;
  bool pngOk = true;
  std::string pngError;
  if (!png.empty()) {
    const fdphong::Image image = ref::renderFigure3(int(pngSize), int(pngLevel), pngArithmetic, &figureLost, &figureDouble);
    const fdphong::Status status = fdphong::writePng(png, image);
    pngOk = status.ok();
    pngError = status.error();
  }
  const bool clean = report.recoveryClean();

  if (asJson) {
    json out;
    out["options"] = {{"min_level", options.minLevel}, {"max_level", options.maxLevel},
                      {"random_cases", options.randomCases}, {"random_pairs", options.randomPairs},
                      {"window", options.windowSize}, {"tile", options.tileSize}, {"seed", options.seed}};
    out["cases_per_arithmetic"] = report.casesPerArithmetic;
    json totals = json::array();
    for (ref::Arithmetic format : options.arithmetics) {
      for (ref::StressScheme scheme : {ref::StressScheme::Naive, ref::StressScheme::Recovery}) {
        const ref::StressCell t = report.total(format, scheme);
        json perLevel = json::array();
        for (const auto& cell : report.cells) {
          if (cell.arithmetic != format || cell.scheme != scheme) continue;
          perLevel.push_back({cell.level, cell.counts.lost, cell.counts.doubleHits, cell.counts.spill, cell.anomalousCases});
        }
        totals.push_back({{"arithmetic", ref::arithmeticName(format)},
                          {"scheme", ref::stressSchemeName(scheme)},
                          {"cells", t.cases},
                          {"anomalous_cells", t.anomalousCases},
                          {"inside_pixels", t.counts.inside},
                          {"lost", t.counts.lost},
                          {"double", t.counts.doubleHits},
                          {"spill", t.counts.spill},
                          {"parent_overlaps", t.counts.parentOverlaps},
                          {"per_level_columns", {"level", "lost", "double", "spill", "anomalous_cases"}},
                          {"per_level", perLevel}});
      }
    }
    out["results"] = totals;
    out["recovery_clean"] = clean;
    if (!png.empty()) {
      out["png"] = {{"file", png}, {"written", pngOk}, {"level", pngLevel},
                    {"arithmetic", ref::arithmeticName(pngArithmetic)}, {"naive_lost", figureLost},
                    {"naive_double", figureDouble}};
    }
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << ref::formatStressReport(report);
    if (!png.empty()) {
      if (pngOk) {
        std::cout << "wrote " << png << " (Fig. 3-like, " << ref::arithmeticName(pngArithmetic) << ", L = " << pngLevel
                  << "): naive " << figureLost << " lost (green), " << figureDouble << " double (red); recovery right\n";
      }
    }
  }
  if (!pngOk) {
    std::cerr << "fdphong-ref: " << pngError << "\n";
    return 1;
  }
  return clean ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("");
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "table1") return runTable1(args);
  if (command == "stress") return runStress(args);
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  return usage("unknown command " + command);
}
