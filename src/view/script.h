// A scripted camera path for tests and demos: one action per frame, read
// from a text file ('#' starts a comment):
//   orbit DX DY     degrees of yaw and pitch
//   pan DX DY       view heights at the target
//   zoom STEPS      10 % closer per step
//   fly X Y Z       right, up, forward in scene units
//   reset           back to the scene's camera
//   resize W H      the window's new size
//   rest            nothing (the image refines)
//   print           print the view as a `vsl render` command (the C key)
#pragma once

#include <string>
#include <vector>

namespace vsl {

struct ScriptAction {
  enum class Kind { Orbit, Pan, Zoom, Fly, Reset, Resize, Rest, Print } kind = Kind::Rest;
  float v[3] = {0, 0, 0};
};

// Throws vsl::Error "FILE:LINE: ..." for an unknown action or a bad number.
std::vector<ScriptAction> read_script(const std::string& path);

}  // namespace vsl
