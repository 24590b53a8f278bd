// The viewer's screenshots (key P, --screenshot): numbered PNGs in the screenshot folder, written
// whole or not at all.
#include "app.hpp"

#include <fdphong/image_io.hpp>

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace fdphong::viewer {

std::string App::nextScreenshotPath() {
  std::error_code ec;
  std::filesystem::create_directories(options_.screenshotDir, ec);
  for (;;) {
    char name[64];
    std::snprintf(name, sizeof name, "viewer-%04d.png", ++screenshotCounter_);
    std::filesystem::path path = std::filesystem::path(options_.screenshotDir) / name;
    if (!std::filesystem::exists(path, ec)) return path.string();
  }
}

std::string App::takeScreenshot(const std::string& path, int width, int height) {
  Image image = compositor_->readWindow(width, height);
  std::string part = path + ".part";
  if (Status s = writePng(part, image); !s) return s.error();
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) return path + ": " + ec.message();
  lastScreenshot_ = path;
  std::printf("fdphong-viewer: screenshot %s (%dx%d, %s, level %d, %s)\n", path.c_str(), width, height,
              modeName(config_.mode), config_.level, viewName(view_));
  std::fflush(stdout);
  return {};
}

}  // namespace fdphong::viewer
