#include "render/columns.h"

#include <algorithm>

namespace vsl {

GpuLight shadow_entry(const shader::VslLight& L, const Scene& scene, float weight, std::uint32_t index) {
  GpuLight g{};
  const float R = std::max(scene.bounds.radius(), 1e-6f);
  const int kind = shader::light_kind(L);
  if (kind == VL_DIRECTIONAL) {
    g.position = glm::vec4(scene.bounds.center(), float(LIGHT_DIRECTIONAL));
    g.axis = glm::vec4(glm::vec3(L.n_kind), 0.0f);
    g.shadow.z = 1.01f * R;
  } else {
    glm::vec3 p(L.p_radius);
    // Lights on surfaces: the map's centre just off the surface, on the side
    // the light lives on, so the surface does not shadow its own light.
    // They emit into the hemisphere about n: a hemicube (5 views) suffices.
    const bool hemi = kind == VL_SURFACE || kind == VL_AREA;
    if (hemi) p += glm::vec3(L.n_kind) * (1e-5f * R);
    g.position = glm::vec4(p, float(hemi ? LIGHT_HEMI : LIGHT_POINT));
    g.axis = glm::vec4(glm::vec3(L.n_kind), 0.0f);
    cube_range(scene, p, g);
  }
  g.intensity = glm::vec4(weight, float(index), 0.0f, 0.0f);
  return g;
}

}  // namespace vsl
