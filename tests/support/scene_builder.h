// Building small scenes in code for tests: quads and look-at cameras.
#pragma once

#include <cstdint>

#include "scene/scene.h"

namespace vsl::test {

// A quad of two counter-clockwise triangles (0,1,2), (0,2,3), one normal.
inline void add_quad(Scene& s, const glm::vec3 (&corners)[4], glm::vec3 normal, int material) {
  const auto base = std::uint32_t(s.vertices.size());
  for (const glm::vec3& p : corners) {
    Vertex v;
    v.position = p;
    v.normal = normal;
    s.vertices.push_back(v);
    s.bounds.extend(p);
  }
  s.primitives.push_back({std::uint32_t(s.indices.size()), 6, material});
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(base + i);
}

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
