// The pixels of a test image that see the plane z = 0 from above, for tests
// that hold a render against a per-pixel evaluation on that plane.
#pragma once

#include <cmath>
#include <limits>

#include <glm/glm.hpp>

#include "scene/camera.h"

namespace vsl::test {

// Calls fn(px, py, x, d) for each pixel whose centre's ray (direction d)
// meets z = 0 at x with |x.x|, |x.y| <= half_extent.
template <class F>
void for_each_plane_pixel(const Camera& cam, int width, int height, F&& fn,
                          float half_extent = std::numeric_limits<float>::infinity()) {
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      glm::vec3 o, d;
      camera_ray(cam, width, height, px + 0.5f, py + 0.5f, o, d);
      if (d.z >= 0.0f) continue;
      const glm::vec3 x = o - d * (o.z / d.z);
      if (std::abs(x.x) > half_extent || std::abs(x.y) > half_extent) continue;
      fn(px, py, x, d);
    }
}

}  // namespace vsl::test
