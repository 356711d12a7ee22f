// Building small scenes in code for tests: quads (scene/builder.h) and
// look-at cameras.
#pragma once

#include <cstdint>

#include "scene/builder.h"
#include "scene/scene.h"

namespace vsl::test {

using vsl::add_quad;

// A camera at `position` looking at `target`, with `up` projected upright.
inline Camera look_at(glm::vec3 position, glm::vec3 target, glm::vec3 up, float yfov) {
  Camera cam;
  cam.position = position;
  cam.forward = glm::normalize(target - position);
  cam.up = glm::normalize(glm::cross(glm::cross(cam.forward, up), cam.forward));
  cam.yfov = yfov;
  return cam;
}

}  // namespace vsl::test
