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
#include <functional>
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

// In the order of OperationCounters' groups: memory (Table 1 row 1), vertex generation, projection
// (row 2), triangle tests (row 3), attribute setup (row 4).
json countersJson(const ref::OperationCounters& c) {
  // related counters a line (kept as laid out):
  // clang-format off
  return {{"memory_reads", c.memoryReads}, {"memory_writes", c.memoryWrites}, {"memory_accesses", c.memoryAccesses()},
          {"stack_pushes", c.stackPushes}, {"stack_pops", c.stackPops}, {"max_stack_depth", c.maxStackDepth},
          {"vertices_generated", c.verticesGenerated}, {"vector_additions", c.vectorAdditions},
          {"attribute_interpolations", c.attributeInterpolations},
          {"projective_transforms", c.projectiveTransforms}, {"perspective_divisions", c.perspectiveDivisions},
          {"clip_cull_tests", c.clipCullTests}, {"h_tests", c.hTests},
          {"matrix_inversions_3x3", c.matrixInversions3x3}, {"matrix_multiplications_3x3", c.matrixMultiplications3x3},
          {"matrix_multiplications_1x3", c.matrixMultiplications1x3},
          {"setup_cost_3x3_equivalent", c.setupCost3x3Equivalent()}};
  // clang-format on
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

struct Table1Args {
  bool asJson = false, gpu = false;
  std::string backendName;
  long attributes = 5, maxLevel = 64;
};

// nullopt: go on; otherwise the exit code of a usage error (already printed).
std::optional<int> parseTable1(const std::vector<std::string>& args, Table1Args& t) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool hasValue = i + 1 < args.size();
    if (a == "--json") {
      t.asJson = true;
    } else if (a == "--gpu") {
      t.gpu = true;
    } else if (a == "--backend" && hasValue) {
      t.backendName = args[++i];
    } else if (a == "--attributes" && hasValue) {
      if (!parseInt(args[++i], 0, ref::kMaxVertexAttributes, t.attributes)) return usage("bad --attributes");
    } else if (a == "--max-level" && hasValue) {
      if (!parseInt(args[++i], 2, 256, t.maxLevel)) return usage("bad --max-level");
    } else {
      return usage("unknown table1 option " + a);
    }
  }
  if (!t.backendName.empty() && !t.gpu) return usage("--backend needs --gpu");
  return std::nullopt;
}

// --gpu: measures every level of the table (and L = 4) and appends the GPU rows to each report.
std::optional<int> addGpuRows(const Table1Args& t, ref::Table1Report& paperCase, std::vector<ref::Table1Report>& levels,
                              std::optional<fdphong::reftool::GpuCounts>& gpuCounts) {
  fdphong::Result<fdphong::HeadlessBackend> backend =
      t.backendName.empty() ? fdphong::defaultBackend() : fdphong::parseBackend(t.backendName);
  if (!backend) return usage(backend.error());
  std::vector<int> gpuLevels;
  for (int level = 2; level <= t.maxLevel; ++level) gpuLevels.push_back(level);
  if (t.maxLevel < 4) gpuLevels.push_back(4);
  fdphong::Result<fdphong::reftool::GpuCounts> measured = fdphong::reftool::measureGpuCounts(*backend, gpuLevels);
  if (!measured) {
    std::cerr << "fdphong-ref: --gpu: " << measured.error() << "\n";
    return 1;
  }
  gpuCounts = std::move(measured).value();
  fdphong::reftool::appendGpuRows(paperCase, *gpuCounts);
  for (auto& r : levels) fdphong::reftool::appendGpuRows(r, *gpuCounts);
  return std::nullopt;
}

json gpuJson(const fdphong::reftool::GpuCounts& g) {
  return {{"backend", g.backend},
          {"renderer", g.renderer},
          {"version", g.version},
          {"invocations_measured", g.invocationsMeasured},
          {"invocations_exact", g.exactInvocations},
          {"max_tess_gen_level", g.maxLevel},
          {"levels_measured", g.levels.size()}};
}

json table1Json(const ref::Table1Report& paperCase, bool matches, const std::vector<ref::Table1Report>& levels,
                int attributes, const std::optional<fdphong::reftool::GpuCounts>& gpuCounts) {
  json out;
  out["paper_case"] = reportJson(paperCase);
  out["matches_paper"] = matches;
  json levelRows = json::array();
  for (const auto& r : levels) levelRows.push_back(reportJson(r));
  out["levels"] = levelRows;
  json ablation = json::array();
  for (const auto& [name, counters] : ref::ablationCounters(4, attributes)) {
    ablation.push_back({{"configuration", name}, {"counters", countersJson(counters)}});
  }
  out["ablation_level4"] = ablation;
  if (gpuCounts) out["gpu"] = gpuJson(*gpuCounts);
  return out;
}

