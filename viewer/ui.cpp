// The ImGui side of the viewer: panel, stats overlay, help, error banner, heatmap legend.
#include "app.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace fdphong::viewer {
namespace {

ImU32 colourOf(Vec3 c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, 1.0f)); }

bool colourEdit(const char* label, Vec3& c) {
  float v[3] = {c.x, c.y, c.z};
  if (!ImGui::ColorEdit3(label, v, ImGuiColorEditFlags_Float)) return false;
  c = {v[0], v[1], v[2]};
  return true;
}

std::string thousands(std::uint64_t n) {
  std::string s = std::to_string(n);
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
  return s;
}

// A window pinned at `position` (`pivot` as in SetNextWindowPos) that takes no input: the stats
// overlay and the heatmap legend. ImGui::End() follows whatever it returns.
bool beginOverlay(const char* name, ImVec2 position, ImVec2 pivot, float alpha) {
  ImGui::SetNextWindowPos(position, ImGuiCond_Always, pivot);
  ImGui::SetNextWindowBgAlpha(alpha);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoInputs;
  return ImGui::Begin(name, nullptr, flags);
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

struct KeyHelp {
  const char* keys;
  const char* what;
};
const KeyHelp kKeys[] = {
    {"1 / 2 / 3 / 4 / 5", "per-pixel Phong / Gouraud / subdivision / mixed / quadratic"},
    {"Up / Down (+ / -)", "subdivision level"},
    {"A", "adaptive levels on / off"},
    {"W", "wireframe of the generated triangles"},
    {"E", "error heatmap against per-pixel Phong"},
    {"S", "split screen: Phong | current"},
    {"L", "animate the lights"},
    {"left drag", "orbit"},
    {"right drag, shift + left drag", "pan"},
    {"wheel", "zoom"},
    {"R", "reset the view"},
    {"P", "screenshot (PNG in the screenshot folder)"},
    {"V", "vsync on / off"},
    {"F5", "reload the shaders (also automatic when shaders/ changes)"},
    {"Tab", "panel on / off"},
    {"H, F1", "this help"},
    {"Esc, Q", "quit (Esc first closes the help)"},
    {"drop a file", "open a .gltf / .glb / .obj model"},
};

// What the overlay and the split view call a mode other than subdivision.
const char* modeLabel(ShadingMode mode) {
  switch (mode) {
    case ShadingMode::Phong: return "per-pixel Phong";
    case ShadingMode::Gouraud: return "Gouraud";
    case ShadingMode::Mixed: return "mixed (Phong where a highlight may be)";
    case ShadingMode::Quadratic: return "quadratic interpolation";
    case ShadingMode::Subdivision: break;
  }
  return "subdivision";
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

void App::drawStats() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  if (!beginOverlay("stats", ImVec2(vp->WorkPos.x + vp->WorkSize.x - 8, vp->WorkPos.y + 8), ImVec2(1, 0), 0.6f)) {
    ImGui::End();
    return;
  }
  const Stats& s = stats_;
  bool subdiv = config_.mode == ShadingMode::Subdivision;
  if (subdiv)
    ImGui::Text("%s, %s%s", config_.adaptive ? "subdiv adaptive" : ("subdiv level " + std::to_string(config_.level)).c_str(),
                patternName(config_.pattern), config_.conventional ? ", conventional" : "");
  else
    ImGui::Text("%s", modeLabel(config_.mode));
  ImGui::Text("frame %.2f ms (%.0f fps)  draw %.2f ms CPU", cpuFrameMs_, cpuFrameMs_ > 0 ? 1000.0 / cpuFrameMs_ : 0.0, drawMs_);
  if (gpuMs_ >= 0) ImGui::Text("GPU %.2f ms (timer query)", gpuMs_);
  else ImGui::Text("GPU time not measured");
  if (subdiv && config_.clusters)
    ImGui::Text("clusters culled %s, plain %s, patch %s", thousands(s.clustersCulled).c_str(),
                thousands(s.clustersPlain).c_str(), thousands(s.clustersPatch).c_str());
  if (config_.mode == ShadingMode::Mixed) {
    if (config_.clusters)
      ImGui::Text("clusters culled %s, Gouraud %s, tested %s", thousands(s.clustersCulled).c_str(),
                  thousands(s.clustersPlain).c_str(), thousands(s.clustersPatch).c_str());
    ImGui::Text("triangles per pixel %s, per vertex %s", thousands(s.trianglesPerPixel).c_str(),
                thousands(s.trianglesPerVertex).c_str());
  }
  ImGui::Text(subdiv ? "patches %s submitted" : "triangles %s submitted", thousands(s.patches).c_str());
  if (subdiv && s.patchCountsMeasured) {
    ImGui::Text("  culled %s (back %s, frustum %s)", thousands(s.patchesCulledBackFace + s.patchesCulledFrustum).c_str(),
                thousands(s.patchesCulledBackFace).c_str(), thousands(s.patchesCulledFrustum).c_str());
    ImGui::Text("  whole %s, subdivided %s", thousands(s.patchesWhole).c_str(), thousands(s.patchesSubdivided).c_str());
  }
  ImGui::Text("triangles generated %s (%s draw calls)", thousands(s.primitivesGenerated).c_str(),
              thousands(s.drawCalls).c_str());
  if (comparison_ && view_ != View::Shaded)
    ImGui::Text("vs Phong: PSNR %.1f dB, max %d, >2: %ld px", comparison_->psnr >= 999 ? 999.0 : comparison_->psnr,
                comparison_->maxError, comparison_->pixelsOver2);
  if (!frameHistory_.empty()) {
    std::vector<float> h(frameHistory_.begin(), frameHistory_.end());
    ImGui::PlotLines("##frames", h.data(), int(h.size()), 0, nullptr, 0.0f, FLT_MAX, ImVec2(0, 30 * ImGui::GetFontSize() / 13.0f));
  }
  ImGui::TextDisabled("%s", rendererName_.c_str());
  ImGui::TextDisabled("GL %s", glVersion_.c_str());
  ImGui::End();
}

void App::drawLegend(int, int) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  float scale = ImGui::GetFontSize() / 13.0f;
  ImVec2 corner(vp->WorkPos.x + vp->WorkSize.x - 8, vp->WorkPos.y + vp->WorkSize.y - 8);
  if (!beginOverlay("legend", corner, ImVec2(1, 1), 0.7f)) {
    ImGui::End();
    return;
  }
  ImGui::Text("error against per-pixel Phong");
  ImGui::TextDisabled("largest channel difference, 1/255 units");
  float w = 260 * scale, h = 14 * scale;
  ImVec2 p = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const auto& stops = heatStops();
  for (int i = 0; i + 1 < kHeatStops; ++i) {
    float x0 = p.x + w * float(i) / float(kHeatStops - 1), x1 = p.x + w * float(i + 1) / float(kHeatStops - 1);
    ImU32 a = colourOf(stops[std::size_t(i)]), b = colourOf(stops[std::size_t(i + 1)]);
    draw->AddRectFilledMultiColor(ImVec2(x0, p.y), ImVec2(x1, p.y + h), a, b, b, a);
  }
  draw->AddRect(p, ImVec2(p.x + w, p.y + h), IM_COL32(200, 200, 200, 255));
  ImGui::Dummy(ImVec2(w, h));
  char label[32];
  for (int i = 0; i < kHeatStops; ++i) {
    std::snprintf(label, sizeof label, i == kHeatStops - 1 ? "%.0f+" : "%.0f", double(heatScale_) * i / (kHeatStops - 1));
    float tw = ImGui::CalcTextSize(label).x;
    float x = w * float(i) / float(kHeatStops - 1) - (i == 0 ? 0 : i == kHeatStops - 1 ? tw : tw * 0.5f);
    if (i > 0) ImGui::SameLine(x + ImGui::GetStyle().WindowPadding.x);
    ImGui::TextUnformatted(label);
  }
  ImGui::TextDisabled("red also: covered in one image only");
  ImGui::End();
}

