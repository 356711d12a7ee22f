#include "scene/scene.h"

#include <cmath>

namespace vsl {

bool Scene::any_anisotropy() const {
  for (const Material& m : materials)
    if (m.anisotropic()) return true;
  return false;
}

bool Scene::any_texture() const {
  for (const Material& m : materials)
    if (m.base_color_texture >= 0) return true;
  return false;
}

std::vector<EmissiveTriangle> emissive_triangles(const Scene& scene) {
  std::vector<EmissiveTriangle> out;
  for (const Primitive& prim : scene.primitives) {
    const Material& m = scene.materials[prim.material];
    if (!m.emissive()) continue;
    for (std::uint32_t i = prim.first_index; i + 2 < prim.first_index + prim.index_count; i += 3) {
      const glm::vec3 a = scene.vertices[scene.indices[i]].position;
      const glm::vec3 b = scene.vertices[scene.indices[i + 1]].position;
      const glm::vec3 c = scene.vertices[scene.indices[i + 2]].position;
      const float area = 0.5f * glm::length(glm::cross(b - a, c - a));
      if (!(area > 0.0f)) continue;  // degenerate: emits nothing
      EmissiveTriangle t;
      t.triangle = i / 3;
      t.material = prim.material;
      t.area = area;
      t.power = float(M_PI) * area * m.emission * (m.double_sided ? 2.0f : 1.0f);
      out.push_back(t);
    }
  }
  return out;
}

Camera default_camera(const Bounds& bounds) {
  Camera cam;
  const glm::vec3 c = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
  const float r = bounds.empty() ? 1.0f : std::max(bounds.radius(), 1e-6f);
  // Distance at which the bounding sphere fits the vertical field of view.
  const float dist = r / std::sin(0.5f * cam.yfov);
  cam.position = c + glm::vec3(0.0f, 0.0f, dist);
  cam.forward = glm::vec3(0.0f, 0.0f, -1.0f);
  cam.up = glm::vec3(0.0f, 1.0f, 0.0f);
  cam.znear = std::max(1e-4f * dist, dist - 2.0f * r) * 0.5f;
  cam.zfar = 0.0f;
  return cam;
}

}  // namespace vsl
