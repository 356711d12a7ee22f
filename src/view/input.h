// The viewer's input each frame: a scripted action (one per frame, first),
// then the mouse (orbit, pan, zoom) and keys (WASD QE fly, edge-triggered
// commands), applied to the camera control. What the loop must act on comes
// back as events.
#pragma once

#include <vector>

#include "view/camera_control.h"
#include "view/script.h"
#include "view/window.h"

namespace vsl {

struct InputEvents {
  bool moved = false;       // the camera changed: restart, show a preview
  bool print = false;       // print the view as a render command
  bool screenshot = false;  // F12
  bool reload = false;      // F5
};

class Input {
 public:
  explicit Input(Window& window);
  // `frame` selects the scripted action; `dt` (seconds) scales flying;
  // gui_mouse / gui_keyboard: ImGui owns that device this frame.
  InputEvents update(CameraControl& camera, const std::vector<ScriptAction>& script, int frame, double dt,
                     bool gui_mouse, bool gui_keyboard);

 private:
  bool pressed(int key);  // true once per press
  Window& window_;
  double last_x_ = 0.0, last_y_ = 0.0;
  std::vector<bool> down_;
};

}  // namespace vsl
