// Camera matrices for Vulkan: right-handed view space looking down -Z, clip
// y down, depth in [0,1] with an infinite far plane when zfar = 0.
#pragma once

#include <string>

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

namespace vsl {

// The camera at `eye` looking at `target`, `up` made orthogonal to the view
// direction (pbrt's LookAt, Mitsuba's lookat); vertical field of view in
// radians, as glTF's yfov. Throws vsl::Error when eye == target or up is
// parallel to the view direction, or a value is not finite.
Camera look_at_camera(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up, float yfov);

// The camera every renderer uses: the scene's first, else the default view
// of its bounds.
Camera active_camera(const Scene& scene);

// "--look-at EX,EY,EZ,TX,TY,TZ,UX,UY,UZ --fov DEG": the flags that make
// `vsl render` reproduce this camera (target one unit ahead).
std::string camera_render_flags(const Camera& camera);

}  // namespace vsl
