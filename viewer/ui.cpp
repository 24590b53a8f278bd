// The ImGui side of the viewer: the panel (overlays.cpp: stats, legend, labels, banner, help).
#include "app.hpp"
#include "ui_text.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace fdphong::viewer {
namespace {

bool colourEdit(const char* label, Vec3& c) {
  float v[3] = {c.x, c.y, c.z};
  if (!ImGui::ColorEdit3(label, v, ImGuiColorEditFlags_Float)) return false;
  c = {v[0], v[1], v[2]};
  return true;
}

const char* kLightTypes[] = {"directional", "point", "spot"};

// One light's controls (inside its tree node); `centre` and `radius` are the scene's.
void editLight(Light& l, Vec3 centre, float radius) {
  int type = int(l.type);
  if (ImGui::Combo("type", &type, kLightTypes, 3)) {
    l.type = LightType(type);
    if (l.type != LightType::Point && length(centre - l.position) > 0) l.direction = normalize(centre - l.position);
  }
  colourEdit("colour", l.colour);
  ImGui::SliderFloat("intensity", &l.intensity, 0.0f, 4.0f);
  if (l.type != LightType::Directional) ImGui::DragFloat3("position", &l.position.x, radius * 0.01f);
  if (l.type != LightType::Point) {
    if (ImGui::DragFloat3("direction", &l.direction.x, 0.01f) && length(l.direction) == 0) l.direction = {0, 0, -1};
    if (ImGui::SmallButton("aim at the scene") && length(centre - l.position) > 0)
      l.direction = normalize(centre - l.position);
  }
  if (l.type == LightType::Spot) {
    ImGui::SliderFloat("inner", &l.spotInnerDegrees, 0.0f, 89.0f, "%.0f deg");
    ImGui::SliderFloat("outer", &l.spotOuterDegrees, l.spotInnerDegrees, 90.0f, "%.0f deg");
  }
}

}  // namespace

void App::drawUi(int fbWidth, int fbHeight) {
  if (showPanel_) drawPanel();
  if (showStats_) drawStats();
  if (view_ == View::Heatmap) drawLegend(fbWidth, fbHeight);
  if (view_ == View::Split) drawSplitLabels(fbWidth, fbHeight);
  drawBanner();
  if (showHelp_) drawHelp();
}

void App::drawPanel() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  float scale = ImGui::GetFontSize() / 13.0f;
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + 8, vp->WorkPos.y + 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330 * scale, std::min(vp->WorkSize.y - 16, 760 * scale)), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.88f);
  if (!ImGui::Begin("fdphong", &showPanel_)) {
    ImGui::End();
    return;
  }
  ImGui::PushItemWidth(-130 * scale);
  if (ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) drawShadingSection();
  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) drawViewSection();
  if (ImGui::CollapsingHeader("Lights")) drawLightsSection();
  if (ImGui::CollapsingHeader("Material")) drawMaterialSection();
  if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) drawSceneSection();
  if (ImGui::CollapsingHeader("Camera and display")) drawDisplaySection();
  ImGui::Separator();
  ImGui::TextDisabled("H: help  Tab: panel  P: screenshot");
  ImGui::PopItemWidth();
  ImGui::End();
}

void App::drawShadingSection() {
  int mode = int(config_.mode);
  ImGui::RadioButton("Phong (1)", &mode, int(ShadingMode::Phong));
  ImGui::SameLine();
  ImGui::RadioButton("Gouraud (2)", &mode, int(ShadingMode::Gouraud));
  ImGui::SameLine();
  ImGui::RadioButton("Subdiv (3)", &mode, int(ShadingMode::Subdivision));
  ImGui::RadioButton("Mixed (4)", &mode, int(ShadingMode::Mixed));
  ImGui::SameLine();
  ImGui::RadioButton("Quadratic (5)", &mode, int(ShadingMode::Quadratic));
  ImGui::SameLine();
  ImGui::RadioButton("Auto (6)", &mode, int(ShadingMode::Auto));
  if (mode != int(config_.mode)) setMode(ShadingMode(mode));
  bool subdiv = config_.mode == ShadingMode::Subdivision;
  if (!subdiv) ImGui::BeginDisabled();
  drawSubdivisionControls();
  if (!subdiv) ImGui::EndDisabled();
  if (!subdiv) {
    // culling also applies to Phong and Gouraud (in the rasteriser)
    configDirty_ |= ImGui::Checkbox("back-face culling", &config_.cullBackFaces);
  }
  bool blinn = config_.reflection == ReflectionModel::BlinnPhong;
  if (ImGui::Checkbox("Blinn-Phong", &blinn)) {
    config_.reflection = blinn ? ReflectionModel::BlinnPhong : ReflectionModel::Phong;
    configDirty_ = true;
  }
  ImGui::SameLine();
  configDirty_ |= ImGui::Checkbox("sRGB output", &config_.srgbOutput);
}

