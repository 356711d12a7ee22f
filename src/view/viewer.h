// `vsl view`: the interactive viewer's loop. Each frame either adds one
// independent full-quality render to the running mean (camera at rest) or
// shows a cheap preview (camera moving, or a setting changed this frame).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gpu/context.h"
#include "render/settings.h"
#include "scene/scene.h"

namespace vsl {

struct ViewerConfig {
  std::string scene_name;               // for titles, printed commands and screenshot names
  std::function<Scene()> load;          // loads (and reloads) the scene, camera flags applied
  RenderSettings render;                // --res is the window size
  float exposure = 0.0f;
  int frames = 0;                       // 0 = until the window closes
  std::string screenshot;               // written on exit when set
  std::string window_shot;              // PNG of the last frame's window, panel included (with frames)
  std::string camera_path;              // scripted actions, one per frame
  double budget = 0.0;                  // --budget: seconds of refinement at rest, the model's choice; 0 = off
  ContextOptions context;  // device and validation; the viewer adds its window's needs
};

struct ViewerResult {
  int frames = 0;
  int batches = 0;                 // renders in the final mean
  double last_preview_seconds = 0.0;
  double median_preview_seconds = 0.0;
  double median_batch_seconds = 0.0;
  double relative_error = -1.0;
  int validation_messages = 0;
  std::string budget_choice;       // the last accumulation's, with --budget
  struct Point {
    int batches;
    double seconds;         // since the accumulation last restarted
    double relative_error;  // estimated, of the mean
  };
  std::vector<Point> convergence;  // of the last accumulation, one point per batch
};

// The settings a moving camera renders with: a quarter of the resolution,
// at most 1000 lights, 16 rows and 8 columns (docs/viewer.md).
RenderSettings preview_settings(const RenderSettings& full);

ViewerResult run_viewer(const ViewerConfig& config);

}  // namespace vsl
