// What the command lines of fdphong-render, fdphong-bench and fdphong-viewer share: CLI11's parse
// with the same exit codes, messages under the tool's name, the parsers of flag values, and the
// library's own checks (Config::validate, kMaxLights) worded in terms of the flags.
// Exit codes: 0 after --help, 1 for a run or input error, 2 for a usage error.
#pragma once

#include <fdphong/context.hpp>
#include <fdphong/renderer.hpp>

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CLI {
class App;
}

namespace fdphong::tools {

/// app.parse(argc, argv). nullopt: go on; otherwise the exit code to end with (0 after --help,
/// 2 after a parse error), CLI11 having printed its message.
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

/// "TOOL: message" and "Run with --help for usage." on stderr; returns 2.
int usageError(const char* tool, const std::string& message);
/// "TOOL: message" on stderr.
void printMessage(const char* tool, const std::string& message);
/// printMessage, then returns `exitCode`.
int toolError(const char* tool, const std::string& message, int exitCode = 1);
/// A Context log callback that prints warnings and errors on stderr, each after `prefix`.
LogCallback warningsTo(std::string prefix);

/// --mode and --pattern into `config`; the error names the flag ("--mode \"flat\": expected ...").
Status parseShadingFlags(const std::string& mode, const std::string& pattern, Config& config);

/// Config::validate before any context exists (ContextInfo{}: the limits every GL 4.0 context
/// guarantees), its message naming the flag that set the field: "--max-level 65 is out of range
/// (1..64)". Renderer::create checks the same Config again against the real context.
Status validateConfigFlags(const Config& config);

/// --lights: 0..kMaxLights.
Status checkLightCount(int lights);

/// "a,b,c" (any separator) into finite numbers; false on anything else, `out` then partly filled.
template <class T>
bool parseList(const std::string& text, char separator, std::vector<T>& out) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) {
    std::stringstream value(item);
    T v{};
    if (!(value >> v) || !value.eof()) return false;
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(v)) return false;
    out.push_back(v);
  }
  return true;
}

/// "WIDTHxHEIGHT" with each side an integer in lo..hi.
bool parseSize(const std::string& text, int lo, int hi, int& width, int& height);

}  // namespace fdphong::tools