void App::drawSubdivisionControls() {
  if (config_.adaptive) ImGui::BeginDisabled();
  configDirty_ |= ImGui::SliderInt("level", &config_.level, 1, levelLimit());
  if (config_.adaptive) ImGui::EndDisabled();
  int pattern = int(config_.pattern);
  ImGui::RadioButton("native", &pattern, int(TessellationPattern::Native));
  ImGui::SameLine();
  ImGui::RadioButton("lattice (paper)", &pattern, int(TessellationPattern::Lattice));
  if (pattern != int(config_.pattern)) {
    config_.pattern = TessellationPattern(pattern);
    configDirty_ = true;
  }
  configDirty_ |= ImGui::Checkbox("adaptive (A)", &config_.adaptive);
  if (!config_.adaptive) ImGui::BeginDisabled();
  if (budgetOn_) ImGui::BeginDisabled();  // the budget drives it
  configDirty_ |= ImGui::SliderFloat("error target", &config_.errorTarget, 0.25f, 16.0f, "%.2f /255");
  if (budgetOn_) ImGui::EndDisabled();
  if (ImGui::Checkbox("frame budget", &budgetOn_) && budgetOn_) {
    FrameBudget::Settings s;
    s.budgetMs = double(budgetMs_);
    s.initialErrorTarget = config_.errorTarget;
    budget_ = FrameBudget(s);
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  ImGui::SliderFloat("ms", &budgetMs_, 2.0f, 200.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
  if (budgetOn_)
    ImGui::Text("target now %.2f /255, draw %.1f ms, %s", double(config_.errorTarget), drawMs_,
                budget_.settled() ? "settled" : "settling");
  configDirty_ |= ImGui::SliderInt("max level", &config_.maxLevel, 1, levelLimit());
  if (!config_.adaptive) ImGui::EndDisabled();
  configDirty_ |= ImGui::Checkbox("pre-culling", &config_.cullBackFaces);
  ImGui::SameLine();
  configDirty_ |= ImGui::Checkbox("pre-clipping", &config_.clip);
  configDirty_ |= ImGui::Checkbox("H-test", &config_.hTest);
  ImGui::SameLine();
  configDirty_ |= ImGui::Checkbox("recovery", &config_.recovery);
  configDirty_ |= ImGui::Checkbox("dual space", &config_.dualSpace);
  ImGui::SameLine();
  configDirty_ |= ImGui::Checkbox("conventional", &config_.conventional);
  configDirty_ |= ImGui::Checkbox("cluster tier", &config_.clusters);
}

void App::drawViewSection() {
  int view = int(view_);
  ImGui::RadioButton("shaded", &view, int(View::Shaded));
  ImGui::SameLine();
  ImGui::RadioButton("split (S)", &view, int(View::Split));
  ImGui::SameLine();
  ImGui::RadioButton("heatmap (E)", &view, int(View::Heatmap));
  if (view != int(view_)) {
    view_ = View(view);
    comparisonAge_ = 1000;
  }
  if (view_ == View::Split) ImGui::SliderFloat("divider", &split_, 0.05f, 0.95f, "%.2f");
  if (view_ == View::Heatmap) ImGui::SliderFloat("full scale", &heatScale_, 1.0f, 64.0f, "%.0f /255");
  ImGui::Checkbox("wireframe (W)", &config_.wireframe);
  if (ImGui::Checkbox("tint by path (C)", &config_.tintByPath)) configDirty_ = true;
  if (config_.tintByPath) ImGui::TextDisabled("Gouraud green, per pixel blue, subdivided red");
  if (config_.wireframe) {
    colourEdit("line colour", wireColour_);
    ImGui::SliderFloat("line opacity", &wireOpacity_, 0.1f, 1.0f);
  }
  colourEdit("background", background_);
}

void App::drawLightsSection() {
  int count = int(lights_.size());
  if (ImGui::SliderInt("count", &count, 0, kMaxLights)) {
    std::vector<Light> defaults = tools::defaultLights(scene_->scene, count);
    if (count < int(lights_.size())) lights_.resize(std::size_t(count));
    for (std::size_t i = lights_.size(); i < std::size_t(count); ++i) lights_.push_back(defaults[i]);
  }
  ImGui::Checkbox("animate (L)", &animateLights_);
  ImGui::SameLine();
  if (ImGui::SmallButton("reset lights")) resetLights(int(lights_.size()));
  ImGui::SliderFloat("speed", &lightSpeed_, -180, 180, "%.0f deg/s");
  float r = sceneRadius(scene_->scene);
  Vec3 centre = sceneCentre(scene_->scene);
  for (std::size_t i = 0; i < lights_.size(); ++i) {
    ImGui::PushID(int(i));
    char label[32];
    std::snprintf(label, sizeof label, "light %zu", i + 1);
    if (ImGui::TreeNode(label)) {
      editLight(lights_[i], centre, r);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
}

void App::drawMaterialSection() {
  ImGui::Checkbox("override shininess", &overrideShininess_);
  if (!overrideShininess_) ImGui::BeginDisabled();
  ImGui::SliderFloat("shininess", &material_.shininess, 1.0f, 1024.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
  if (!overrideShininess_) ImGui::EndDisabled();
  ImGui::Checkbox("override colours", &overrideColours_);
  if (!overrideColours_) ImGui::BeginDisabled();
  colourEdit("ambient", material_.ambient);
  colourEdit("diffuse", material_.diffuse);
  colourEdit("specular", material_.specular);
  if (!overrideColours_) ImGui::EndDisabled();
}

void App::drawSceneSection() {
  ImGui::TextWrapped("%s", scene_->source.c_str());
  ImGui::Text("%zu objects, %s triangles", scene_->scene.objects.size(), thousands(scene_->gpu.triangles).c_str());
  bool enter = ImGui::InputText("##path", pathBuffer_, sizeof pathBuffer_, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("open") || enter) pendingLoad_ = pathBuffer_;
  static int builtin = -1;
  std::vector<std::string> names = io::builtinSceneNames();
  std::string preview = "builtin scenes";
  if (ImGui::BeginCombo("##builtin", preview.c_str())) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (ImGui::Selectable(names[i].c_str(), builtin == int(i))) {
        builtin = int(i);
        pendingLoad_ = "builtin:" + names[i];
      }
    ImGui::EndCombo();
  }
  ImGui::TextDisabled("or drop a .gltf / .glb / .obj on the window");
  if (!warnings_.empty()) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "%s", warnings_.c_str());
}

void App::drawDisplaySection() {
  ImGui::Text("azimuth %.0f, elevation %.0f, distance %.2f", orbit_.azimuth, orbit_.elevation,
              orbit_.distance > 0 ? orbit_.distance : Orbit::frameDistance(scene_->scene, 1, 1));
  if (ImGui::Button("reset view (R)")) resetView();
  ImGui::SameLine();
  if (ImGui::Checkbox("vsync (V)", &vsync_)) glfwSwapInterval(vsync_ ? 1 : 0);
  ImGui::Checkbox("stats overlay", &showStats_);
  ImGui::SameLine();
  ImGui::Checkbox("panel in screenshots", &screenshotUi_);
  if (ImGui::Button("screenshot (P)")) screenshotRequested_ = true;
  if (!lastScreenshot_.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", lastScreenshot_.c_str());
  }
  if (config_.shaderDirectory.empty()) {
    ImGui::TextDisabled("shaders: embedded in the library");
  } else {
    ImGui::TextWrapped("shaders: %s", config_.shaderDirectory.c_str());
    ImGui::Checkbox("reload on change", &watchShaders_);
    ImGui::SameLine();
  }
  if (ImGui::Button("reload shaders (F5)")) reloadShaders();
}

}  // namespace fdphong::viewer
