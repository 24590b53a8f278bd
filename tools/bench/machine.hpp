// What a benchmark row records about where it ran: CPU, cores, commit, peak memory.
#pragma once

#include <string>

namespace fdphong::bench {

struct MachineInfo {
  std::string cpuModel;  ///< /proc/cpuinfo "model name"
  int logicalCores = 0;  ///< std::thread::hardware_concurrency
  int usableCores = 0;  ///< sched_getaffinity: the cores this process may run on
  std::string kernel;  ///< uname -sr
  std::string buildCommit;  ///< git rev-parse HEAD when the bench was configured
  std::string runCommit;  ///< git rev-parse HEAD of the source tree now ("" when unknown)
  bool dirty = false;  ///< the source tree has uncommitted changes now
};

MachineInfo describeMachine();

/// Resets the process's peak resident set (Linux: /proc/self/clear_refs); false where unsupported.
bool resetPeakMemory();
/// Peak resident set since the last reset (VmHWM), in MiB; -1 when unknown.
double peakMemoryMiB();

}  // namespace fdphong::bench
