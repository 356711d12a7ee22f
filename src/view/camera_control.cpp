#include "view/camera_control.h"

#include <algorithm>
#include <cmath>


namespace vsl {

namespace {
constexpr float kMaxPitch = 1.5533f;  // 89 degrees: the view never flips over the pole
}

CameraControl::CameraControl(const Camera& home, const Bounds& bounds) : home_(home) {
  centre_ = 0.5f * (bounds.lo + bounds.hi);
  size_ = std::max(glm::length(bounds.hi - bounds.lo), 1e-6f);
  // Orbit about glTF's +Y up, as viewers do; a camera looking straight
  // along Y orbits about its own up instead.
  up_ = std::abs(glm::dot(glm::normalize(home.forward), glm::vec3(0, 1, 0))) < 0.999f ? glm::vec3(0, 1, 0)
                                                                                      : glm::normalize(home.up);
  // Any unit vector orthogonal to up completes the frame.
  const glm::vec3 a = std::abs(up_.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  x_ = glm::normalize(glm::cross(a, up_));
  z_ = glm::cross(x_, up_);
  set_from(home);
}

void CameraControl::set_from(const Camera& c) {
  const glm::vec3 f = glm::normalize(c.forward);
  // Orbit about the point on the view ray nearest the scene's centre.
  distance_ = std::max(glm::dot(centre_ - c.position, f), 0.05f * size_);
  target_ = c.position + f * distance_;
  const glm::vec3 d = -f;  // target -> eye
  pitch_ = std::clamp(std::asin(std::clamp(glm::dot(d, up_), -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
  yaw_ = std::atan2(glm::dot(d, x_), glm::dot(d, z_));
}

glm::vec3 CameraControl::offset_dir() const {
  return std::cos(pitch_) * (std::cos(yaw_) * z_ + std::sin(yaw_) * x_) + std::sin(pitch_) * up_;
}

void CameraControl::orbit(float yaw, float pitch) {
  at_home_ = false;
  yaw_ += yaw;
  pitch_ = std::clamp(pitch_ + pitch, -kMaxPitch, kMaxPitch);
}

void CameraControl::pan(float dx, float dy) {
  const Camera c = camera();
  at_home_ = false;
  const glm::vec3 r = glm::normalize(glm::cross(c.forward, c.up));
  const float h = 2.0f * distance_ * std::tan(0.5f * c.yfov);  // view height at the target
  target_ += (-r * dx - c.up * dy) * h;
}

void CameraControl::zoom(float steps) {
  at_home_ = false;
  distance_ = std::clamp(distance_ * std::pow(0.9f, steps), 1e-4f * size_, 100.0f * size_);
}

void CameraControl::fly(const glm::vec3& local) {
  const Camera c = camera();
  at_home_ = false;
  const glm::vec3 r = glm::normalize(glm::cross(c.forward, c.up));
  target_ += r * local.x + c.up * local.y + c.forward * local.z;
}

void CameraControl::reset() {
  set_from(home_);
  at_home_ = true;
}

Camera CameraControl::camera() const {
  if (at_home_) return home_;  // exactly, roll included
  Camera c = home_;
  const glm::vec3 d = offset_dir();
  c.position = target_ + d * distance_;
  c.forward = -d;
  c.up = glm::normalize(up_ - glm::dot(up_, c.forward) * c.forward);
  c.from_file = false;
  return c;
}

}  // namespace vsl
