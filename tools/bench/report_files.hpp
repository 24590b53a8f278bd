// fdphong-bench's outputs: one CSV row per run (what bench/report reads) and a JSON file with the
// same rows plus the runs that were skipped and why. Both carry the renderer, backend, machine and
// commit (the CSV on every row, so any slice of it stays self-describing).
#pragma once

#include "machine.hpp"
#include "runner.hpp"

#include <string>

namespace fdphong::bench {

struct RunMeta {
  std::string renderer, vendor, glVersion, backend;
  MachineInfo machine;
  std::string command;  ///< the command line, as given
  std::string startedUtc;  ///< ISO 8601
  double seconds = 0;  ///< wall time of the whole sweep so far
  bool quick = false;
  RunOptions options;
};

/// The CSV's columns, in order (the ctest bench.quick checks for them).
const std::vector<std::string>& csvColumns();

Status writeCsv(const std::string& path, const RunMeta& meta, const RunResults& results);
Status writeJson(const std::string& path, const RunMeta& meta, const RunResults& results);

}  // namespace fdphong::bench
