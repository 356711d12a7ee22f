#include "view/input.h"

#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace vsl {

Input::Input(Window& window) : window_(window), down_(GLFW_KEY_LAST + 1, false) {
  glfwGetCursorPos(window.handle(), &last_x_, &last_y_);
}

bool Input::pressed(int key) {
  const bool now = glfwGetKey(window_.handle(), key) == GLFW_PRESS;
  const bool edge = now && !down_[std::size_t(key)];
  down_[std::size_t(key)] = now;
  return edge;
}

InputEvents Input::update(CameraControl& camera, const std::vector<ScriptAction>& script, int frame, double dt,
                          bool gui_mouse, bool gui_keyboard) {
  InputEvents ev;
  GLFWwindow* w = window_.handle();
  if (frame >= 0 && std::size_t(frame) < script.size()) {
    const ScriptAction& a = script[std::size_t(frame)];
    using K = ScriptAction::Kind;
    constexpr float kDeg = float(M_PI / 180.0);
    switch (a.kind) {
      case K::Orbit: camera.orbit(a.v[0] * kDeg, a.v[1] * kDeg), ev.moved = true; break;
      case K::Pan: camera.pan(a.v[0], a.v[1]), ev.moved = true; break;
      case K::Zoom: camera.zoom(a.v[0]), ev.moved = true; break;
      case K::Fly: camera.fly({a.v[0], a.v[1], a.v[2]}), ev.moved = true; break;
      case K::Reset: camera.reset(), ev.moved = true; break;
      case K::Resize: window_.resize(int(a.v[0]), int(a.v[1])); break;
      case K::Rest: break;
      case K::Print: ev.print = true; break;
    }
  }
  int fb_w = 0, fb_h = 0;
  window_.framebuffer_size(fb_w, fb_h);
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(w, &x, &y);
  const float dx = float(x - last_x_), dy = float(y - last_y_);
  last_x_ = x, last_y_ = y;
  const float scroll = window_.take_scroll();
  if (!gui_mouse && fb_h > 0) {
    const bool dragged = dx != 0.0f || dy != 0.0f;
    if (dragged && glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS)
      camera.orbit(-dx * 0.005f, dy * 0.005f), ev.moved = true;
    if (dragged && (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                    glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS))
      camera.pan(dx / float(fb_h), -dy / float(fb_h)), ev.moved = true;
    if (scroll != 0.0f) camera.zoom(scroll), ev.moved = true;
  }
  if (gui_keyboard) return ev;
  // Half the scene per second, whatever the frame rate (within reason).
  const float step = camera.scene_size() * 0.5f * float(std::clamp(dt, 0.01, 0.1));
  glm::vec3 fly(0.0f);
  const auto held = [&](int key) { return glfwGetKey(w, key) == GLFW_PRESS; };
  if (held(GLFW_KEY_W)) fly.z += step;
  if (held(GLFW_KEY_S)) fly.z -= step;
  if (held(GLFW_KEY_D)) fly.x += step;
  if (held(GLFW_KEY_A)) fly.x -= step;
  if (held(GLFW_KEY_E)) fly.y += step;
  if (held(GLFW_KEY_Q)) fly.y -= step;
  if (fly != glm::vec3(0.0f)) camera.fly(fly), ev.moved = true;
  if (pressed(GLFW_KEY_R)) camera.reset(), ev.moved = true;
  if (pressed(GLFW_KEY_C)) ev.print = true;
  if (pressed(GLFW_KEY_F12)) ev.screenshot = true;
  if (pressed(GLFW_KEY_F5)) ev.reload = true;
  if (pressed(GLFW_KEY_ESCAPE)) window_.request_close();
  return ev;
}

}  // namespace vsl
