// The viewer's ImGui panel: every render parameter a user tunes live, the
// exposure, the last frame's stage timings, and the accumulation's state.
#pragma once

#include <string>

#include "render/settings.h"

namespace vsl {

struct PanelInfo {
  const RenderStats* stats = nullptr;  // the last frame's
  double frame_seconds = 0.0;
  int batches = 0;               // renders in the mean
  double relative_error = -1.0;  // of the mean; < 0 unknown
  bool preview = false;
  int width = 0, height = 0;     // of the shown image
  std::string device;
  std::string message;           // the last reload error, or a screenshot path
  std::string budget_choice;     // what --budget chose for this accumulation
};

// Returns true when a setting changed (the accumulation restarts).
// budget: seconds of refinement at rest (0 = no limit, the method as set).
bool draw_panel(RenderSettings& settings, float& exposure, float& budget, const PanelInfo& info);

}  // namespace vsl
