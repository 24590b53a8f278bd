// The viewer's overlays (ImGui windows that take no input): statistics, the heatmap legend, the
// split view's labels, the error banner and the help.
#include "app.hpp"
#include "ui_text.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace fdphong::viewer {
namespace {

ImU32 colourOf(Vec3 c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, 1.0f)); }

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

// What the overlay and the split view call a mode other than subdivision.
const char* modeLabel(ShadingMode mode) {
  switch (mode) {
    case ShadingMode::Phong: return "per-pixel Phong";
    case ShadingMode::Gouraud: return "Gouraud";
    case ShadingMode::Mixed: return "mixed (Phong where a highlight may be)";
    case ShadingMode::Quadratic: return "quadratic interpolation";
    case ShadingMode::Auto: return "auto (the cheapest per cluster)";
    case ShadingMode::Subdivision: break;
  }
  return "subdivision";
}

// The keys the help overlay lists.
struct KeyHelp {
  const char* keys;
  const char* what;
};
const KeyHelp kKeys[] = {
    {"1 / 2 / 3 / 4 / 5 / 6", "per-pixel Phong / Gouraud / subdivision / mixed / quadratic / auto"},
    {"Up / Down (+ / -)", "subdivision level"},
    {"A", "adaptive levels on / off"},
    {"W", "wireframe of the generated triangles"},
    {"C", "tint by path: Gouraud green, per pixel blue, subdivided red (auto's clusters)"},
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

}  // namespace

void App::drawStats() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  if (!beginOverlay("stats", ImVec2(vp->WorkPos.x + vp->WorkSize.x - 8, vp->WorkPos.y + 8), ImVec2(1, 0), 0.6f)) {
    ImGui::End();
    return;
  }
  const Stats& s = stats_;
  bool subdiv = config_.mode == ShadingMode::Subdivision;
  if (subdiv)
    ImGui::Text("%s, %s%s",
                config_.adaptive ? "subdiv adaptive" : ("subdiv level " + std::to_string(config_.level)).c_str(),
                patternName(config_.pattern), config_.conventional ? ", conventional" : "");
  else
    ImGui::Text("%s", modeLabel(config_.mode));
  ImGui::Text("frame %.2f ms (%.0f fps)  draw %.2f ms CPU", cpuFrameMs_, cpuFrameMs_ > 0 ? 1000.0 / cpuFrameMs_ : 0.0,
              drawMs_);
  if (gpuMs_ >= 0)
    ImGui::Text("GPU %.2f ms (timer query)", gpuMs_);
  else
    ImGui::Text("GPU time not measured");
  if (subdiv && config_.clusters)
    ImGui::Text("clusters culled %s, plain %s, patch %s", thousands(s.clustersCulled).c_str(),
                thousands(s.clustersPlain).c_str(), thousands(s.clustersPatch).c_str());
  if (config_.mode == ShadingMode::Auto && config_.clusters)
    ImGui::Text("clusters culled %s, Gouraud %s, per pixel %s, subdivided %s", thousands(s.clustersCulled).c_str(),
                thousands(s.clustersGouraud).c_str(), thousands(s.clustersPhong).c_str(),
                thousands(s.clustersSubdiv).c_str());
  if (config_.mode == ShadingMode::Mixed) {
    if (config_.clusters)
      ImGui::Text("clusters culled %s, Gouraud %s, tested %s", thousands(s.clustersCulled).c_str(),
                  thousands(s.clustersPlain).c_str(), thousands(s.clustersPatch).c_str());
    ImGui::Text("triangles per pixel %s, per vertex %s", thousands(s.trianglesPerPixel).c_str(),
                thousands(s.trianglesPerVertex).c_str());
  }
  ImGui::Text(subdiv ? "patches %s submitted" : "triangles %s submitted", thousands(s.patches).c_str());
  if (subdiv && s.patchCountsMeasured) {
    ImGui::Text("  culled %s (back %s, frustum %s)",
                thousands(s.patchesCulledBackFace + s.patchesCulledFrustum).c_str(),
                thousands(s.patchesCulledBackFace).c_str(), thousands(s.patchesCulledFrustum).c_str());
    ImGui::Text("  whole %s, subdivided %s", thousands(s.patchesWhole).c_str(), thousands(s.patchesSubdivided).c_str());
  }
  ImGui::Text("triangles generated %s (%s draw calls, %s ranges)", thousands(s.primitivesGenerated).c_str(),
              thousands(s.drawCalls).c_str(), thousands(s.drawRanges).c_str());
  if (comparison_ && view_ != View::Shaded)
    ImGui::Text("vs Phong: PSNR %.1f dB, max %d, >2: %ld px", comparison_->psnr >= 999 ? 999.0 : comparison_->psnr,
                comparison_->maxError, comparison_->pixelsOver2);
  if (!frameHistory_.empty()) {
    std::vector<float> h(frameHistory_.begin(), frameHistory_.end());
    ImGui::PlotLines("##frames", h.data(), int(h.size()), 0, nullptr, 0.0f, FLT_MAX,
                     ImVec2(0, 30 * ImGui::GetFontSize() / 13.0f));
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
    std::snprintf(label, sizeof label, i == kHeatStops - 1 ? "%.0f+" : "%.0f",
                  double(heatScale_) * i / (kHeatStops - 1));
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
                      : config_.adaptive                       ? "subdivision, adaptive"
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
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y - 12),
                          ImGuiCond_Always, ImVec2(0.5f, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(200 * scale, 0),
                                      ImVec2(std::min(vp->WorkSize.x - 24, 640 * scale), FLT_MAX));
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
  ImGuiWindowFlags flags =
      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse;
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
