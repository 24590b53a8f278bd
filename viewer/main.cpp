// fdphong-viewer: the interactive viewer (GLFW window, Dear ImGui panel). docs/viewer.md.
// Exit codes: 0 ok, 1 no display / no GL 4.0 / fdphong cannot run here, 2 usage.
#include "app.hpp"
#include "options.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

using namespace fdphong;

namespace {
std::string glfwLastError;

void onGlfwError(int code, const char* description) {
  glfwLastError = description ? description : "unknown";
  glfwLastError += " (GLFW error 0x" + [code] {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%x", unsigned(code));
    return std::string(hex);
  }() + ")";
}

std::string headlessHint() {
  std::error_code ec;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::string render = "build/bin/fdphong-render";
  if (!ec && std::filesystem::exists(self.parent_path() / "fdphong-render", ec))
    render = (self.parent_path() / "fdphong-render").string();
  return "Render without a window instead (EGL or OSMesa, e.g. Mesa's llvmpipe):\n  " + render +
         " [MODEL] --mode phong|gouraud|subdiv --level 8 --out out.png   (--help lists every flag)";
}

int fail(const std::string& what) {
  std::fprintf(stderr, "fdphong-viewer: %s\n%s\n", what.c_str(), headlessHint().c_str());
  return 1;
}

viewer::App* appOf(GLFWwindow* w) { return static_cast<viewer::App*>(glfwGetWindowUserPointer(w)); }

// GL 4.0 core is what fdphong needs (tessellation shaders); asks for the newest first.
GLFWwindow* createWindow(const viewer::Options& options) {
  const int versions[][2] = {{4, 6}, {4, 5}, {4, 3}, {4, 1}, {4, 0}};
  for (auto& v : versions) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, v[0]);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, v[1]);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    glfwWindowHint(GLFW_COCOA_RETINA_FRAMEBUFFER, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    if (GLFWwindow* window = glfwCreateWindow(options.width, options.height, "fdphong-viewer", nullptr, nullptr))
      return window;
  }
  return nullptr;
}

// Installed before ImGui's backend, which chains to them.
void installCallbacks(GLFWwindow* window, viewer::App& app) {
  glfwSetWindowUserPointer(window, &app);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
    if (action != GLFW_RELEASE) appOf(w)->onKey(key, mods);
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) { appOf(w)->onScroll(dy); });
  glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
    if (count > 0) appOf(w)->onDrop(paths[count - 1]);
  });
}

// The monitor's content scale beyond what the framebuffer ratio already gives (2 on a Retina Mac:
// ImGui does that part), unless --ui-scale says.
float panelScale(GLFWwindow* window, float requested) {
  if (requested > 0) return requested;
  float cx = 1, cy = 1;
  glfwGetWindowContentScale(window, &cx, &cy);
  int fbW = 1, fbH = 1, winW = 1, winH = 1;
  glfwGetFramebufferSize(window, &fbW, &fbH);
  glfwGetWindowSize(window, &winW, &winH);
  float framebufferRatio = winW > 0 ? float(fbW) / float(winW) : 1.0f;
  return std::clamp(cx / std::max(framebufferRatio, 1.0f), 1.0f, 3.0f);
}

void startImGui(GLFWwindow* window, float uiScale) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui::StyleColorsDark();
  float scale = panelScale(window, uiScale);
  ImFontConfig font;
  font.SizePixels = 13.0f * scale;
  io.Fonts->AddFontDefault(&font);
  ImGui::GetStyle().ScaleAllSizes(scale);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

void stopImGui() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

// The App on the window's context, from init to the last frame; the exit code.
int runApp(GLFWwindow* window, const viewer::Options& options) {
  viewer::App app(window, options);
  installCallbacks(window, app);
  startImGui(window, options.uiScale);
  std::string error;
  int code = app.init(error) ? app.run() : fail("fdphong cannot run in this context: " + error);
  stopImGui();
  return code;
}
}  // namespace

int main(int argc, char** argv) {
  viewer::Options options;
  if (auto code = viewer::parseOptions(argc, argv, options)) return *code;

  glfwSetErrorCallback(onGlfwError);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if (!glfwInit()) {
    bool none = (!display || !*display) && (!wayland || !*wayland);
    return fail(std::string(none ? "no display: DISPLAY (and WAYLAND_DISPLAY) is not set" : "cannot open the display") +
                " (" + glfwLastError + ").");
  }
  GLFWwindow* window = createWindow(options);
  if (!window) {
    std::string why = glfwLastError;
    glfwTerminate();
    return fail("this display offers no OpenGL 4.0 core context, which fdphong needs for tessellation shaders (" + why +
                ").");
  }
  glfwMakeContextCurrent(window);
  int code = runApp(window, options);
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}
