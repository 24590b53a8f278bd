#include "command_line.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <utility>

namespace fdphong::tools {
namespace {

// Config::validate names a field as the library calls it; a tool's user knows the flag instead.
struct FieldFlag {
  const char* field;  // how a Config::validate message begins
  const char* flag;
};
constexpr FieldFlag kFieldFlags[] = {{"level ", "--level "},
                                     {"max level ", "--max-level "},
                                     {"error target ", "--error-target "},
                                     {"pixels per edge ", "--pixels-per-edge "},
                                     {"batch triangle budget ", "--batch-budget "},
                                     {"the lattice pattern ", "--pattern lattice "}};

std::string inFlagTerms(const std::string& message) {
  for (const FieldFlag& f : kFieldFlags) {
    const std::string field = f.field;
    if (message.compare(0, field.size(), field) == 0) return f.flag + message.substr(field.size());
  }
  return message;
}

}  // namespace

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  return std::nullopt;
}

int usageError(const char* tool, const std::string& message) {
  std::fprintf(stderr, "%s: %s\nRun with --help for usage.\n", tool, message.c_str());
  return 2;
}

void printMessage(const char* tool, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", tool, message.c_str());
}

int toolError(const char* tool, const std::string& message, int exitCode) {
  printMessage(tool, message);
  return exitCode;
}

LogCallback warningsTo(std::string prefix) {
  return [prefix = std::move(prefix)](LogLevel severity, std::string_view message) {
    if (severity >= LogLevel::Warning)
      std::fprintf(stderr, "%s%.*s\n", prefix.c_str(), int(message.size()), message.data());
  };
}

Status parseShadingFlags(const std::string& mode, const std::string& pattern, Config& config) {
  Result<ShadingMode> parsedMode = parseMode(mode);
  if (!parsedMode) return Error{"--" + parsedMode.error()};
  Result<TessellationPattern> parsedPattern = parsePattern(pattern);
  if (!parsedPattern) return Error{"--" + parsedPattern.error()};
  config.mode = *parsedMode;
  config.pattern = *parsedPattern;
  return Status::success();
}

Status validateConfigFlags(const Config& config) {
  if (Status s = config.validate(ContextInfo{}); !s) return Error{inFlagTerms(s.error())};
  return Status::success();
}

Status checkLightCount(int lights) {
  if (lights < 0 || lights > kMaxLights)
    return Error{"--lights " + std::to_string(lights) + " is out of range (0.." + std::to_string(kMaxLights) + ")"};
  return Status::success();
}

bool parseSize(const std::string& text, int lo, int hi, int& width, int& height) {
  std::string list = text;
  for (char& c : list) c = c == 'x' ? ',' : c;
  std::vector<int> wh;
  if (!parseList(list, ',', wh) || wh.size() != 2) return false;
  for (int side : wh)
    if (side < lo || side > hi) return false;
  width = wh[0];
  height = wh[1];
  return true;
}

}  // namespace fdphong::tools
