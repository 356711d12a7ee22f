// Camera matrices for Vulkan: right-handed view space looking down -Z, clip
// y down, depth in [0,1] with an infinite far plane when zfar = 0.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vsl {

// `jitter` in [0,1)^2 is where inside each pixel this sample lies (0.5 =
// the centre, which is where the rasterizer samples).
glm::mat4 camera_view_proj(const Camera& cam, int width, int height, glm::vec2 jitter);

// The primary ray through image point (px, py) in pixels (0,0 = top left
// corner): the same mapping as camera_view_proj, for CPU renderers and tests.
void camera_ray(const Camera& cam, int width, int height, float px, float py, glm::vec3& origin,
                glm::vec3& direction);

}  // namespace vsl
