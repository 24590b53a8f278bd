// The viewer's input: keys, mouse drags (orbit, pan), the wheel (zoom) and dropped files. Each
// changes the App's state; the next frame draws it.
#include "app.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

namespace fdphong::viewer {

void App::handleMouse() {
  const ImGuiIO& io = ImGui::GetIO();
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  int winW = 1, winH = 1;
  glfwGetWindowSize(window_, &winW, &winH);
  int button = -1;
  for (int b : {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_RIGHT, GLFW_MOUSE_BUTTON_MIDDLE})
    if (glfwGetMouseButton(window_, b) == GLFW_PRESS) {
      button = b;
      break;
    }
  if (button < 0) {
    dragging_ = false;
    return;
  }
  if (!dragging_) {
    if (io.WantCaptureMouse) return;
    dragging_ = true;
    dragButton_ = button;
    lastX_ = x;
    lastY_ = y;
    return;
  }
  float dx = float(x - lastX_), dy = float(y - lastY_);
  lastX_ = x;
  lastY_ = y;
  if (dx == 0 && dy == 0) return;
  bool shift =
      glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  if (dragButton_ == GLFW_MOUSE_BUTTON_LEFT && !shift)
    orbit_.rotate(dx, dy);
  else
    orbit_.movePan(scene_->scene, dx, dy, winW, winH);
}

void App::onScroll(double dy) {
  if (ImGui::GetIO().WantCaptureMouse) return;
  int w = 1, h = 1;
  glfwGetFramebufferSize(window_, &w, &h);
  orbit_.zoom(scene_->scene, float(dy), w, h);
}

void App::onDrop(const std::string& path) { pendingLoad_ = path; }

void App::onKey(int key, int mods) {
  if (ImGui::GetIO().WantTextInput) return;
  (void)mods;
  switch (key) {
    // one key (or its few statements) a line (kept as laid out):
    // clang-format off
    case GLFW_KEY_1: case GLFW_KEY_KP_1: setMode(ShadingMode::Phong); break;
    case GLFW_KEY_2: case GLFW_KEY_KP_2: setMode(ShadingMode::Gouraud); break;
    case GLFW_KEY_3: case GLFW_KEY_KP_3: setMode(ShadingMode::Subdivision); break;
    case GLFW_KEY_4: case GLFW_KEY_KP_4: setMode(ShadingMode::Mixed); break;
    case GLFW_KEY_5: case GLFW_KEY_KP_5: setMode(ShadingMode::Quadratic); break;
    case GLFW_KEY_6: case GLFW_KEY_KP_6: setMode(ShadingMode::Auto); break;
    case GLFW_KEY_UP: case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD:
      config_.level = std::min(config_.level + 1, levelLimit());
      configDirty_ = true;
      break;
    case GLFW_KEY_DOWN: case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT:
      config_.level = std::max(config_.level - 1, 1);
      configDirty_ = true;
      break;
    case GLFW_KEY_A: config_.adaptive = !config_.adaptive; configDirty_ = true; break;
    case GLFW_KEY_W: config_.wireframe = !config_.wireframe; break;
    case GLFW_KEY_C: config_.tintByPath = !config_.tintByPath; configDirty_ = true; break;
    case GLFW_KEY_E: view_ = view_ == View::Heatmap ? View::Shaded : View::Heatmap; comparisonAge_ = 1000; break;
    case GLFW_KEY_S: view_ = view_ == View::Split ? View::Shaded : View::Split; comparisonAge_ = 1000; break;
    case GLFW_KEY_L: animateLights_ = !animateLights_; break;
    case GLFW_KEY_V:
      vsync_ = !vsync_;
      glfwSwapInterval(vsync_ ? 1 : 0);
      break;
    case GLFW_KEY_R: resetView(); break;
    case GLFW_KEY_P: screenshotRequested_ = true; break;
    case GLFW_KEY_F5: reloadShaders(); break;
    case GLFW_KEY_TAB: showPanel_ = !showPanel_; break;
    case GLFW_KEY_H: case GLFW_KEY_F1: showHelp_ = !showHelp_; break;
    case GLFW_KEY_ESCAPE:
      if (showHelp_) showHelp_ = false;
      else glfwSetWindowShouldClose(window_, GLFW_TRUE);
      break;
    case GLFW_KEY_Q: glfwSetWindowShouldClose(window_, GLFW_TRUE); break;
    default: break;
      // clang-format on
  }
}

}  // namespace fdphong::viewer