void printTable1(const ref::Table1Report& paperCase, bool matches, const std::vector<ref::Table1Report>& levels,
                 const Table1Args& t, const std::optional<fdphong::reftool::GpuCounts>& gpuCounts) {
  std::cout << ref::formatTable1(paperCase);
  std::cout << (matches ? "all four rows match the paper's Table 1\n" : "MISMATCH against the paper's Table 1\n");
  if (gpuCounts) {
    std::cout << "GPU rows: one patch per draw, H-test off, measured on " << gpuCounts->backend << " ("
              << gpuCounts->renderer << ", " << gpuCounts->version << ")"
              << (gpuCounts->invocationsMeasured ? "" : "; no pipeline-statistics query: invocations read 0") << "\n";
  }
  std::cout << "\nAblation at L = 4 (memory / projections / clip-cull / 3x3-equivalent setup):\n";
  for (const auto& [name, c] : ref::ablationCounters(4, int(t.attributes))) {
    std::printf("  %-44s %5llu %5llu %5llu %8.2f\n", name.c_str(), static_cast<unsigned long long>(c.memoryAccesses()),
                static_cast<unsigned long long>(c.projectiveTransforms),
                static_cast<unsigned long long>(c.clipCullTests), c.setupCost3x3Equivalent());
  }
  std::cout << "\nThe same table for L = 2.." << t.maxLevel << " (L*L sub-triangles, " << t.attributes
            << " attributes; 3x3.prop unrounded):\n";
  std::cout << ref::formatTable1Levels(levels);
}

int runTable1(const std::vector<std::string>& args) {
  Table1Args t;
  if (auto code = parseTable1(args, t)) return *code;
  ref::Table1Report paperCase = ref::makeTable1Report(4, int(t.attributes));
  std::vector<ref::Table1Report> levels;
  for (int level = 2; level <= t.maxLevel; ++level) levels.push_back(ref::makeTable1Report(level, int(t.attributes)));
  std::optional<fdphong::reftool::GpuCounts> gpuCounts;
  if (t.gpu)
    if (auto code = addGpuRows(t, paperCase, levels, gpuCounts)) return *code;
  bool matches = true;
  for (const auto& row : paperCase.rows) {
    if (row.paperConventional && !row.matchesPaper()) matches = false;
  }
  if (t.attributes == 5 && paperCase.rows.size() < 4) matches = false;
  if (t.asJson)
    std::cout << table1Json(paperCase, matches, levels, int(t.attributes), gpuCounts).dump(2) << "\n";
  else
    printTable1(paperCase, matches, levels, t, gpuCounts);
  return matches || t.attributes != 5 ? 0 : 1;
}

struct StressArgs {
  ref::StressOptions options;
  bool asJson = false;
  std::string png;
  long pngLevel = 16, pngSize = 256;
  ref::Arithmetic pngArithmetic = ref::Arithmetic::Float16;
  std::vector<ref::Arithmetic> chosen;
};

// The integer options of `stress`: the flag, its range and where the value goes.
struct NumberOption {
  const char* flag;
  long lo, hi;
  std::function<void(long)> set;
};

std::vector<NumberOption> stressNumbers(StressArgs& s) {
  ref::StressOptions& o = s.options;
  return {{"--window", 4, 1024, [&o](long v) { o.windowSize = int(v); }},
          {"--tile", 1, 256, [&o](long v) { o.tileSize = int(v); }},
          {"--cases", 0, 100000, [&o](long v) { o.randomCases = int(v); }},
          {"--pairs", 0, 100000, [&o](long v) { o.randomPairs = int(v); }},
          {"--min-level", 1, 256, [&o](long v) { o.minLevel = int(v); }},
          {"--max-level", 1, 256, [&o](long v) { o.maxLevel = int(v); }},
          {"--seed", 0, 2147483647, [&o](long v) { o.seed = std::uint64_t(v); }},
          {"--png-level", 1, 256, [&s](long v) { s.pngLevel = v; }},
          {"--png-size", 16, 4096, [&s](long v) { s.pngSize = v; }}};
}