void App::drawSplitLabels(int fbWidth, int) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  float ratio = ImGui::GetIO().DisplayFramebufferScale.x > 0 ? ImGui::GetIO().DisplayFramebufferScale.x : 1.0f;
  float x = std::round(split_ * float(fbWidth)) / ratio + vp->WorkPos.x;
  float y = vp->WorkPos.y + vp->WorkSize.y - ImGui::GetFontSize() * 2.0f;
  const char* left = "per-pixel Phong";
  std::string right = config_.mode != ShadingMode::Subdivision ? modeLabel(config_.mode)
                      : config_.adaptive ? "subdivision, adaptive"
                                         : "subdivision, level " + std::to_string(config_.level);
  float lw = ImGui::CalcTextSize(left).x;
  auto label = [&](float at, const char* text) {
    ImVec2 size = ImGui::CalcTextSize(text);
    draw->AddRectFilled(ImVec2(at - 4, y - 2), ImVec2(at + size.x + 4, y + size.y + 2), IM_COL32(0, 0, 0, 160), 3.0f);
    draw->AddText(ImVec2(at, y), IM_COL32(255, 255, 255, 255), text);
  };
  label(x - lw - 12, left);
  label(x + 12, right.c_str());
}

void App::drawBanner() {
  // Load errors until dismissed; shader and draw errors while they last (a reload that works ends them).
  std::string text = loadError_;
  for (const std::string* e : {&renderError_, &drawError_}) {
    if (e->empty() || text.find(*e) != std::string::npos) continue;
    text += (text.empty() ? "" : "\n") + *e;
  }
  while (!text.empty() && text.back() == '\n') text.pop_back();
  if (text.empty()) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  float scale = ImGui::GetFontSize() / 13.0f;
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y - 12), ImGuiCond_Always,
                          ImVec2(0.5f, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(200 * scale, 0), ImVec2(std::min(vp->WorkSize.x - 24, 640 * scale), FLT_MAX));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.45f, 0.06f, 0.06f, 0.92f));
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                           ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("error", nullptr, flags)) {
    ImGui::PushTextWrapPos(std::min(vp->WorkSize.x - 40, 620 * scale));
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    if (!loadError_.empty() && ImGui::Button("dismiss")) loadError_.clear();
  }
  ImGui::End();
  ImGui::PopStyleColor();
}

void App::drawHelp() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f),
                          ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse;
  if (ImGui::Begin("Keys (H closes)", &showHelp_, flags)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const KeyHelp& k : kKeys) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.4f, 1), "%s", k.keys);
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(k.what);
      }
      ImGui::EndTable();
    }
    ImGui::TextDisabled("Screenshots go to %s", options_.screenshotDir.c_str());
  }
  ImGui::End();
}

}  // namespace fdphong::viewer
