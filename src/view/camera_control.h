// The viewer's camera: orbit about a target, pan, zoom, and WASD fly, kept
// as (target, distance, yaw, pitch) about the world's +Y. The home view is
// the scene camera exactly; the first move drops any roll it had.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vsl {

class CameraControl {
 public:
  CameraControl(const Camera& home, const Bounds& bounds);

  void orbit(float yaw_radians, float pitch_radians);
  void pan(float dx, float dy);       // in view heights at the target distance; +x right, +y up
  void zoom(float steps);             // each step brings the eye 10 % closer to the target
  void fly(const glm::vec3& local);   // right, up, forward in scene units; moves eye and target
  void reset();

  Camera camera() const;
  float scene_size() const { return size_; }

 private:
  void set_from(const Camera& c);
  glm::vec3 offset_dir() const;  // unit vector from the target to the eye

  Camera home_;
  glm::vec3 centre_{0.0f};
  float size_ = 1.0f;
  glm::vec3 up_{0, 1, 0}, x_{1, 0, 0}, z_{0, 0, 1};  // orbit frame
  glm::vec3 target_{0.0f};
  float distance_ = 1.0f, yaw_ = 0.0f, pitch_ = 0.0f;
  bool at_home_ = true;
};

}  // namespace vsl
