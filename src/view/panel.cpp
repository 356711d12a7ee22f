#include "view/panel.h"

#include <imgui.h>

namespace vsl {

namespace {

bool slider_count(const char* label, int& v, int lo, int hi) {
  return ImGui::SliderInt(label, &v, lo, hi, "%d", ImGuiSliderFlags_Logarithmic);
}

}  // namespace

bool draw_panel(RenderSettings& s, float& exposure, float& budget, const PanelInfo& info) {
  bool changed = false;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("vsl", nullptr, ImGuiWindowFlags_AlwaysAutoResize);

  const char* methods[] = {"vsl", "vpl", "vpl-clamped", "direct", "pt"};
  const Method values[] = {Method::Vsl, Method::Vpl, Method::VplClamped, Method::Direct, Method::Pt};
  int current = 0;
  for (int i = 0; i < 5; ++i)
    if (values[i] == s.method) current = i;
  if (ImGui::Combo("method", &current, methods, 5)) s.method = values[current], changed = true;

  const bool many = s.method == Method::Vsl || s.method == Method::Vpl || s.method == Method::VplClamped;
  if (many) {
    int lights = int(s.lights);
    if (slider_count("lights", lights, 1, 1000000)) s.lights = std::uint64_t(lights), changed = true;
    changed |= slider_count("rows", s.rows, 1, 4096);
    changed |= slider_count("columns", s.cols, 1, 10000);
    changed |= ImGui::SliderInt("radius k", &s.radius_k, 1, 64);
    changed |= ImGui::SliderFloat("radius scale", &s.radius_scale, 0.05f, 16.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    if (s.method == Method::Vsl) {
      changed |= ImGui::SliderFloat("VSL samples", &s.vsl_samples, 0.1f, 16.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
      // Radius reduction per batch while at rest (render/progressive.h); 1 keeps it.
      changed |= ImGui::SliderFloat("radius alpha", &s.radius_alpha, 0.05f, 1.0f, "%.2f");
    }
    if (s.method == Method::VplClamped)
      changed |= ImGui::SliderFloat("clamp", &s.clamp, 1e-4f, 10.0f, "%.4f", ImGuiSliderFlags_Logarithmic);
    int res = s.light_shadow_resolution;
    if (slider_count("shadow res", res, 16, 2048)) s.light_shadow_resolution = res, changed = true;
  } else if (s.method == Method::Direct) {
    changed |= slider_count("area samples", s.area_samples, 0, 1024);
    changed |= slider_count("shadow res", s.shadow_resolution, 16, 4096);
  }
  if (s.method != Method::Direct) changed |= ImGui::Checkbox("indirect only", &s.indirect_only);
  ImGui::SliderFloat("exposure", &exposure, -10.0f, 10.0f, "%.1f EV");  // display only: no restart
  // The model chooses the method and its settings for this many seconds at rest (render/budget.h).
  changed |= ImGui::SliderFloat("budget (s)", &budget, 0.0f, 600.0f, budget > 0.0f ? "%.0f" : "off",
                                ImGuiSliderFlags_Logarithmic);
  if (budget > 0.0f && !info.budget_choice.empty()) ImGui::TextWrapped("%s", info.budget_choice.c_str());

  ImGui::Separator();
  ImGui::Text("%s  %dx%d%s", info.device.c_str(), info.width, info.height, info.preview ? "  (preview)" : "");
  ImGui::Text("frame %.1f ms", info.frame_seconds * 1e3);
  if (info.stats) {
    for (const auto& [name, t] : info.stats->stage_seconds) ImGui::Text("  gpu %-12s %8.2f ms", name.c_str(), t * 1e3);
    for (const auto& [name, t] : info.stats->host_seconds) ImGui::Text("  cpu %-12s %8.2f ms", name.c_str(), t * 1e3);
  }
  ImGui::Text("batches %d", info.batches);
  if (info.relative_error >= 0.0) ImGui::Text("est. relative error %.2f %%", 100.0 * info.relative_error);
  if (!info.message.empty()) ImGui::TextWrapped("%s", info.message.c_str());
  ImGui::TextDisabled("R reset  C print camera  F12 screenshot  F5 reload");
  ImGui::End();
  return changed;
}

}  // namespace vsl
