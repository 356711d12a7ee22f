#include "scene/camera.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace vsl {

glm::mat4 camera_view_proj(const Camera& cam, int width, int height, glm::vec2 jitter) {
  const glm::vec3 f = glm::normalize(cam.forward);
  const glm::vec3 r = glm::normalize(glm::cross(f, cam.up));
  const glm::vec3 u = glm::cross(r, f);
  glm::mat4 view(1.0f);
  view[0] = glm::vec4(r.x, u.x, -f.x, 0.0f);
  view[1] = glm::vec4(r.y, u.y, -f.y, 0.0f);
  view[2] = glm::vec4(r.z, u.z, -f.z, 0.0f);
  view[3] = glm::vec4(-glm::dot(r, cam.position), -glm::dot(u, cam.position),
                      glm::dot(f, cam.position), 1.0f);

  const float aspect = float(width) / float(height);
  const float t = 1.0f / std::tan(0.5f * cam.yfov);
  const float n = cam.znear;
  glm::mat4 proj(0.0f);
  proj[0][0] = t / aspect;
  proj[1][1] = -t;  // Vulkan clip space has y down
  proj[2][3] = -1.0f;
  if (cam.zfar > 0.0f) {
    const float fz = cam.zfar;
    proj[2][2] = -fz / (fz - n);
    proj[3][2] = -fz * n / (fz - n);
  } else {
    proj[2][2] = -1.0f;  // depth = 1 - n / z_view: 0 at the near plane, 1 at infinity
    proj[3][2] = -n;
  }
  // Shift so that the pixel's sample point lands where the rasterizer
  // samples (the pixel centre): NDC offset times w = -z_view.
  proj[2][0] += 2.0f * (jitter.x - 0.5f) / float(width);
  proj[2][1] += 2.0f * (jitter.y - 0.5f) / float(height);
  return proj * view;
}

void camera_ray(const Camera& cam, int width, int height, float px, float py, glm::vec3& origin,
                glm::vec3& direction) {
  const glm::vec3 f = glm::normalize(cam.forward);
  const glm::vec3 r = glm::normalize(glm::cross(f, cam.up));
  const glm::vec3 u = glm::cross(r, f);
  const float aspect = float(width) / float(height);
  const float t = std::tan(0.5f * cam.yfov);
  const float sx = (2.0f * px / float(width) - 1.0f) * t * aspect;
  const float sy = (1.0f - 2.0f * py / float(height)) * t;
  origin = cam.position;
  direction = glm::normalize(f + sx * r + sy * u);
}

}  // namespace vsl

namespace vsl {

Camera look_at_camera(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up, float yfov) {
  const auto finite = [](const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (!finite(eye) || !finite(target) || !finite(up) || !std::isfinite(yfov))
    fail("camera: non-finite position, target, up or field of view");
  if (!(yfov > 0.0f && yfov < 3.14159f)) fail("camera: field of view must lie in (0, 180) degrees");
  const glm::vec3 d = target - eye;
  const float len = glm::length(d);
  if (!(len > 1e-20f)) fail("camera: the eye and the target are the same point");
  Camera c;
  c.name = "look-at";
  c.position = eye;
  c.forward = d / len;
  const glm::vec3 u = up - glm::dot(up, c.forward) * c.forward;
  if (!(glm::length(u) > 1e-6f * glm::length(up))) fail("camera: up is parallel to the view direction");
  c.up = glm::normalize(u);
  c.yfov = yfov;
  return c;
}

std::string camera_render_flags(const Camera& c) {
  const glm::vec3 t = c.position + c.forward;
  char buf[512];
  std::snprintf(buf, sizeof buf, "--look-at %.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g --fov %.9g", c.position.x,
                c.position.y, c.position.z, t.x, t.y, t.z, c.up.x, c.up.y, c.up.z, double(c.yfov) * 180.0 / M_PI);
  return buf;
}

Camera active_camera(const Scene& scene) {
  return scene.cameras.empty() ? default_camera(scene.bounds) : scene.cameras[0];
}

}  // namespace vsl