// The options that are not numbers; false for an unknown one. `i` moves past a value it takes.
bool parseStressWord(const std::vector<std::string>& args, std::size_t& i, StressArgs& s, std::string& problem) {
  const std::string& a = args[i];
  if (a == "--json") {
    s.asJson = true;
  } else if (a == "--quick") {
    s.options.randomCases = 6;
    s.options.randomPairs = 3;
    s.options.windowSize = 32;
    s.options.tileSize = 4;
  } else if (a == "--png" && i + 1 < args.size()) {
    s.png = args[++i];
  } else if ((a == "--arithmetic" || a == "--png-arithmetic") && i + 1 < args.size()) {
    const auto format = ref::parseArithmetic(args[++i]);
    if (!format) {
      problem = "unknown arithmetic " + args[i];
      return false;
    }
    if (a == "--arithmetic")
      s.chosen.push_back(*format);
    else
      s.pngArithmetic = *format;
  } else {
    problem = "unknown stress option " + a;
    return false;
  }
  return true;
}

std::optional<int> parseStress(const std::vector<std::string>& args, StressArgs& s) {
  const std::vector<NumberOption> numbers = stressNumbers(s);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const NumberOption* number = nullptr;
    for (const NumberOption& n : numbers)
      if (args[i] == n.flag) number = &n;
    std::string problem;
    if (!number) {
      if (!parseStressWord(args, i, s, problem)) return usage(problem);
      continue;
    }
    long v = 0;
    if (!(i + 1 < args.size() && parseInt(args[++i], number->lo, number->hi, v)))
      return usage(std::string("bad ") + number->flag);
    number->set(v);
  }
  if (s.options.minLevel > s.options.maxLevel) return usage("--min-level above --max-level");
  if (!s.chosen.empty()) s.options.arithmetics = s.chosen;
  return std::nullopt;
}

// The Fig. 3-like PNG of --png and what its naive half lost and hit twice.
struct Figure {
  bool written = true;
  std::string error;
  std::uint64_t lost = 0, doubleHits = 0;
};

json stressTotals(const StressArgs& s, const ref::StressReport& report) {
  json totals = json::array();
  for (ref::Arithmetic format : s.options.arithmetics) {
    for (ref::StressScheme scheme : {ref::StressScheme::Naive, ref::StressScheme::Recovery}) {
      const ref::StressCell t = report.total(format, scheme);
      json perLevel = json::array();
      for (const auto& cell : report.cells) {
        if (cell.arithmetic != format || cell.scheme != scheme) continue;
        perLevel.push_back(
            {cell.level, cell.counts.lost, cell.counts.doubleHits, cell.counts.spill, cell.anomalousCases});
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
  return totals;
}

json stressJson(const StressArgs& s, const ref::StressReport& report, bool clean, const Figure& figure) {
  const ref::StressOptions& o = s.options;
  json out;
  // related options a line (kept as laid out):
  // clang-format off
  out["options"] = {{"min_level", o.minLevel}, {"max_level", o.maxLevel},
                    {"random_cases", o.randomCases}, {"random_pairs", o.randomPairs},
                    {"window", o.windowSize}, {"tile", o.tileSize}, {"seed", o.seed}};
  // clang-format on
  out["cases_per_arithmetic"] = report.casesPerArithmetic;
  out["results"] = stressTotals(s, report);
  out["recovery_clean"] = clean;
  if (!s.png.empty()) {
    out["png"] = {{"file", s.png},
                  {"written", figure.written},
                  {"level", s.pngLevel},
                  {"arithmetic", ref::arithmeticName(s.pngArithmetic)},
                  {"naive_lost", figure.lost},
                  {"naive_double", figure.doubleHits}};
  }
  return out;
}

int runStress(const std::vector<std::string>& args) {
  StressArgs s;
  if (auto code = parseStress(args, s)) return *code;
  const ref::StressReport report = ref::runStress(s.options);
  Figure figure;
  if (!s.png.empty()) {
    const fdphong::Image image =
        ref::renderFigure3(int(s.pngSize), int(s.pngLevel), s.pngArithmetic, &figure.lost, &figure.doubleHits);
    const fdphong::Status status = fdphong::writePng(s.png, image);
    figure.written = status.ok();
    figure.error = status.error();
  }
  const bool clean = report.recoveryClean();
  if (s.asJson) {
    std::cout << stressJson(s, report, clean, figure).dump(2) << "\n";
  } else {
    std::cout << ref::formatStressReport(report);
    if (!s.png.empty() && figure.written) {
      std::cout << "wrote " << s.png << " (Fig. 3-like, " << ref::arithmeticName(s.pngArithmetic)
                << ", L = " << s.pngLevel << "): naive " << figure.lost << " lost (green), " << figure.doubleHits
                << " double (red); recovery right\n";
    }
  }
  if (!figure.written) {
    std::cerr << "fdphong-ref: " << figure.error << "\n";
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
