#include "machine.hpp"

#include <sched.h>
#include <sys/utsname.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

namespace fdphong::bench {
namespace {

std::string run(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return {};
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

}  // namespace

MachineInfo describeMachine() {
  MachineInfo m;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0) {
      auto colon = line.find(':');
      if (colon != std::string::npos) m.cpuModel = line.substr(line.find_first_not_of(' ', colon + 1));
      break;
    }
  m.logicalCores = int(std::thread::hardware_concurrency());
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) m.usableCores = CPU_COUNT(&set);
  utsname u{};
  if (uname(&u) == 0) m.kernel = std::string(u.sysname) + " " + u.release;
  m.buildCommit = FDPHONG_BENCH_BUILD_COMMIT;
  const std::string git = std::string("git -C '") + FDPHONG_BENCH_SOURCE_DIR + "' ";
  m.runCommit = run(git + "rev-parse HEAD 2>/dev/null");
  m.dirty = !run(git + "status --porcelain --untracked-files=no 2>/dev/null").empty();
  return m;
}

bool resetPeakMemory() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.flush();
  return bool(f);
}

double peakMemoryMiB() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return -1;
}

}  // namespace fdphong::bench
