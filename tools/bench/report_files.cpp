#include "report_files.hpp"

#include "stats_json.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace fdphong::bench {
namespace {

// One record of a run: column name -> value, in csvColumns() order.
nlohmann::ordered_json record(const RunMeta& meta, const Row& r) {
  nlohmann::ordered_json j;
  const Stats& s = r.stats;
  j["view"] = r.view;
  j["axis"] = r.axis;
  j["scene"] = r.scene;
  j["width"] = r.width;
  j["height"] = r.height;
  j["lights"] = r.lights;
  j["shininess"] = r.shininess;
  j["method"] = r.method;
  j["family"] = r.family;
  j["peer"] = r.peer;
  j["mode"] = r.mode;
  j["pattern"] = r.pattern;
  j["level"] = r.level;
  j["error_target"] = r.errorTarget;
  j["ablation"] = r.ablation;
  j["dual_space"] = int(r.dualSpace);
  j["cull"] = int(r.cull);
  j["clip"] = int(r.clip);
  j["htest"] = int(r.hTest);
  j["recovery"] = int(r.recovery);
  j["batching"] = int(r.batching);
  j["frame_ms"] = r.frameMs;
  j["frame_ms_min"] = r.frameMsMin;
  j["frame_ms_max"] = r.frameMsMax;
  j["frames"] = r.frames;
  j["warmup"] = r.warmup;
  j["warmup_ms"] = r.warmupMs;
  j["gpu_ms"] = r.gpuMs;
  j["cpu_generate_ms"] = r.cpuGenerateMs;
  j["cpu_submit_ms"] = r.cpuSubmitMs;
  j["base_triangles"] = r.baseTriangles;
  tools::putPatchCounts(j, s);
  j["patch_counts_measured"] = int(s.patchCountsMeasured);
  j["triangles_generated"] = s.primitivesGenerated;
  j["evaluation_invocations"] = s.evaluationInvocations;
  j["draw_calls"] = s.drawCalls;
  j["peak_rss_mib"] = r.peakRssMiB;
  tools::putComparison(j, r.error);
  j["image"] = r.image;
  j["reference"] = r.reference;
  j["renderer"] = meta.renderer;
  j["backend"] = meta.backend;
  j["cpu"] = meta.machine.cpuModel;
  j["cores"] = meta.machine.usableCores;
  j["commit"] = meta.machine.runCommit.empty() ? meta.machine.buildCommit : meta.machine.runCommit;
  // Added after the columns above (which stay where they are): the lean peers against the library.
  const bool compared = !r.counterpart.empty();
  j["counterpart"] = r.counterpart;
  j["counterpart_psnr"] = compared ? r.counterpartError.psnr : -1.0;
  j["counterpart_max_error"] = compared ? r.counterpartError.maxError : -1;
  j["counterpart_max_difference"] = r.counterpartMaxDifference;
  j["counterpart_pixels_differing"] = r.counterpartPixelsDiffering;
  tools::putClusterCounts(j, s);  // added last, like the lean peers' columns
  tools::putComparisonDetails(j, r.error);  // then the shading-only error, coverage, p99
  j["budget_ms"] = r.budgetMs;  // budget family: the budget it ran under (else 0)
  j["clusters"] = int(r.clusters);
  tools::putSilhouetteFlips(j, r.error);  // silhouette flips, the shading error without them
  j["draw_ranges"] = s.drawRanges;  // added last: the index ranges of the draw calls (multi-draws)
  j["flips_told_by"] = r.flipsToldBy;  // then how the flips were told apart (Row::flipsToldBy)
  return j;
}

std::string csvField(const nlohmann::ordered_json& v) {
  std::string text;
  if (v.is_string())
    text = v.get<std::string>();
  else if (v.is_number_float()) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.6g", v.get<double>());
    text = buffer;
  } else
    text = v.dump();
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

nlohmann::ordered_json machineJson(const MachineInfo& m) {
  return {
      {"cpu", m.cpuModel}, {"logical_cores", m.logicalCores}, {"usable_cores", m.usableCores}, {"kernel", m.kernel}};
}

nlohmann::ordered_json optionsJson(const RunOptions& o) {
  // related options a line (kept as laid out):
  // clang-format off
  return {{"warmup", o.warmup}, {"frames", o.frames}, {"max_run_seconds", o.maxRunSeconds},
          {"max_gpu_triangles", o.maxGpuTriangles}, {"max_cpu_triangles", o.maxCpuTriangles},
          {"max_single_draw", o.maxSingleDraw}, {"images", o.images}};
  // clang-format on
}

Status writeFile(const std::string& path, const std::string& text) {
  std::string temporary = path + ".tmp";
  {
    std::ofstream f(temporary, std::ios::binary);
    if (!(f << text)) return Error{temporary + ": cannot write"};
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) return Error{path + ": cannot replace"};
  return Status::success();
}

}  // namespace

const std::vector<std::string>& csvColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c;
    const nlohmann::ordered_json example = record(RunMeta{}, Row{});
    for (auto& item : example.items()) c.push_back(item.key());
    return c;
  }();
  return columns;
}

Status writeCsv(const std::string& path, const RunMeta& meta, const RunResults& results) {
  std::ostringstream out;
  const auto& columns = csvColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << "\n";
  for (const Row& r : results.rows) {
    nlohmann::ordered_json j = record(meta, r);
    std::size_t i = 0;
    for (auto& item : j.items()) out << (i++ ? "," : "") << csvField(item.value());
    out << "\n";
  }
  return writeFile(path, out.str());
}

Status writeJson(const std::string& path, const RunMeta& meta, const RunResults& results) {
  nlohmann::ordered_json j;
  j["tool"] = "fdphong-bench";
  j["renderer"] = meta.renderer;
  j["vendor"] = meta.vendor;
  j["gl_version"] = meta.glVersion;
  j["backend"] = meta.backend;
  j["machine"] = machineJson(meta.machine);
  j["commit"] = meta.machine.runCommit.empty() ? meta.machine.buildCommit : meta.machine.runCommit;
  j["build_commit"] = meta.machine.buildCommit;
  j["source_dirty"] = meta.machine.dirty;
  j["command"] = meta.command;
  j["started_utc"] = meta.startedUtc;
  j["seconds"] = meta.seconds;
  j["quick"] = meta.quick;
  j["options"] = optionsJson(meta.options);
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const Row& r : results.rows) runs.push_back(record(meta, r));
  j["runs"] = runs;
  nlohmann::ordered_json skipped = nlohmann::ordered_json::array();
  for (const Skipped& s : results.skipped)
    skipped.push_back({{"view", s.view}, {"method", s.method}, {"reason", s.reason}});
  j["skipped"] = skipped;
  return writeFile(path, j.dump(1) + "\n");
}

}  // namespace fdphong::bench
